// The equal-area (phi, cos theta) grid of the chi-square test and the integration of a density
// over its cells. In these coordinates d(solid angle) = d phi d(cos theta), so a cell's
// probability is a plain double integral of the density.
#pragma once

#include "quadrature.h"
#include "vec.h"

#include <functional>
#include <vector>

namespace aether::stats {

struct SphereGrid {
    // 2N x N cells with N = 50: Mitsuba's chi2.py resolution (pbrt-v4 uses 20 x 10). An even
    // cos theta count puts a cell edge on the equator, so for hemispherical strategies no cell
    // straddles the edge of the support and every integrand is smooth within its cell.
    int phiRes = 100;
    int cosThetaRes = 50;

    int CellCount() const { return phiRes * cosThetaRes; }
    int CellIndex(Vec3d x) const;
    // The cell's extent: phi in [phi0, phi1], cos theta in [z0, z1].
    void CellBounds(int cell, double* phi0, double* phi1, double* z0, double* z1) const;
};

// The direction at (phi, cos theta).
Vec3d SphericalDirection(double phi, double cosTheta);

enum class CellQuadrature {
    AdaptiveSimpson, // the default; what every positive test uses
    Trapezoid4x4,    // the fixed rule that misses sharp lobes, kept to show it does
};

struct CellIntegrals {
    std::vector<double> probability; // per cell
    double total = 0;
    int64_t evaluations = 0;
    int exhaustedCells = 0; // cells whose integration stopped at the budget
};

struct CellIntegrationOptions {
    CellQuadrature quadrature = CellQuadrature::AdaptiveSimpson;
    SimpsonOptions simpson;
    // Per-cell work cap: about a second of pdf evaluations, far above what a smooth cell needs
    // (~10^3) and what an alpha = 0.01 lobe needs (~10^5); a cell that hits it is reported.
    int64_t maxEvaluationsPerCell = 20'000'000;
};

CellIntegrals IntegrateOverCells(const std::function<double(Vec3d)>& pdf, const SphereGrid& grid,
                                 const CellIntegrationOptions& options);

} // namespace aether::stats
