#include "sphere_grid.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace aether::stats {

int SphereGrid::CellIndex(Vec3d x) const {
    double phi = std::atan2(x.y, x.x);
    if (phi < 0)
        phi += 2 * std::numbers::pi;
    int i = std::clamp(static_cast<int>(phi / (2 * std::numbers::pi) * phiRes), 0, phiRes - 1);
    double z = std::clamp(x.z / Length(x), -1.0, 1.0);
    int j = std::clamp(static_cast<int>((z + 1) / 2 * cosThetaRes), 0, cosThetaRes - 1);
    return j * phiRes + i;
}

void SphereGrid::CellBounds(int cell, double* phi0, double* phi1, double* z0, double* z1) const {
    int i = cell % phiRes, j = cell / phiRes;
    *phi0 = 2 * std::numbers::pi * i / phiRes;
    *phi1 = 2 * std::numbers::pi * (i + 1) / phiRes;
    *z0 = -1 + 2.0 * j / cosThetaRes;
    *z1 = -1 + 2.0 * (j + 1) / cosThetaRes;
}

Vec3d SphericalDirection(double phi, double cosTheta) {
    // (1 - z)(1 + z) rather than 1 - z^2 keeps sin theta accurate at the poles, where sharp
    // lobes about the normal live.
    double sinTheta = std::sqrt(std::max(0.0, (1 - cosTheta) * (1 + cosTheta)));
    return {sinTheta * std::cos(phi), sinTheta * std::sin(phi), cosTheta};
}

CellIntegrals IntegrateOverCells(const std::function<double(Vec3d)>& pdf, const SphereGrid& grid,
                                 const CellIntegrationOptions& options) {
    CellIntegrals result;
    result.probability.resize(grid.CellCount());
    auto f = [&](double phi, double z) { return pdf(SphericalDirection(phi, z)); };
    for (int cell = 0; cell < grid.CellCount(); ++cell) {
        double phi0, phi1, z0, z1;
        grid.CellBounds(cell, &phi0, &phi1, &z0, &z1);
        double p = 0;
        if (options.quadrature == CellQuadrature::Trapezoid4x4) {
            p = Trapezoid2D(f, phi0, phi1, z0, z1, 4);
            result.evaluations += 16;
        } else {
            QuadratureBudget budget{options.maxEvaluationsPerCell, 0};
            p = AdaptiveSimpson2D(f, phi0, phi1, z0, z1, options.simpson, budget);
            result.evaluations += budget.evaluations;
            result.exhaustedCells += budget.Exhausted() ? 1 : 0;
        }
        result.probability[cell] = p;
        result.total += p;
    }
    return result;
}

} // namespace aether::stats
