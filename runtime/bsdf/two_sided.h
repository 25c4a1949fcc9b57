// Mitsuba's `twosided`: a one-sided material on each side of the surface. Seen from below
// (wo.z < 0), both directions are mirrored through the surface and handed to the back material,
// so the back behaves as if it were the front.
#pragma once

#include "bsdf/bsdf_flags.h"
#include "bsdf/conductor.h"
#include "bsdf/dielectric.h"
#include "bsdf/diffuse.h"
#include "bsdf/plastic.h"
#include "bsdf/rough_conductor.h"
#include "bsdf/rough_dielectric.h"
#include "bsdf/rough_plastic.h"
#include "math/rgb.h"
#include "math/vector.h"

#include <utility>
#include <variant>

namespace aether::rt {

// The materials that may sit on one side of a twosided one (Mitsuba forbids nesting it).
using OneSidedBsdf = std::variant<DiffuseBsdf, ConductorBsdf, RoughConductorBsdf, DielectricBsdf,
                                  RoughDielectricBsdf, PlasticBsdf, RoughPlasticBsdf>;

class TwoSidedBsdf {
public:
    TwoSidedBsdf(OneSidedBsdf front, OneSidedBsdf back)
        : front_(std::move(front)), back_(std::move(back)) {}

    Rgb Eval(Vec3f wo, Vec3f wi, TransportMode mode) const {
        const auto eval = [&](Vec3f o, Vec3f i) {
            return [o, i, mode](const auto& side) { return side.Eval(o, i, mode); };
        };
        if (wo.z > 0) {
            return std::visit(eval(wo, wi), front_);
        }
        if (wo.z < 0) {
            return std::visit(eval({wo.x, wo.y, -wo.z}, {wi.x, wi.y, -wi.z}), back_);
        }
        return Rgb(0);
    }
    BsdfFlags Flags() const {
        const auto flags = [](const auto& side) { return side.Flags(); };
        return std::visit(flags, front_) | std::visit(flags, back_);
    }
    // The material on one side, for textured parameters to be filled in (see material.h).
    OneSidedBsdf& Side(bool back) { return back ? back_ : front_; }
    const OneSidedBsdf& Side(bool back) const { return back ? back_ : front_; }

private:
    OneSidedBsdf front_, back_;
};

} // namespace aether::rt
