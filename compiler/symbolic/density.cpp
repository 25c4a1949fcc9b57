#include "symbolic/density.h"

#include "symbolic/jacobian.h"
#include "symbolic/ops.h"
#include "symbolic/rational_function.h"
#include "symbolic/simplify.h"
#include "symbolic/substitute.h"
#include "symbolic/trace.h"

#include <algorithm>

namespace aether::symbolic {
namespace {

ExprMatrix Transposed(const ExprMatrix& m) {
    ExprMatrix t(m.front().size());
    for (const auto& row : m) {
        for (std::size_t j = 0; j < row.size(); ++j) {
            t[j].push_back(row[j]);
        }
    }
    return t;
}

ExprMatrix Product(const ExprMatrix& a, const ExprMatrix& b) {
    ExprMatrix p(a.size());
    for (std::size_t i = 0; i < a.size(); ++i) {
        for (std::size_t j = 0; j < b.front().size(); ++j) {
            std::vector<Expr> terms;
            for (std::size_t k = 0; k < b.size(); ++k) {
                terms.push_back(a[i][k] * b[k][j]);
            }
            p[i].push_back(SimplifyFully(Add(std::move(terms))));
        }
    }
    return p;
}

// Replaces the output's components (and powers of them) inside a density by the point's,
// which is valid at any preimage of the point, the only place the density is evaluated.
Expr Reexpress(Expr density, Expr output, Expr point) {
    Replacements r;
    const int n = output->shape().IsScalar() ? 1 : output->shape().rows;
    std::vector<std::pair<Expr, Expr>> components;
    for (int i = 0; i < n; ++i) {
        Expr c = n == 1 ? Simplify(output) : Simplify(Index(output, i));
        Expr p = n == 1 ? point : Index(point, i);
        if (!IsConstant(c)) {
            r.emplace(c, p);
            components.emplace_back(c, p);
            // A component that is the negation of an expression gives that expression too: the
            // lower hemisphere's z = -sqrt(1 - u0) makes sqrt(1 - u0) = -z, not a cancelling
            // sqrt(1 - x^2 - y^2).
            r.emplace(Simplify(Neg(c)), Neg(p));
        }
    }
    // b^r where a component is b^s: (b^s)^(r/s), valid as b >= 0 wherever b^s is real.
    std::vector<Expr> stack{density};
    while (!stack.empty()) {
        Expr e = stack.back();
        stack.pop_back();
        stack.insert(stack.end(), e->operands().begin(), e->operands().end());
        if (!e->Is(NodeKind::Pow) || !e->operand(1)->IsLiteral()) {
            continue;
        }
        for (const auto& [c, p] : components) {
            if (c->Is(NodeKind::Pow) && c->operand(0) == e->operand(0) && c->operand(1)->IsLiteral()
                && !c->operand(1)->value().IsInteger() && c != e) {
                const auto ratio = Div(e->operand(1)->value(), c->operand(1)->value());
                if (ratio) {
                    r.emplace(e, Pow(p, *ratio));
                }
            }
        }
    }
    return SimplifyFully(Substitute(density, r));
}

// (r cos phi, r sin phi, z) with r^2 + z^2 = 1: a direction in spherical coordinates.
struct SphericalDirection {
    Expr z;
    Expr phi;
};

// The factor of `term` (a product) that is f(phi), and the product of the others.
std::optional<std::pair<Expr, Expr>> SplitTrig(Expr term, NodeKind f) {
    if (!term->Is(NodeKind::Mul)) {
        return std::nullopt;
    }
    std::vector<Expr> rest;
    std::optional<Expr> angle;
    for (Expr factor : term->operands()) {
        if (!angle && factor->Is(f)) {
            angle = factor->operand(0);
        } else {
            rest.push_back(factor);
        }
    }
    if (!angle || rest.empty()) {
        return std::nullopt;
    }
    return std::pair{*angle, Mul(std::move(rest))};
}

std::optional<SphericalDirection> MatchSpherical(Expr out) {
    if (!out->Is(NodeKind::MakeVector) || out->arity() != 3) {
        return std::nullopt;
    }
    auto x = SplitTrig(out->operand(0), NodeKind::Cos);
    auto y = SplitTrig(out->operand(1), NodeKind::Sin);
    Expr z = out->operand(2);
    if (!x || !y || x->first != y->first || x->second != y->second
        || !Simplify(x->second * x->second + z * z)->IsLiteral(Rational(1))) {
        return std::nullopt;
    }
    return SphericalDirection{z, x->first};
}

Result<Expr> JacobianFactor(Expr output) {
    Context& ctx = output->context();
    Expr out = Simplify(output);
    const std::vector<Expr> u = UniformsOf(out);
    const std::size_t n = u.size();
    if (n == 0) {
        return DerivationError::At(output, "the output does not depend on any uniform");
    }
    if (out->shape().IsScalar()) {
        if (n != 1) {
            return DerivationError::At(output,
                                       "a scalar driven by several uniforms has no density");
        }
        Trace(TraceKind::Matcher, "scalar-derivative");
        const ExprMatrix j = Jacobian({out}, u);
        return SimplifyFully(Pow(Abs(j[0][0]), Rational(-1)));
    }
    // On the unit sphere d omega = |dz d phi| whatever the sign of r, so the density is
    // 1 / |det d(z, phi) / d(u_a, u_b)|: two partials instead of a Gram determinant of six.
    if (auto sphere = MatchSpherical(out); sphere && n == 2) {
        Trace(TraceKind::Matcher, "spherical-direction");
        Expr det = Determinant(Jacobian({sphere->z, sphere->phi}, u));
        return SimplifyFully(Pow(Abs(SimplifyFully(det)), Rational(-1)));
    }
    std::vector<LinearTerm> terms = Linearize(out);
    if (std::count_if(terms.begin(), terms.end(),
                      [](const LinearTerm& t) { return !IsConstant(t.coefficient); })
        > static_cast<std::ptrdiff_t>(n)) {
        terms = RebaseAffine(std::move(terms));
    }
    std::erase_if(terms, [](const LinearTerm& t) { return IsConstant(t.coefficient); });
    const std::size_t k = terms.size();
    if (k < n) {
        return DerivationError::At(output, "the output has fewer dimensions than it has uniforms");
    }
    std::vector<Expr> coefficients;
    for (const LinearTerm& t : terms) {
        coefficients.push_back(t.coefficient);
    }
    const ExprMatrix c = Jacobian(coefficients, u);
    bool orthonormal = true;
    ExprMatrix g(k);
    for (std::size_t a = 0; a < k; ++a) {
        for (std::size_t b = 0; b < k; ++b) {
            g[a].push_back(Simplify(Dot(terms[a].direction, terms[b].direction)));
            orthonormal &= g[a][b]->IsLiteral(Rational(a == b ? 1 : 0));
        }
    }
    Trace(TraceKind::Matcher, k == n ? "linear-frame" : "gram-determinant");
    Expr root;
    if (k == n) {
        // J = W C with W square or of full column rank: sqrt(det(J^T J)) = |det C| sqrt(det G).
        Expr volume = orthonormal ? ctx.Literal(1)
                      : (k == 2 && out->shape().rows == 3)
                          ? Length(Cross(terms[0].direction, terms[1].direction))
                          : Sqrt(Determinant(g));
        root = Abs(SimplifyFully(Determinant(c))) * Simplify(volume);
    } else {
        root = Sqrt(SimplifyFully(Determinant(Product(Product(Transposed(c), g), c))));
    }
    return SimplifyFully(Pow(SimplifyFully(root), Rational(-1)));
}

} // namespace

std::optional<PlaneHit> MatchPlaneHit(Expr output) {
    if (!output->Is(NodeKind::Add) || output->arity() != 2 || !output->shape().IsVector()) {
        return std::nullopt;
    }
    Expr origin = output->operand(0);
    Expr ray = output->operand(1);
    if (!IsConstant(origin)) {
        std::swap(origin, ray);
    }
    if (!IsConstant(origin) || !ray->Is(NodeKind::Mul)) {
        return std::nullopt;
    }
    Expr d = ray->operands().back();
    std::optional<Expr> normal;
    for (Expr f : ray->operands().first(ray->arity() - 1)) {
        if (f->Is(NodeKind::Pow) && f->operand(1)->IsLiteral(Rational(-1))
            && f->operand(0)->Is(NodeKind::Dot)) {
            Expr a = f->operand(0)->operand(0);
            Expr b = f->operand(0)->operand(1);
            if (a == d && IsConstant(b)) {
                normal = b;
                continue;
            }
            if (b == d && IsConstant(a)) {
                normal = a;
                continue;
            }
        }
        if (!IsConstant(f)) {
            return std::nullopt;
        }
    }
    if (!normal || !Simplify(Dot(d, d))->IsLiteral(Rational(1))) {
        return std::nullopt;
    }
    return PlaneHit{origin, *normal, d};
}

namespace {

// -c + 2 (c.h) h: the mirror image of c about a unit half vector h.
struct Reflection {
    Expr incident;
    Expr half;
};

std::optional<Reflection> MatchReflection(Expr output) {
    if (!output->Is(NodeKind::Add) || output->arity() != 2 || !output->shape().IsVector()) {
        return std::nullopt;
    }
    for (int k = 0; k < 2; ++k) {
        Expr negated = output->operand(static_cast<std::size_t>(k));
        Expr scaled = output->operand(static_cast<std::size_t>(1 - k));
        if (!negated->Is(NodeKind::Mul) || negated->arity() != 2
            || !negated->operand(0)->IsLiteral(Rational(-1)) || !scaled->Is(NodeKind::Mul)
            || scaled->arity() != 3 || !scaled->operand(0)->IsLiteral(Rational(2))) {
            continue;
        }
        Expr c = negated->operand(1);
        Expr h = scaled->operand(2);
        Expr dot = scaled->operand(1);
        if (IsConstant(c) && !IsConstant(h) && (dot == Dot(c, h) || dot == Dot(h, c))
            && Simplify(Dot(h, h))->IsLiteral(Rational(1))) {
            return Reflection{c, h};
        }
    }
    return std::nullopt;
}

// -c + s h with c constant, h a unit half vector and s a scalar function of h chosen so that
// the output has unit length: a refraction about h (c = eta wo, s from Snell's law), or any
// direction with h = +-normalize(x + c).
struct HalfVectorDirection {
    Expr offset; // c
    Expr half;   // h
    Expr scale;  // s
};

std::optional<HalfVectorDirection> MatchHalfVectorDirection(Expr output) {
    if (!output->Is(NodeKind::Add) || output->arity() != 2
        || !(output->shape() == Shape::Vector(3))) {
        return std::nullopt;
    }
    for (int k = 0; k < 2; ++k) {
        Expr constant = output->operand(static_cast<std::size_t>(k));
        Expr scaled = output->operand(static_cast<std::size_t>(1 - k));
        if (!IsConstant(constant) || !scaled->Is(NodeKind::Mul)) {
            continue;
        }
        Expr h = scaled->operands().back();
        if (IsConstant(h) || !h->shape().IsVector()) {
            continue;
        }
        std::vector<Expr> scale(scaled->operands().begin(), scaled->operands().end() - 1);
        if (scale.empty() || std::any_of(scale.begin(), scale.end(), [](Expr f) {
                return !f->shape().IsScalar();
            })) {
            continue;
        }
        if (!Simplify(Dot(h, h))->IsLiteral(Rational(1))) {
            continue;
        }
        // |-c + s h|^2 = s^2 - 2 s (c.h) + c.c must be 1 identically: the density below is
        // with respect to solid angle, which needs the output on the unit sphere. s depends on
        // the uniforms only through h, so the proof runs over an abstract unit vector (a name
        // no source identifier can take), where the simplifier sees c.h as one atom instead of
        // a sum of scalarised components.
        Context& ctx = output->context();
        Expr unit = ctx.Parameter("half'", Shape::Vector(3), true);
        Expr c = Simplify(Neg(constant));
        Expr factor = Mul(std::move(scale));
        Expr sc = Substitute(factor, {{h, unit}});
        if (!IsConstant(sc)) {
            continue;
        }
        Expr residual = sc * sc - 2 * sc * Dot(c, unit) + Dot(c, c) - 1;
        if (!SimplifyFully(residual)->IsLiteral(Rational(0))) {
            continue;
        }
        return HalfVectorDirection{c, h, factor};
    }
    return std::nullopt;
}

Measure MeasureOf(Expr output, std::size_t uniforms) {
    const int m = output->shape().IsScalar() ? 1 : output->shape().rows;
    if (static_cast<std::size_t>(m) == uniforms) {
        return m == 1 ? Measure::Length : m == 2 ? Measure::Area : Measure::Volume;
    }
    return Simplify(Dot(output, output))->IsLiteral(Rational(1)) ? Measure::SolidAngle
                                                                 : Measure::Area;
}

} // namespace

Result<Density> DeriveDensity(Expr output, Expr point) {
    if (!(point->shape() == output->shape())) {
        return DerivationError::At(output, "the query point has another shape than the output");
    }
    Context& ctx = output->context();
    if (auto hit = MatchPlaneHit(output)) {
        Trace(TraceKind::Matcher, "plane-hit");
        Result<Expr> direction = JacobianFactor(hit->direction);
        if (!direction) {
            return direction.error();
        }
        // |cos theta'| / r^2 = |(x - o).n| / (|n| |x - o|^3), for either sign of t.
        Expr r = point - hit->origin;
        Expr geometry = Abs(Dot(r, hit->normal)) * Pow(Dot(r, r), Rational(-3, 2))
                        * Pow(Dot(hit->normal, hit->normal), Rational(-1, 2));
        Density d;
        d.factor = *direction;
        d.pointFactor = Simplify(geometry);
        d.atSample = SimplifyFully(d.factor * Substitute(d.pointFactor, {{point, output}}));
        d.measure = Measure::Area;
        return d;
    }
    if (auto mirror = MatchReflection(output)) {
        Trace(TraceKind::Matcher, "mirror-reflection");
        Result<Expr> half = JacobianFactor(mirror->half);
        if (!half) {
            return half.error();
        }
        // The mirror image lies on the sphere of radius |c|, where dA = 4 |c| |c.h| d omega_h
        // (4 |c.h| for a unit c: the half-vector Jacobian); with h = +-normalize(x + c),
        // |c.h| = |c.(x + c)| / |x + c| for either sign.
        Expr c = mirror->incident;
        Expr s = point + c;
        Density d;
        d.factor = *half;
        d.pointFactor = Simplify(Pow(Dot(s, s), Rational(1, 2))
                                 / (4 * Pow(Dot(c, c), Rational(1, 2)) * Abs(Dot(c, s))));
        // At the sample x + c = 2 (c.h) h, so the conversion is 1 / (4 |c| |c.h|): cheap to
        // simplify, where substituting the whole output into the point factor is not.
        d.atSample = Simplify(d.factor / (4 * Pow(Dot(c, c), Rational(1, 2)))
                              * Pow(Abs(Dot(c, mirror->half)), Rational(-1)));
        d.measure = MeasureOf(output, 2);
        return d;
    }
    if (auto refraction = MatchHalfVectorDirection(output)) {
        Trace(TraceKind::Matcher, "half-vector-direction");
        Result<Expr> half = JacobianFactor(refraction->half);
        if (!half) {
            return half.error();
        }
        // h = +-normalize(v), v = x + c, maps the unit sphere of x onto that of h with
        // d omega_h / d omega_x = |x.h| / |v|^2 = |x.v| / |v|^3 (the tangent plane of x
        // projected onto that of h, over |v|^2). For a refraction, c = eta wo and |v| =
        // eta wo.h + x.h: the textbook |x.h| / (eta wo.h + x.h)^2.
        Expr v = point + refraction->offset;
        Density d;
        d.factor = *half;
        d.pointFactor = Simplify(Abs(Dot(point, v)) * Pow(Dot(v, v), Rational(-3, 2)));
        // At the sample v = s h, so the conversion is |x.h| / s^2 = |s - c.h| / s^2: cheap to
        // simplify, where substituting the whole output into the point factor is not.
        Expr s = refraction->scale;
        d.atSample = Simplify(d.factor * Abs(s - Dot(refraction->offset, refraction->half))
                              * Pow(s, Rational(-2)));
        d.measure = Measure::SolidAngle;
        return d;
    }
    Result<Expr> factor = JacobianFactor(output);
    if (!factor) {
        return factor.error();
    }
    Density d;
    d.atSample = *factor;
    d.factor = Reexpress(*factor, output, point);
    d.pointFactor = ctx.Literal(1);
    d.measure = MeasureOf(output, UniformsOf(output).size());
    return d;
}

} // namespace aether::symbolic
