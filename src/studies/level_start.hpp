#pragma once
/// The start of a Monte Carlo sample's level state (docs/MODEL.md V3, "Warm
/// start from a nearby terrain"): the unit's nominal state carried to the
/// sample's drawn terrain by a quadratic in each drawn parameter, through the
/// level states of the unit's terrain with that parameter at the values of
/// its law at the normal scores -1, 0 (the unit's value) and +1, solved once
/// per unit. The quadratics add (no cross terms):
///   x(p) = x0 + sum_k [l_k,-(p_k) (x_k,- - x0) + l_k,+(p_k) (x_k,+ - x0)],
/// with l_k,-, l_k,+ Lagrange's basis polynomials of the nodes below, unit
/// value, above (Press et al., Numerical Recipes, 3rd ed., 2007, sect.
/// 3.2), for x = the DP that starts V3, each axle's load, and each tire's
/// load and unknown (z0 rigid, delta elastic) where the three states share
/// the tire's mode. A start is only a start: the solve stops on its own
/// tolerances (the state within them of the cold one), and a predicted
/// value that is not finite, or not positive where it must be, is the
/// nominal one. Deterministic: the same start on every thread and rank.

#include <vector>

#include "terramob/studies/uq.hpp"
#include "terramob/vehicle/vehicle_solver.hpp"

namespace terramob {

class LevelStart {
 public:
  /// Nothing to start from yet: Predict gives a default state (build one
  /// with a constructor below before predicting).
  LevelStart() = default;
  /// The nominal state alone: Predict gives it for every terrain.
  explicit LevelStart(const VehicleState& nominal) : nominal_(nominal) {}
  /// From the unit's mobile nominal level state at `slip_limit` on
  /// `unit_terrain`: solves, started from it, the level states at the
  /// other two values of each spread (2 solves per parameter). A parameter
  /// whose terrain the model refuses, whose state is not mobile, or whose
  /// values coincide is left out.
  LevelStart(const VehicleParams& vehicle, const VehicleOptions& options,
             const TerrainParams& unit_terrain, const VehicleState& nominal, double slip_limit,
             const std::vector<UnitSampler::TerrainSpread>& spreads);

  /// The start of the level state of a sample with terrain `drawn` (the
  /// unit's terrain with the spread parameters drawn) into *start.
  void Predict(const TerrainParams& drawn, VehicleState* start) const;

  /// The parameters the start follows.
  std::size_t parameters() const { return axes_.size(); }

 private:
  struct Axis {
    std::size_t index = 0;                      ///< TerrainNumericColumns() index
    double below = 0.0, at = 0.0, above = 0.0;  ///< [SI] the nodes
    VehicleState state_below, state_above;
  };
  VehicleState nominal_;
  std::vector<Axis> axes_;
};

}  // namespace terramob
