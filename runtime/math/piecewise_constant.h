// Piecewise-constant densities on [0,1] and [0,1]^2, sampled by inverting their CDFs (pbrt-v4's
// PiecewiseConstant1D/2D): environment maps, lights chosen by power, triangles by area. Templated
// on the floating type so generated code can use them in either precision.
//
// Preconditions and edge cases:
// - Weights should be finite and non-negative; negative and NaN weights count as 0. Construction
//   throws std::invalid_argument for an empty table, a sum that is not finite or (2D) a value
//   count other than nu * nv. Sampling, PDF and Invert never throw or allocate.
// - A table whose weights are all 0 is sampled uniformly with PDF 1 (pbrt-v4 samples it uniformly
//   but reports pdf 0). Integral() still returns 0, so a caller can tell it carries no energy.
// - Otherwise zero-weight cells are never sampled and the PDF in them is 0.
// - Sample clamps u to [0, 1) (NaN counts as 0). The result lies in [0, 1) and in the reported
//   cell, so PDF(Sample(u, &pdf)) == pdf exactly. PDF is 0 outside [0, 1]; x = 1 belongs to the
//   last cell.
// - Invert clamps x to [0, 1] (NaN counts as 0) rather than failing: callers that must reject
//   points outside test the range first. In a zero-weight cell it returns the cell's CDF value.
// - For T = float, at most 2^24 cells per dimension, so that every cell holds representable
//   values (SampleDiscrete alone has no such limit).
#pragma once

#include "math/kernel.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <initializer_list>
#include <limits>
#include <span>
#include <stdexcept>
#include <vector>

namespace aether::kernel {

// The largest T below 1: uniform samples are clamped to it so that they never select the end
// of the CDF.
template <class T>
inline constexpr T kOneMinusEpsilon = T(1) - std::numeric_limits<T>::epsilon() / 2;

template <class T>
class PiecewiseConstant2D;

template <class T>
class PiecewiseConstant1D {
public:
    // One zero-weight cell, i.e. the uniform density, so that the type can be a member that is
    // assigned later.
    PiecewiseConstant1D() : density_{T(1)}, cdf_{T(0), T(1)} {}
    explicit PiecewiseConstant1D(std::span<const T> weights) {
        Init(weights.data(), weights.size());
    }
    PiecewiseConstant1D(std::initializer_list<T> weights) { Init(weights.begin(), weights.size()); }

    // A point in [0, 1) with density PDF(x); `offset` receives its cell. O(log n).
    T Sample(T u, T* pdf = nullptr, int* offset = nullptr) const {
        u = ClampSample(u);
        const std::size_t o = Find(u);
        // Rounding may put x on an edge of cell o, whose neighbour may have no weight: nudge x
        // back into the cell so that its PDF is the one reported.
        const T du = (u - cdf_[o]) / (cdf_[o + 1] - cdf_[o]);
        T x = std::min((static_cast<T>(o) + du) / T(size()), kOneMinusEpsilon<T>);
        while (Cell(x) > o) {
            x = std::nextafter(x, T(0));
        }
        while (Cell(x) < o) {
            x = std::nextafter(x, T(1));
        }
        if (pdf) {
            *pdf = density_[o];
        }
        if (offset) {
            *offset = static_cast<int>(o);
        }
        return x;
    }

    // Density with respect to x; 0 outside [0, 1]. O(1).
    T PDF(T x) const { return x >= 0 && x <= 1 ? density_[Cell(x)] : T(0); }

    // The u for which Sample(u) is x (up to rounding); x is clamped to [0, 1].
    T Invert(T x) const {
        x = Clamp01(x);
        const std::size_t o = Cell(x);
        const T delta = std::clamp(x * T(size()) - static_cast<T>(o), T(0), T(1));
        return cdf_[o] + delta * (cdf_[o + 1] - cdf_[o]);
    }

    // Cell i with probability w_i / sum(w). `uRemapped` receives u's position inside the cell's
    // CDF interval, in [0, 1), to be reused as a fresh uniform sample. O(log n).
    int SampleDiscrete(T u, T* pmf = nullptr, T* uRemapped = nullptr) const {
        u = ClampSample(u);
        const std::size_t o = Find(u);
        if (pmf) {
            *pmf = density_[o] / T(size());
        }
        if (uRemapped) {
            *uRemapped = std::min((u - cdf_[o]) / (cdf_[o + 1] - cdf_[o]), kOneMinusEpsilon<T>);
        }
        return static_cast<int>(o);
    }

    // Probability that SampleDiscrete returns i; 0 for i outside [0, size()).
    T DiscretePMF(int i) const {
        return i >= 0 && i < size() ? density_[static_cast<std::size_t>(i)] / T(size()) : T(0);
    }

    int size() const { return static_cast<int>(density_.size()); }

    // The integral of the step function over [0, 1]: sum(w) / n (0 for an all-zero table).
    T Integral() const { return integral_; }

private:
    friend class PiecewiseConstant2D<T>;

    // W is T, or double for the 2D marginal, whose weights are row sums accumulated in double.
    template <class W>
    void Init(const W* w, std::size_t n) {
        if (n == 0 || n >= static_cast<std::size_t>(std::numeric_limits<int>::max())) {
            throw std::invalid_argument("PiecewiseConstant1D: needs 1 to INT_MAX - 1 weights");
        }
        const auto weight = [w](std::size_t i) {
            return w[i] > 0 ? static_cast<double>(w[i]) : 0.0;
        };
        double total = 0;
        for (std::size_t i = 0; i < n; ++i) {
            total += weight(i);
        }
        if (!std::isfinite(total)) {
            throw std::invalid_argument("PiecewiseConstant1D: the weights' sum is not finite");
        }
        density_.resize(n);
        cdf_.resize(n + 1);
        const double dn = static_cast<double>(n);
        integral_ = static_cast<T>(total / dn);
        // Accumulating in double and dividing once keeps the stored CDF non-decreasing, equal
        // across zero-weight cells, and exactly 1 at the end.
        double acc = 0;
        for (std::size_t i = 0; i < n; ++i) {
            cdf_[i] = static_cast<T>(total > 0 ? acc / total : static_cast<double>(i) / dn);
            density_[i] = static_cast<T>(total > 0 ? weight(i) * dn / total : 1.0);
            acc += weight(i);
        }
        cdf_[n] = T(1);
    }

    static T Clamp01(T x) { return x > 0 ? (x < 1 ? x : T(1)) : T(0); }
    static T ClampSample(T u) {
        return u > 0 ? (u < kOneMinusEpsilon<T> ? u : kOneMinusEpsilon<T>) : T(0);
    }

    // The cell holding x in [0, 1]; x = 1 belongs to the last one.
    std::size_t Cell(T x) const {
        const auto o = static_cast<std::size_t>(x * T(size()));
        return o < density_.size() - 1 ? o : density_.size() - 1;
    }

    // The last cell whose CDF interval starts at or below u in [0, 1). Zero-weight cells have
    // empty intervals that start where the next cell's does, so the search steps past them.
    std::size_t Find(T u) const {
        const auto it = std::upper_bound(cdf_.begin() + 1, cdf_.end() - 1, u);
        return static_cast<std::size_t>(it - cdf_.begin()) - 1;
    }

    std::vector<T> density_; // n normalized densities, each weight divided by the mean
    std::vector<T> cdf_;     // n + 1 values from 0 to 1
    T integral_ = 0;
};

// A density on [0,1]^2 that is constant on each of nu x nv cells: values[v * nu + u] is the weight
// of column u (along x) in row v (along y). y is sampled from the marginal over rows, then x from
// that row's conditional.
template <class T>
class PiecewiseConstant2D {
public:
    using Vec2 = typename Types<T>::Vec2;

    PiecewiseConstant2D(std::span<const T> values, int nu, int nv) {
        if (nu < 1 || nv < 1
            || values.size() != static_cast<std::size_t>(nu) * static_cast<std::size_t>(nv)) {
            throw std::invalid_argument("PiecewiseConstant2D: needs nu * nv >= 1 values");
        }
        const auto rowLength = static_cast<std::size_t>(nu);
        std::vector<double> rowIntegrals(static_cast<std::size_t>(nv));
        conditional_.reserve(rowIntegrals.size());
        for (std::size_t v = 0; v < rowIntegrals.size(); ++v) {
            const std::span<const T> row = values.subspan(v * rowLength, rowLength);
            conditional_.emplace_back(row);
            double sum = 0;
            for (T w : row) {
                sum += w > 0 ? static_cast<double>(w) : 0.0;
            }
            rowIntegrals[v] = sum / static_cast<double>(nu);
        }
        marginal_.Init(rowIntegrals.data(), rowIntegrals.size());
    }

    // A point in [0,1)^2 with density PDF(p): u.y picks the row, u.x the point inside it.
    Vec2 Sample(Vec2 u, T* pdf = nullptr) const {
        T pdfV = 0, pdfU = 0;
        int v = 0;
        const T y = marginal_.Sample(u.y, &pdfV, &v);
        const T x = conditional_[static_cast<std::size_t>(v)].Sample(u.x, &pdfU);
        if (pdf) {
            *pdf = pdfU * pdfV;
        }
        return Vec2{x, y};
    }

    // Density with respect to area; 0 outside [0,1]^2. O(1).
    T PDF(Vec2 p) const {
        if (!(p.x >= 0 && p.x <= 1 && p.y >= 0 && p.y <= 1)) {
            return 0;
        }
        return Row(p.y).PDF(p.x) * marginal_.PDF(p.y);
    }

    // The u for which Sample(u) is p (up to rounding); p is clamped to [0,1]^2.
    Vec2 Invert(Vec2 p) const { return Vec2{Row(p.y).Invert(p.x), marginal_.Invert(p.y)}; }

    int ResolutionU() const { return conditional_.front().size(); }
    int ResolutionV() const { return marginal_.size(); }

    // The integral over [0,1]^2: sum(values) / (nu * nv).
    T Integral() const { return marginal_.Integral(); }

private:
    const PiecewiseConstant1D<T>& Row(T y) const {
        return conditional_[marginal_.Cell(PiecewiseConstant1D<T>::Clamp01(y))];
    }

    std::vector<PiecewiseConstant1D<T>> conditional_; // one per row
    PiecewiseConstant1D<T> marginal_;                 // over rows, weighted by their integrals
};

} // namespace aether::kernel
