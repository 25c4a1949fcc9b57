// The density of a lowered strategy at any point, by the symbolic engine's inverter or, when
// the strategy supplies one, by its own inverse, which is then verified by round trips.
#pragma once

#include "lower/strategy_lowering.h"
#include "symbolic/pdf.h"

#include <optional>
#include <string>
#include <vector>

namespace aether::lower {

// DerivePdf with the preimage given (a user-supplied inverse): the Jacobian density at that
// preimage, guarded by the same forward-map check as derived inverses.
symbolic::Result<symbolic::PdfForm>
PdfWithInverse(symbolic::Expr output, symbolic::Expr point,
               const std::vector<symbolic::Expr>& inverse,
               const symbolic::GuardTolerance& tolerance = symbolic::GuardTolerance::Double(),
               symbolic::Expr accepted = {});

// A failed round trip of a user-supplied inverse: where, and what came back.
struct RoundTripFailure {
    std::vector<double> u;
    std::vector<double> back;
};

// Checks inverse(sample(u)) = u at `count` seeded points u inside the unit cube (away from its
// faces, where polar maps are singular), with the strategy's parameters bound to fixed
// values. Returns the first failure, if any. For strategies without discrete choices that use
// every dimension they draw.
std::optional<RoundTripFailure> VerifyInverse(const LoweredStrategy& strategy, symbolic::Expr point,
                                              const std::vector<symbolic::Expr>& inverse,
                                              int count = 1000);

// Whether every point the strategy samples has exactly one preimage, over all its branches
// (forms[b] is branch b's pdf), that passes its guard, so that the choices' probability times
// the Jacobian density at the sample is the pdf there (a mixture's is not: its branches
// overlap). Established at seeded samples, with the parameters bound as for VerifyInverse.
bool IsOneToOne(const LoweredStrategy& strategy, symbolic::Expr point,
                const std::vector<symbolic::PdfForm>& forms);

} // namespace aether::lower
