#pragma once
/// The nested start of a cold V3 solve (docs/MODEL.md V3, "Nested start"):
/// a vehicle state solved from nothing (no previous state) is first solved
/// on a coarse model of the same vehicle and terrain — 4 Gauss points per
/// contour segment, the wheels' vertical balance to 1e-3 of the load, V3 to
/// 1e-2 W — and that state starts the model's own iteration (its drawbar
/// pull the first trial, its wheels the warm starts). This is nested
/// iteration (Briggs, Henson and McCormick, *A Multigrid Tutorial*, 2nd ed.,
/// SIAM 2000, sect. 3.1: a coarse solution as the initial guess of the
/// fine problem). The answer is the model's own, to its own tolerances: the
/// start only changes how many residuals it takes to get there.

#include "terramob/model/terrain.hpp"
#include "terramob/model/vehicle.hpp"
#include "terramob/model/vehicle_options.hpp"

namespace terramob {

/// Gauss points per contour segment of the coarse model.
inline constexpr int kNestedQuadraturePoints = 4;
/// [-] The coarse model's wheel vertical tolerance, relative to the load.
inline constexpr double kNestedVerticalTolerance = 1e-3;
/// [-] The coarse model's V3 tolerance, relative to the vehicle weight.
inline constexpr double kNestedDrawbarTolerance = 1e-2;

/// True when models of `vehicle` on `terrain` with `options` start their
/// cold solves nested: options.nested_start; two axles, both driven (V1 in
/// closed form, no free-rolling slip: the body balance of three or more
/// axles and the free-rolling torque search have tolerances of their own,
/// 1e-7 W and 1e-9, below the coarse wheels' 1e-3, and on the coarse model
/// they run long: docs/MODEL.md V3, "Nested start"); a soil with a
/// pressure-sinkage law (the contact integrals are quadratures; a hard
/// surface or a cone-index terrain has closed forms); and more Gauss points
/// than the coarse model's (with 4 or fewer it would cost as much as the
/// model).
bool UsesNestedStart(const VehicleParams& vehicle, const TerrainParams& terrain,
                     const VehicleOptions& options);

/// The coarse model's options: those of `options` with
/// kNestedQuadraturePoints, the vertical and V3 tolerances raised to
/// kNestedVerticalTolerance and kNestedDrawbarTolerance where they are
/// tighter, and no nested start of its own.
VehicleOptions NestedStartOptions(const VehicleOptions& options);

}  // namespace terramob
