// Strategies evaluated in float, as generated code may be, pass with the default (float)
// tolerances: the defaults are not tuned to double-precision closed forms only.
#include "direction_checks.h"
#include "reference_pdfs.h"
#include "require.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

using namespace aether::stats;

namespace {

constexpr float kPiF = std::numbers::pi_v<float>;

float PhiToU(float y, float x) {
    float u = std::atan2(y, x) / (2 * kPiF);
    return u < 0 ? u + 1 : u;
}

// GGX normals (closed_form.cpp's algebra) with every operation in float.
DirectionStrategy GGXNormalsFloat(float alpha) {
    DirectionStrategy s;
    s.name = "GGX normals (float) alpha=" + std::to_string(alpha);
    float a2 = alpha * alpha;
    s.sample = [a2](Vec2d u) -> std::optional<DirectionSample> {
        auto u0 = static_cast<float>(u.x), phi = 2 * kPiF * static_cast<float>(u.y);
        float d = 1 + (a2 - 1) * u0;
        float cos = std::sqrt((1 - u0) / d), sin = std::sqrt(a2 * u0 / d);
        return DirectionSample{{sin * std::cos(phi), sin * std::sin(phi), cos},
                               cos * d * d / (kPiF * a2)};
    };
    s.pdf = [a2](Vec3d h) {
        auto x = static_cast<float>(h.x), y = static_cast<float>(h.y), z = static_cast<float>(h.z);
        if (!(z > 0))
            return 0.0;
        float t = a2 * z * z + x * x + y * y;
        return static_cast<double>(a2 * z / (kPiF * t * t));
    };
    s.invert = [a2](Vec3d h, Vec2d* u) {
        auto x = static_cast<float>(h.x), y = static_cast<float>(h.y), z = static_cast<float>(h.z);
        if (!(z > 0))
            return 0;
        float s2 = x * x + y * y;
        u[0] = {s2 / (a2 * z * z + s2), PhiToU(y, x)};
        return 1;
    };
    return s;
}

} // namespace

TEST_CASE("GGX normals in float precision") {
    for (float alpha : {0.1f, 0.5f}) {
        DirectionCheckOptions o; // float tolerances
        o.seed = 51;
        o.inSupport = [](Vec3d x) { return x.z >= 0; };
        DirectionStrategy s = GGXNormalsFloat(alpha);
        for (const CheckResult& r : RunDirectionChecks(s, o))
            AETHER_CHECK_PASSES(r);
        AETHER_CHECK_PASSES(
            CheckClosedForm(s, [alpha](Vec3d h) { return reference::GGXNormal(h, alpha); }, o));
    }
}
