// Numerical helpers for the BSDF models: the inverse error function and Gauss-Legendre rules.
#pragma once

#include <cmath>
#include <numbers>
#include <vector>

namespace aether::rt {

// Giles' single-precision approximation ("Approximating the erfinv function", GPU Computing
// Gems 2011), the one Dr.Jit uses, so sampled microfacet normals match Mitsuba's.
inline float ErfInv(float x) {
    float w = -std::log((1 - x) * (1 + x));
    float p;
    if (w < 5) {
        w -= 2.5f;
        p = 2.81022636e-08f;
        p = 3.43273939e-07f + p * w;
        p = -3.5233877e-06f + p * w;
        p = -4.39150654e-06f + p * w;
        p = 0.00021858087f + p * w;
        p = -0.00125372503f + p * w;
        p = -0.00417768164f + p * w;
        p = 0.246640727f + p * w;
        p = 1.50140941f + p * w;
    } else {
        w = std::sqrt(w) - 3;
        p = -0.000200214257f;
        p = 0.000100950558f + p * w;
        p = 0.00134934322f + p * w;
        p = -0.00367342844f + p * w;
        p = 0.00573950773f + p * w;
        p = -0.0076224613f + p * w;
        p = 0.00943887047f + p * w;
        p = 1.00167406f + p * w;
        p = 2.83297682f + p * w;
    }
    return p * x;
}

struct QuadratureRule {
    std::vector<float> nodes, weights; // on [-1, 1]
};

// The n-point Gauss-Legendre rule, exact for polynomials of degree 2n - 1; nodes by Newton's
// method on P_n in double precision from Tricomi's initial guesses.
inline QuadratureRule GaussLegendre(int n) {
    QuadratureRule rule;
    rule.nodes.resize(n);
    rule.weights.resize(n);
    for (int i = 0; i < n; ++i) {
        double x = -std::cos(std::numbers::pi * (i + 0.75) / (n + 0.5));
        double dp = 1;
        for (int it = 0; it < 100; ++it) {
            double p0 = 1, p1 = x;
            for (int k = 2; k <= n; ++k) {
                const double p2 = ((2 * k - 1) * x * p1 - (k - 1) * p0) / k;
                p0 = p1;
                p1 = p2;
            }
            dp = n * (x * p1 - p0) / (x * x - 1);
            const double step = p1 / dp;
            x -= step;
            if (std::abs(step) < 1e-15) {
                break;
            }
        }
        rule.nodes[i] = static_cast<float>(x);
        rule.weights[i] = static_cast<float>(2 / ((1 - x * x) * dp * dp));
    }
    return rule;
}

} // namespace aether::rt
