#pragma once
/// The equilibrium gradeability (b) with the slope as V3's unknown
/// (docs/MODEL.md V3, "Gradeability with the slope as the unknown"): the
/// drawbar held at 0, each step one residual
///   r(alpha) = DP delivered / W of VehicleModel::SolveAtDrawbar(limit, alpha, 0),
/// secant steps from the rule's atan(D(0)) through (0, D(0)). At r = 0 the
/// state is the V3 equilibrium with DP = 0, which is what D(alpha) = 0 asks
/// (gradeability.hpp); the search of D by full V3 solves at each probed
/// slope iterates a drawbar that the root does not need.

#include "terramob/products/gradeability.hpp"

namespace terramob {

/// True with the slope [rad] of |r| <= drawbar_tolerance / 2 in *alpha_rad,
/// which puts |D(alpha)| within drawbar_tolerance wherever V3's residual
/// slope dg/dDP is at most -0.5 (the limit state's own slope stands for
/// it; -0.97 to -0.99 for the FED-Alpha). Only where the limit alone is
/// searched (level.slips of one slip) and its state is mobile with such a
/// slope; false, for gradeability.cpp's bracketed search to decide, at a
/// residual state that is not mobile, a slope reaching
/// +-options.max_slope_deg, a step along which r does not fall, or 8 steps.
/// Adds one to *solves per residual.
bool SolveGradeAtZeroDrawbar(const VehicleModel& model, const SlopeHoldLevel& level,
                             const GradeabilityOptions& options, double* alpha_rad, int* solves);

}  // namespace terramob
