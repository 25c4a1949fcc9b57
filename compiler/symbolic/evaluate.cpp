#include "symbolic/evaluate.h"

#include "symbolic/context.h"

#include <cmath>
#include <memory_resource>
#include <numbers>
#include <stdexcept>
#include <type_traits>
#include <unordered_map>

namespace aether::symbolic {
namespace {

// Evaluates in T (T, or float for the accuracy checks of single-precision code): inputs
// are rounded to T once and every operation is T's own, as generated code would do it.
template <typename T>
class Evaluator {
public:
    struct Val {
        Shape shape;
        std::array<T, 16> data{};
        T operator[](int i) const { return data[static_cast<std::size_t>(i)]; }
        T& operator[](int i) { return data[static_cast<std::size_t>(i)]; }
    };

    explicit Evaluator(const Bindings& b) : bindings_(b) {}

    Val Eval(Expr e) {
        if (auto it = memo_.find(e.get()); it != memo_.end()) {
            return it->second;
        }
        Val v = Compute(e);
        memo_.emplace(e.get(), v);
        return v;
    }

private:
    T S(Expr e) { return Eval(e)[0]; }

    static Val Real(T x) { return Val{Shape::Scalar(), {x}}; }
    static Val Real(double x)
        requires(!std::is_same_v<T, double>)
    {
        return Real(static_cast<T>(x));
    }
    static Val Boolean(bool b) { return Val{Shape::Bool(), {b ? T(1) : T(0)}}; }

    Val Compute(Expr e) {
        const auto op = [&](std::size_t i) { return S(e->operand(i)); };
        switch (e->kind()) {
        case NodeKind::Literal:
            return e->shape().IsBool() ? Boolean(!e->value().IsZero())
                                       : Real(e->value().ToDouble());
        case NodeKind::Constant:
            return Real(std::numbers::pi);
        case NodeKind::Uniform: {
            const auto i = static_cast<std::size_t>(e->index());
            if (i >= bindings_.uniforms.size()) {
                throw std::invalid_argument("Evaluate: no value for u" + std::to_string(i));
            }
            return Real(bindings_.uniforms[i]);
        }
        case NodeKind::Parameter: {
            auto it = bindings_.parameters.find(e->name());
            if (it == bindings_.parameters.end() || !(it->second.shape == e->shape())) {
                throw std::invalid_argument("Evaluate: no " + e->shape().ToString()
                                            + " value for parameter " + e->name());
            }
            Val v{it->second.shape, {}};
            for (std::size_t i = 0; i < v.data.size(); ++i) {
                v.data[i] = static_cast<T>(it->second.data[i]);
            }
            return v;
        }
        case NodeKind::Wild:
            throw std::invalid_argument("Evaluate: a pattern variable has no value");
        case NodeKind::Add: {
            Val sum{e->shape(), {}};
            for (Expr x : e->operands()) {
                const Val v = Eval(x);
                for (int i = 0; i < sum.shape.Size(); ++i) {
                    sum[i] += v[i];
                }
            }
            return sum;
        }
        case NodeKind::Mul: {
            T scale = 1;
            Val result = Real(T(1));
            for (Expr x : e->operands()) {
                const Val v = Eval(x);
                if (v.shape.IsScalar()) {
                    scale *= v[0];
                } else {
                    result = v;
                }
            }
            for (int i = 0; i < result.shape.Size(); ++i) {
                result[i] *= scale;
            }
            return result;
        }
        case NodeKind::Pow:
            return Real(std::pow(op(0), op(1)));
        case NodeKind::Exp:
            return Real(std::exp(op(0)));
        case NodeKind::Log:
            return Real(std::log(op(0)));
        case NodeKind::Expm1:
            return Real(std::expm1(op(0)));
        case NodeKind::Log1p:
            return Real(std::log1p(op(0)));
        case NodeKind::Sin:
            return Real(std::sin(op(0)));
        case NodeKind::Cos:
            return Real(std::cos(op(0)));
        case NodeKind::Tan:
            return Real(std::tan(op(0)));
        case NodeKind::Asin:
            return Real(std::asin(op(0)));
        case NodeKind::Acos:
            return Real(std::acos(op(0)));
        case NodeKind::Atan:
            return Real(std::atan(op(0)));
        case NodeKind::Atan2:
            return Real(std::atan2(op(0), op(1)));
        case NodeKind::Abs:
            return Real(std::fabs(op(0)));
        case NodeKind::Sign: {
            const T x = op(0);
            return Real(std::isnan(x) ? x : static_cast<T>((x > 0) - (x < 0)));
        }
        case NodeKind::Min:
            return Real(std::fmin(op(0), op(1)));
        case NodeKind::Max:
            return Real(std::fmax(op(0), op(1)));
        case NodeKind::Select:
            return op(0) != 0 ? Eval(e->operand(1)) : Eval(e->operand(2));
        case NodeKind::Lt:
            return Boolean(op(0) < op(1));
        case NodeKind::Le:
            return Boolean(op(0) <= op(1));
        case NodeKind::Eq:
            return Boolean(op(0) == op(1));
        case NodeKind::Ne:
            return Boolean(op(0) != op(1));
        case NodeKind::And:
            return Boolean(op(0) != 0 && op(1) != 0);
        case NodeKind::Or:
            return Boolean(op(0) != 0 || op(1) != 0);
        case NodeKind::Not:
            return Boolean(op(0) == 0);
        case NodeKind::MakeVector: {
            Val v{e->shape(), {}};
            for (std::size_t i = 0; i < e->arity(); ++i) {
                v[static_cast<int>(i)] = op(i);
            }
            return v;
        }
        case NodeKind::MakeMatrix: {
            Val m{e->shape(), {}};
            const int rows = e->shape().rows;
            for (std::size_t c = 0; c < e->arity(); ++c) {
                const Val col = Eval(e->operand(c));
                for (int r = 0; r < rows; ++r) {
                    m[static_cast<int>(c) * rows + r] = col[r];
                }
            }
            return m;
        }
        case NodeKind::Index: {
            const Val v = Eval(e->operand(0));
            Val r{e->shape(), {}};
            const int n = e->shape().Size();
            for (int i = 0; i < n; ++i) {
                r[i] = v[e->index() * n + i];
            }
            return r;
        }
        case NodeKind::Dot: {
            const Val a = Eval(e->operand(0));
            const Val b = Eval(e->operand(1));
            T d = 0;
            for (int i = 0; i < a.shape.rows; ++i) {
                d += a[i] * b[i];
            }
            return Real(d);
        }
        case NodeKind::Cross: {
            const Val a = Eval(e->operand(0));
            const Val b = Eval(e->operand(1));
            return Val{
                Shape::Vector(3),
                {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]}};
        }
        case NodeKind::MatVec: {
            const Val m = Eval(e->operand(0));
            const Val v = Eval(e->operand(1));
            Val r{e->shape(), {}};
            const int rows = m.shape.rows;
            for (int c = 0; c < m.shape.cols; ++c) {
                for (int i = 0; i < rows; ++i) {
                    r[i] += m[c * rows + i] * v[c];
                }
            }
            return r;
        }
        case NodeKind::Transpose: {
            const Val m = Eval(e->operand(0));
            Val t{m.shape, {}};
            const int n = m.shape.rows;
            for (int c = 0; c < n; ++c) {
                for (int r = 0; r < n; ++r) {
                    t[r * n + c] = m[c * n + r];
                }
            }
            return t;
        }
        }
        throw std::logic_error("Evaluate: unknown node kind");
    }

    const Bindings& bindings_;
    // An evaluation is short-lived and its memo only grows (the density checks evaluate every
    // guard at dozens of points), so the memo's nodes come from one arena freed at the end.
    std::pmr::monotonic_buffer_resource arena_;
    std::pmr::unordered_map<const Node*, Val> memo_{&arena_};
};

} // namespace

Value Value::Scalar(double x) {
    return Value{Shape::Scalar(), {x}};
}

Value Value::Vector(std::vector<double> components) {
    Value v{Shape::Vector(static_cast<int>(components.size())), {}};
    for (std::size_t i = 0; i < components.size(); ++i) {
        v.data[i] = components[i];
    }
    return v;
}

Value Evaluate(Expr e, const Bindings& bindings) {
    const auto v = Evaluator<double>(bindings).Eval(e);
    return Value{v.shape, v.data};
}

double EvaluateScalar(Expr e, const Bindings& bindings) {
    return Evaluate(e, bindings)[0];
}

float EvaluateScalarFloat(Expr e, const Bindings& bindings) {
    return Evaluator<float>(bindings).Eval(e)[0];
}

} // namespace aether::symbolic
