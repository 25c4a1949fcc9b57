#include "symbolic/catalog/strategies.h"

#include "symbolic/ops.h"

namespace aether::symbolic::catalog {
namespace {

// A direction about +z from cos(theta) and phi = 2 pi u1.
Expr Spherical(Expr cosTheta, Expr u1) {
    Context& ctx = cosTheta->context();
    Expr sinTheta = Sqrt(1 - cosTheta * cosTheta);
    Expr phi = 2 * ctx.Pi() * u1;
    return MakeVector({sinTheta * Cos(phi), sinTheta * Sin(phi), cosTheta});
}

Expr Reflect(Expr wo, Expr h) {
    return -wo + 2 * Dot(wo, h) * h;
}

// Snell's law about the microfacet normal h with relative index eta = n1 / n2 < 1 (no total
// internal reflection): the refracted direction leaves through the lower hemisphere.
Expr Refract(Expr wo, Expr h, Expr eta) {
    Expr d = Dot(wo, h);
    return -eta * wo + (eta * d - Sqrt(1 - eta * eta * (1 - d * d))) * h;
}

// tan^2(theta) = -alpha^2 log(1 - u): the Beckmann distribution of D(h) cos(theta_h).
Expr BeckmannCos(Expr u0, Expr alpha) {
    return Pow(1 - alpha * alpha * Log(1 - u0), Rational(-1, 2));
}

// tan^2(theta) = alpha^2 u / (1 - u): the GGX (Trowbridge-Reitz) distribution, with the
// tangent written alpha^2 (1 / (1 - u) - 1) so that u occurs once and the inverter can peel it.
Expr GgxCos(Expr u0, Expr alpha) {
    return Pow(1 + alpha * alpha * (1 / (1 - u0) - 1), Rational(-1, 2));
}

Expr CosineHemisphere(Expr u0, Expr u1) {
    return Spherical(Sqrt(1 - u0), u1);
}

// Half of the unit interval of u0 picks a component, rescaled to the unit interval again.
Expr Mixture(Expr (*a)(Expr, Expr), Expr (*b)(Expr, Expr), Expr u0, Expr u1) {
    Context& ctx = u0->context();
    return Select(Lt(u0, ctx.Literal(1, 2)), a(2 * u0, u1), b(2 * u0 - 1, u1));
}

Expr UniformHemisphere(Expr u0, Expr u1) {
    return Spherical(u0, u1);
}

Expr Phong8(Expr u0, Expr u1) {
    return Spherical(Pow(u0, Rational(1, 9)), u1);
}

Expr Vec3(Context& ctx, const char* name, bool unit = false) {
    return ctx.Parameter(name, Shape::Vector(3), unit);
}

} // namespace

std::vector<Strategy> AllStrategies(Context& ctx) {
    Expr u0 = ctx.Uniform(0);
    Expr u1 = ctx.Uniform(1);
    Expr wo = Vec3(ctx, "wo", true);
    Expr eta = ctx.Parameter("eta");
    Expr alphaB = ctx.Parameter("alpha_b");
    Expr alphaG = ctx.Parameter("alpha_g");
    Bindings microfacet;
    microfacet.parameters["wo"] = Value::Vector({0.48, 0.6, 0.64});
    microfacet.parameters["eta"] = Value::Scalar(kEta);
    microfacet.parameters["alpha_b"] = Value::Scalar(kBeckmannAlpha);
    microfacet.parameters["alpha_g"] = Value::Scalar(kGgxAlpha);

    std::vector<Strategy> s;
    s.push_back({"uniform_hemisphere", UniformHemisphere(u0, u1), {}});
    Expr r = Sqrt(u0);
    Expr phi = 2 * ctx.Pi() * u1;
    s.push_back({"unit_disk", MakeVector({r * Cos(phi), r * Sin(phi)}), {}});
    {
        Expr v0 = Vec3(ctx, "v0");
        Expr v1 = Vec3(ctx, "v1");
        Expr v2 = Vec3(ctx, "v2");
        Bindings b;
        b.parameters["v0"] = Value::Vector({0.5, -1, 2});
        b.parameters["v1"] = Value::Vector({2, 0.25, 1});
        b.parameters["v2"] = Value::Vector({-1, 1, 3});
        Expr root = Sqrt(u0);
        s.push_back({"triangle", v0 + (1 - root) * (v1 - v0) + (u1 * root) * (v2 - v0), b});
    }
    {
        Expr theta = ctx.Pi() * u0;
        s.push_back({"sphere_phi_theta",
                     MakeVector({Sin(theta) * Cos(phi), Sin(theta) * Sin(phi), Cos(theta)}),
                     {}});
    }
    s.push_back({"cosine", CosineHemisphere(u0, u1), {}});
    for (int n : {1, 2, 4, 8, 12}) {
        s.push_back({"phong_" + std::to_string(n), Spherical(Pow(u0, Rational(1, n + 1)), u1), {}});
    }
    s.push_back({"blinn_phong",
                 Reflect(wo, Spherical(Pow(u0, Rational(1, kBlinnPhongExponent + 1)), u1)),
                 microfacet});
    {
        Expr cosMax = ctx.Parameter("cos_max");
        Bindings b;
        b.parameters["cos_max"] = Value::Scalar(kConeCosMax);
        s.push_back({"cone", Spherical(1 - u0 * (1 - cosMax), u1), b});
    }
    Expr beckmann = Spherical(BeckmannCos(u0, alphaB), u1);
    s.push_back({"beckmann_normal", beckmann, microfacet});
    s.push_back({"beckmann_reflection", Reflect(wo, beckmann), microfacet});
    s.push_back({"beckmann_refraction", Refract(wo, beckmann, eta), microfacet});
    {
        Expr z = 1 - 2 * u0;
        s.push_back({"uniform_sphere", Spherical(z, u1), {}});
    }
    {
        Expr a = 2 * u0 - 1;
        Expr b = 2 * u1 - 1;
        Expr wedge = Lt(Abs(b), Abs(a));
        Expr radius = Select(wedge, a, b);
        Expr angle = Select(wedge, ctx.Pi() / 4 * (b / a), ctx.Pi() / 2 - ctx.Pi() / 4 * (a / b));
        s.push_back(
            {"concentric_disk", MakeVector({radius * Cos(angle), radius * Sin(angle)}), {}});
    }
    Expr ggx = Spherical(GgxCos(u0, alphaG), u1);
    s.push_back({"ggx_normal", ggx, microfacet});
    s.push_back({"ggx_reflection", Reflect(wo, ggx), microfacet});
    s.push_back({"ggx_refraction", Refract(wo, ggx, eta), microfacet});
    s.push_back({"mix_cosine_uniform", Mixture(CosineHemisphere, UniformHemisphere, u0, u1), {}});
    s.push_back({"mix_cosine_phong8", Mixture(CosineHemisphere, Phong8, u0, u1), {}});
    return s;
}

} // namespace aether::symbolic::catalog
