// Strategies with discrete choices (choice.aeth) as aethc generates them, in either precision:
// mixtures whose branches overlap, branches with disjoint images, and nested choices, through
// the harness's checks and against the weighted sums of the closed forms. The harness draws two
// uniforms per sample; the choice's dimension comes from a PCG32 stream of its own, seeded, so
// that it is independent of the other two and every run sees the same samples.
#include "choice.h"
#include "direction_checks.h"
#include "generated_adapters.h"
#include "reference_pdfs.h"
#include "require.h"
#include "rng.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <memory>
#include <string>
#include <type_traits>

using namespace aether::stats;
using namespace aether::stats::generated;

namespace {

namespace c = aeth::generated;
constexpr bool kDouble = std::is_same_v<c::Float, double>;

bool Upper(Vec3d x) {
    return x.z >= 0;
}

DirectionCheckOptions ChoiceOptions(uint64_t seed, std::function<bool(Vec3d)> support = {}) {
    DirectionCheckOptions o = kDouble ? DoublePrecision() : DirectionCheckOptions{};
    o.seed = seed;
    o.inSupport = std::move(support);
    return o;
}

c::Vec3 ToGenerated3(Vec3d v) {
    return {c::Float(v.x), c::Float(v.y), c::Float(v.z)};
}

// A strategy of more than two uniforms as the harness's: `spread(u, extra)` places the
// harness's two uniforms and two more (from the strategy's own stream) in the dimensions the
// strategy draws them in. The harness's inverse check works in two dimensions, so the round
// trip of these strategies is RequireRoundTrip's.
template <class Sample, class Pdf, class Spread>
DirectionStrategy WithChoices(std::string name, Sample sample, Pdf pdf, Spread spread,
                              uint64_t seed) {
    DirectionStrategy s;
    s.name = std::move(name);
    auto stream = std::make_shared<PCG32>(seed, 0x9E3779B97F4A7C15ULL);
    s.sample = [=](Vec2d u) -> std::optional<DirectionSample> {
        const Vec2d extra = stream->Next2D();
        const auto r = sample(spread(u, extra));
        return DirectionSample{ToDouble3(r.x), double(r.pdf)};
    };
    s.pdf = [pdf](Vec3d x) { return double(pdf(ToGenerated3(x))); };
    return s;
}

std::string Format(const c::Float* v, int n) {
    std::string s = "(";
    for (int i = 0; i < n; ++i) {
        s += (i ? ", " : "") + std::to_string(v[i]);
    }
    return s + ")";
}

// Every preimage Invert returns maps back to x, and one of them is u in the dimensions the
// branch of u reads continuously (`read(u)`, a bit per dimension): a choice's dimension is
// the middle of its item's interval in the preimage, and one the branch does not draw is 0.
// Seeded u 1e-3 away from the cube's faces (polar maps are singular there). Tolerances as the
// harness's: 1e-5 in float, 1e-10 in double.
template <class U, int N, class Sample, class Invert, class Read>
void RequireRoundTrip(Sample sample, Invert invert, Read read, uint64_t seed) {
    const double tolerance = kDouble ? 1e-10 : 1e-5;
    // A preimage passes the forward guard |f(u') - x| <= tol sqrt(1 + |x|^2), tol = 1e-3 in
    // float and 1e-7 in double (symbolic::GuardTolerance): the contract, and in float no less
    // than what conditioning allows, since another branch's preimage of a grazing x (u0 =
    // x^2 + y^2 rounded to 1 for the cosine lobe) maps back only within ~sqrt(eps) = 2.4e-4.
    const double mapBack = (kDouble ? 1e-7 : 1e-3) * std::sqrt(2.0);
    PCG32 rng(seed);
    for (int n = 0; n < 10'000; ++n) {
        double du[N];
        U u;
        for (int i = 0; i < N; ++i) {
            du[i] = 1e-3 + (1 - 2e-3) * rng.NextDouble();
        }
        if constexpr (N == 3) {
            u = U{c::Float(du[0]), c::Float(du[1]), c::Float(du[2])};
        } else {
            u = U{c::Float(du[0]), c::Float(du[1]), c::Float(du[2]), c::Float(du[3])};
        }
        const auto x = sample(u).x;
        U preimages[16];
        const int count = invert(x, preimages);
        REQUIRE(count >= 1);
        REQUIRE(count <= 16);
        bool found = false;
        for (int k = 0; k < count; ++k) {
            const auto back = sample(preimages[k]).x;
            const double d =
                std::max({std::abs(double(back.x - x.x)), std::abs(double(back.y - x.y)),
                          std::abs(double(back.z - x.z))});
            const c::Float* a = &u.x;
            const c::Float* b = &preimages[k].x;
            INFO("preimage " << k << " of sample " << n << " maps to a point " << d << " away");
            INFO("u = " << Format(a, N) << ", preimage " << Format(b, N) << ", x = (" << x.x << ", "
                        << x.y << ", " << x.z << ")");
            CHECK(d <= mapBack);
            double distance = 0;
            for (int i = 0; i < N; ++i) {
                if ((read(u) >> i) & 1) {
                    distance = std::max(distance, std::abs(double(a[i] - b[i])));
                }
            }
            found = found || distance <= tolerance;
        }
        INFO("sample " << n << ": no preimage is u");
        REQUIRE(found);
    }
}

// `onSupport`: the generated PDFOnSupport, checked against the PDF at the samples.
template <class OnSupport>
void RequireChecks(DirectionStrategy s, OnSupport onSupport, const DirectionCheckOptions& o,
                   const std::function<double(Vec3d)>& closedForm) {
    s.pdfOnSupport = [onSupport](Vec3d x) {
        return double(onSupport(c::Vec3{c::Float(x.x), c::Float(x.y), c::Float(x.z)}));
    };
    for (const CheckResult& r : RunDirectionChecks(s, o))
        AETHER_CHECK_PASSES(r);
    AETHER_CHECK_PASSES(CheckClosedForm(s, closedForm, o));
}

} // namespace

TEST_CASE("generated mixture of diffuse and glossy lobes") {
    const c::Float specular = 0.3f, n = 20;
    // The choice draws the first dimension.
    const auto spread = [](Vec2d u, Vec2d extra) {
        return c::Vec3{c::Float(extra.x), c::Float(u.x), c::Float(u.y)};
    };
    const auto sample = [=](c::Vec3 u) { return c::SampleDiffuseOrGlossy(u, specular, n); };
    const auto pdf = [=](c::Vec3 x) { return c::DiffuseOrGlossyPDF(x, specular, n); };
    const auto closed = [=](Vec3d x) {
        return (1 - double(specular)) * reference::Cosine(x)
               + double(specular) * reference::Phong(x, double(n));
    };
    RequireChecks(
        WithChoices("DiffuseOrGlossy", sample, pdf, spread, 201),
        [=](c::Vec3 x) { return c::DiffuseOrGlossyPDFOnSupport(x, specular, n); },
        ChoiceOptions(201, Upper), closed);
    RequireRoundTrip<c::Vec3, 3>(
        sample, [=](c::Vec3 x, c::Vec3* u) { return c::InvertDiffuseOrGlossy(x, specular, n, u); },
        [](c::Vec3) { return 0b110; }, 202);
}

TEST_CASE("generated choice between disjoint hemispheres") {
    const c::Float front = 0.7f;
    // The choice draws the third dimension, after the direction's two.
    const auto spread = [](Vec2d u, Vec2d extra) {
        return c::Vec3{c::Float(u.x), c::Float(u.y), c::Float(extra.x)};
    };
    const auto sample = [=](c::Vec3 u) { return c::SampleTwoSidedCosine(u, front); };
    const auto pdf = [=](c::Vec3 x) { return c::TwoSidedCosinePDF(x, front); };
    const auto closed = [=](Vec3d x) {
        return double(front) * reference::Cosine(x)
               + (1 - double(front)) * reference::Cosine({x.x, x.y, -x.z});
    };
    RequireChecks(
        WithChoices("TwoSidedCosine", sample, pdf, spread, 203),
        [=](c::Vec3 x) { return c::TwoSidedCosinePDFOnSupport(x, front); }, ChoiceOptions(203),
        closed);
    RequireRoundTrip<c::Vec3, 3>(
        sample, [=](c::Vec3 x, c::Vec3* u) { return c::InvertTwoSidedCosine(x, front, u); },
        [](c::Vec3) { return 0b011; }, 204);
}

TEST_CASE("generated nested choices") {
    const c::Float n = 5;
    // The first choice draws dimension 0. Items 0 and 1 read dimensions 1 and 2; item 2
    // chooses again with dimension 1 and reads 2 and 3. Independent uniforms in all four serve
    // every branch.
    const auto spread = [](Vec2d u, Vec2d extra) {
        return c::Vec4{c::Float(extra.x), c::Float(u.x), c::Float(u.y), c::Float(extra.y)};
    };
    const auto sample = [=](c::Vec4 u) { return c::SampleNested(u, n); };
    const auto pdf = [=](c::Vec3 x) { return c::NestedPDF(x, n); };
    const auto closed = [=](Vec3d x) {
        const double m = double(n);
        return reference::UniformSphere(x) / 3 + reference::Cosine(x) / 3
               + reference::Phong(x, m) / 12 + reference::Phong(x, 2 * m) / 4;
    };
    RequireChecks(
        WithChoices("Nested", sample, pdf, spread, 205),
        [=](c::Vec3 x) { return c::NestedPDFOnSupport(x, n); }, ChoiceOptions(205), closed);
    RequireRoundTrip<c::Vec4, 4>(
        sample, [=](c::Vec3 x, c::Vec4* u) { return c::InvertNested(x, n, u); },
        // Items 0 and 1 (u0 < 2/3) read dimensions 1 and 2, item 2 dimensions 2 and 3.
        [](c::Vec4 u) { return u.x < c::Float(2) / 3 ? 0b0110 : 0b1100; }, 206);
}

TEST_CASE("SampleDiscrete takes items by weight and never one of weight 0") {
    const c::Float w[4] = {0, 1, 0, 3};
    c::Float pmf = -1;
    CHECK(aether::kernel::SampleDiscrete(w, c::Float(0), &pmf) == 1);
    CHECK(pmf == c::Float(0.25));
    CHECK(aether::kernel::SampleDiscrete(w, c::Float(0.2499), &pmf) == 1);
    CHECK(aether::kernel::SampleDiscrete(w, c::Float(0.25), &pmf) == 3);
    CHECK(pmf == c::Float(0.75));
    // The largest uniform below 1 and 1 itself (which rounding can give) take the last item.
    CHECK(aether::kernel::SampleDiscrete(w, std::nextafter(c::Float(1), c::Float(0)), &pmf) == 3);
    CHECK(aether::kernel::SampleDiscrete(w, c::Float(1), &pmf) == 3);
    const c::Float zero[2] = {0, 0};
    CHECK(aether::kernel::SampleDiscrete(zero, c::Float(0.5), &pmf) == 0);
    CHECK(pmf == 0);
}
