#pragma once
/// Options of the vehicle equilibrium (MODEL.md MP1, V1-V3), with defaults.

#include "terramob/model/wheel_options.hpp"

namespace terramob {

struct VehicleOptions {
  WheelOptions wheel;  ///< single-wheel model options
  /// MODEL.md MP1: a wheel in a preceding wheel's path runs on its rut (zu, pu);
  /// false gives every wheel virgin soil (--no-multipass).
  bool multipass = true;
  /// V3 tolerance on the drawbar pull / load-transfer fixed point, relative
  /// to the vehicle weight: |DP_(k+1) - DP_k| <= tol W (1e-6 W = 0.05 N for
  /// the FED-Alpha, four orders below the resolution of a drawbar test).
  double drawbar_tolerance = 1e-6;
  int max_iterations = 50;  ///< V3 iterations before "not-converged"
  /// MODEL.md V3, "Nested start": a solve with no previous state starts from
  /// the same solve on a coarse model (vehicle/nested_start.hpp). The answer
  /// is the same to the tolerances; false solves from the guess alone.
  bool nested_start = true;
};

/// Checks the bounds and the wheel options; throws InputError naming the option.
void Validate(const VehicleOptions& options);

/// The model switches every model command offers (the CLI's --no-multipass,
/// --bulldozing, --rigid-tire, --quadrature-points, --cone-index-traction,
/// --normal-stress, --wong-reece-c1 and --wong-reece-c2; the Python module's
/// keywords multipass, bulldozing, ..., wong_reece_c2), the other options at
/// their defaults.
struct ModelSwitches {
  bool multipass = true;    ///< VehicleOptions::multipass
  bool bulldozing = false;  ///< WheelOptions::bulldozing (MODEL.md W6)
  bool rigid_tire = false;  ///< TireModeSelection::kRigidOnly instead of kAuto
  int quadrature_points = WheelOptions{}.quadrature_points;  ///< per contour segment, 2..64
  /// WheelOptions::cone_index_traction: the relation on cone-index terrains (MODEL.md C4)
  ConeIndexTraction cone_index_traction = WheelOptions{}.cone_index_traction;
  /// WheelOptions::normal_stress: the rigid contour's distribution (MODEL.md W2b)
  NormalStressDistribution normal_stress = WheelOptions{}.normal_stress;
  WongReeceCoefficients wong_reece = WheelOptions{}.wong_reece;  ///< c1, c2 (W2b)
  /// WheelOptions::slope_bearing: slope factors on the soil's bearing (MODEL.md W9)
  SlopeBearing slope_bearing = WheelOptions{}.slope_bearing;
};

/// The VehicleOptions of `switches`, validated (throws InputError naming the option).
VehicleOptions MakeVehicleOptions(const ModelSwitches& switches);

}  // namespace terramob
