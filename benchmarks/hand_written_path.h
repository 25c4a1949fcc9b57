// The path tracer of examples/integrators/path.aeth written by hand the way pbrt or Mitsuba
// write one: a single loop that carries the path's throughput and keeps no vertices. Its
// estimator has the expectation of the generated one (camera ray, then at every vertex one
// emitter sample and one BSDF sample weighted by the power heuristic, weight 1 for Dirac lobes
// and point lights, Russian roulette after five segments with q = min(0.95, max throughput)
// and q in the BSDF sample's density, emitters chosen by power, sphere lights through their
// cone), drawn from the same runtime pieces, so the two differ only in how the integrator is
// written.
#pragma once

#include "integrator/render_scene.h"
#include "math/rgb.h"
#include "math/vector.h"
#include "sampler/sampler.h"

#include <cstdint>

namespace aether::bench {

// Radiance through film position pFilm of pixel (x, y); maxDepth counts segments as Mitsuba's
// max_depth does (-1: unbounded, which is 63 here as in path.aeth).
rt::Rgb HandWrittenPathRadiance(const rt::RenderScene& scene, int maxDepth, rt::Vec2f pFilm, int x,
                                int y, rt::Sampler& sampler);

// Rays the tracer above casts: one render of the whole film with the same samples, on one
// thread, through a copy of the tracer that counts (the measured one does not).
struct RayCounts {
    uint64_t closest = 0, shadow = 0, samples = 0;
    double PerSample(uint64_t rays) const {
        return samples ? static_cast<double>(rays) / static_cast<double>(samples) : 0.0;
    }
};
RayCounts CountHandWrittenPathRays(const rt::RenderScene& scene, int maxDepth, int width,
                                   int height, int spp);

} // namespace aether::bench
