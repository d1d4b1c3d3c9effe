#pragma once
/// Quasi-static equilibrium of a whole vehicle at one slip (MODEL.md MP1
/// and V1-V3): multi-pass rut states front to rear, axle loads with load
/// transfer (V1), equal slip on all driven wheels (V2), free-rolling
/// undriven wheels at zero torque, and the drawbar-pull / load-transfer
/// coupling iterated to a tolerance (V3).

#include <cstddef>
#include <memory>
#include <vector>

#include "terramob/model/terrain.hpp"
#include "terramob/model/vehicle.hpp"
#include "terramob/model/vehicle_options.hpp"
#include "terramob/vehicle/compliant_axle_loads.hpp"
#include "terramob/wheel/wheel_result.hpp"
#include "terramob/wheel/wheel_terrain_model.hpp"

namespace terramob {

enum class VehicleStatus {
  kOk,
  kImmobilisedHub,    ///< a wheel's sinkage reached its hub
  kImmobilisedBelly,  ///< a wheel's sinkage reached the ground clearance
  /// V3, the axle loads or a wheel's balance did not converge, or the
  /// state's work budget ran out (MODEL.md, "Stopping rules of the nested solves")
  kNotConverged,
  /// No equilibrium with every axle load >= 0: the vehicle tips about its
  /// first or last axle (wheelie, nose-over); the loads are the tipping
  /// limit. A wheel off the ground of a 3+-axle vehicle whose other axles
  /// hold it is an equilibrium (load 0, status kOk), not this.
  kAxleLiftOff,
};
/// The number of VehicleStatus values (for tallies indexed by status).
inline constexpr std::size_t kVehicleStatusCount = 5;

const char* ToString(VehicleStatus status);

struct AxleState {
  double load_N = 0.0;     ///< [N] normal load on the axle (all its tires)
  double slip = 0.0;       ///< [-] the common slip (driven) or the free-rolling slip
  WheelResult wheel;       ///< one of its tires (all tires of an axle are equal)
  int tires = 2;           ///< tires on the axle
  int rut_from_axle = -1;  ///< index of the axle whose rut this one runs in, -1 virgin
  /// [m/N] dZ/dN of the axle's sinkage under its load (3+ axles, V1), for
  /// warm starts; 0 when unknown.
  double compliance_m_per_N = 0.0;
};

struct VehicleState {
  double slip = 0.0;                 ///< [-] common slip of the driven wheels
  double slope_rad = 0.0;            ///< [rad] uphill positive
  double weight_N = 0.0;             ///< [N] W
  double drawbar_N = 0.0;            ///< [N] DP = sum F - sum R - W sin(alpha) (V3)
  double thrust_N = 0.0;             ///< [N] sum F over all tires
  double resistance_N = 0.0;         ///< [N] F - DP (wheel resistances plus grade)
  double torque_Nm = 0.0;            ///< [N m] sum of wheel torques
  double tractive_efficiency = 0.0;  ///< [-] (DP + W sin alpha) v / sum T omega (N1), or 0
  double rut_depth_m = 0.0;          ///< [m] deepest sinkage under the last axle
  std::vector<AxleState> axles;
  VehicleStatus status = VehicleStatus::kOk;
  int iterations = 0;  ///< V3 iterations used
  /// [-] work spent on the state: wheel solves plus their contact-integral
  /// evaluations, bounded by the work budget (MODEL.md V3, "Stopping rules
  /// of the nested solves").
  long wheel_evaluations = 0;
  /// [-] dg/dDP of the V3 residual g(DP) = DP delivered - DP at the solution
  /// (the last secant), for warm starts; 0 when unknown.
  double residual_slope = 0.0;
  /// Heave and pitch of the body (V1 with three or more axles; unknown with two).
  BodyPosition body;

  double DrawbarCoeff() const { return drawbar_N / weight_N; }
  double ThrustCoeff() const { return thrust_N / weight_N; }
  double ResistanceCoeff() const { return resistance_N / weight_N; }
};

class VehicleModel {
 public:
  /// Pre: vehicle, terrain and options validated. Throws InputError when the
  /// terrain lacks a value the wheel model needs.
  VehicleModel(const VehicleParams& vehicle, const TerrainParams& terrain,
               const VehicleOptions& options = {});

  /// V3: the equilibrium at slip i on slope alpha, DP iterated with the axle
  /// loads. `drawbar_guess_N` starts the iteration (e.g. the previous slip's
  /// DP); `previous` (optional), a state at a nearby slip or slope, warm-starts
  /// the wheel solves and, with its residual slope, the first V3 step.
  /// Without `previous`, where VehicleOptions::nested_start applies
  /// (nested_start.hpp), the coarse model's state at the same slip and slope
  /// (from `drawbar_guess_N`) is the start when it is mobile; one that is not
  /// is discarded, work included, and the solve starts from the guess. None
  /// of these changes the answer beyond the tolerances.
  VehicleState Solve(double slip, double slope_rad, double drawbar_guess_N = 0.0,
                     const VehicleState* previous = nullptr) const;

  /// The state with the axle loads taken at a given drawbar pull DP (no V3
  /// iteration): DP in the result is then what the wheels deliver, and
  /// g(DP) = result.drawbar_N - drawbar_N is V3's residual there. `previous`
  /// (optional), as in Solve, warm-starts the wheel solves: from the same
  /// `previous` and with drawbar_N = the guess, the result is Solve's first
  /// residual.
  VehicleState SolveAtDrawbar(double slip, double slope_rad, double drawbar_N,
                              const VehicleState* previous = nullptr) const;

  /// The vehicle driving itself at slip i with the hitch free (it carries
  /// nothing) against an along-path force `force_N` at height `height_m`
  /// (the aerodynamic drag at its centre of pressure, docs/MODEL.md S2, S3):
  /// the axle loads of V1 with the moment force_N height_m in place of
  /// DP h_d (for three or more axles with the sinkages in series with the
  /// springs, compliant_axle_loads.hpp), and `drawbar_N` = sum F - sum R - W sin(alpha) -
  /// force_N, the pull left over: 0 at the operating point. `state` is
  /// overwritten; the wheels it holds (same vehicle) warm-start the solves.
  /// With force_N = 0 the root in slip of drawbar_N is the V3 equilibrium at
  /// DP = 0 (the self-propelled point). Status as Solve.
  void SolveWithPathForce(double slip, double slope_rad, double force_N, double height_m,
                          VehicleState* state) const;

  const VehicleParams& vehicle() const { return vehicle_; }
  const VehicleOptions& options() const { return options_; }
  const std::vector<std::string>& notes() const { return wheels_.front()->notes(); }

 private:
  class Ground;  ///< the AxleGround of one slip (vehicle_solver.cpp)
  void SolveWheels(double slip, const std::vector<double>& loads_N, VehicleState* state) const;
  void SolveAxle(std::size_t axle, double slip, double load_N, const WheelResult* hint,
                 VehicleState* state) const;
  RutState RutMet(std::size_t axle, const VehicleState& state) const;
  /// V1 for three or more axles with the wheels' sinkage (compliant_axle_loads.hpp),
  /// the along-path force `force_N` acting at `height_m`.
  CompliantLoadResult SolveCompliantLoads(double slip, double slope_rad, double force_N,
                                          double height_m, VehicleState* state) const;
  double FreeRollingSlip(std::size_t axle, double load_N, const RutState& rut, double slip_max,
                         double slope_rad, WheelResult* wheel, long* work) const;
  void Summarise(VehicleState* state) const;

  /// Solve's iteration from `previous` (may be null), with `work_spent`
  /// wheel work already counted against the state's budget.
  VehicleState SolveFrom(double slip, double slope_rad, double drawbar_guess_N,
                         const VehicleState* previous, long work_spent) const;

  VehicleParams vehicle_;
  VehicleOptions options_;
  /// The coarse model of the nested start (nested_start.hpp); null where
  /// it does not apply.
  std::shared_ptr<const VehicleModel> coarse_;
  /// One model per axle (its tire on the terrain), of the terrain's kind.
  std::vector<std::shared_ptr<const WheelTerrainModel>> wheels_;
  std::vector<int> rut_source_;  ///< per axle: preceding overlapping axle, -1 virgin
};

}  // namespace terramob
