#include "studies/level_start.hpp"

#include <cmath>

#include "terramob/core/error.hpp"
#include "terramob/model/terrain_columns.hpp"
#include "terramob/products/slope_hold.hpp"

namespace terramob {
namespace {

/// The level state of `terrain` at `slip` started from `nominal`, or nothing
/// when the model refuses the terrain or the state is not mobile.
bool SolveSide(const VehicleParams& vehicle, const VehicleOptions& options,
               const TerrainParams& terrain, const VehicleState& nominal, double slip,
               VehicleState* out) {
  try {
    const VehicleModel model(vehicle, terrain, options);
    *out = SolveWithoutHitchLiftOff(model, slip, 0.0, nominal.drawbar_N, &nominal);
  } catch (const InputError&) {
    return false;
  }
  return out->status == VehicleStatus::kOk && out->axles.size() == nominal.axles.size();
}

/// The quadratic's change from the unit's value x0: w_below (x_below - x0) +
/// w_above (x_above - x0).
double Correction(double x0, double w_below, double x_below, double w_above, double x_above) {
  return w_below * (x_below - x0) + w_above * (x_above - x0);
}

/// `value` when finite and positive, else `fallback`.
double PositiveOr(double value, double fallback) {
  return std::isfinite(value) && value > 0.0 ? value : fallback;
}

}  // namespace

LevelStart::LevelStart(const VehicleParams& vehicle, const VehicleOptions& options,
                       const TerrainParams& unit_terrain, const VehicleState& nominal,
                       double slip_limit, const std::vector<UnitSampler::TerrainSpread>& spreads)
    : nominal_(nominal) {
  if (nominal.status != VehicleStatus::kOk) return;
  for (const UnitSampler::TerrainSpread& spread : spreads) {
    Axis axis;
    axis.index = spread.index;
    TerrainParams below = unit_terrain, above = unit_terrain;
    try {
      SetTerrainFieldValueAt(&below, spread.index, spread.below);
      SetTerrainFieldValueAt(&above, spread.index, spread.above);
      Validate(below);
      Validate(above);
    } catch (const InputError&) {
      continue;  // a value outside the physical range: not followed
    }
    const std::optional<double> b = GetTerrainFieldSiAt(below, spread.index);
    const std::optional<double> a = GetTerrainFieldSiAt(unit_terrain, spread.index);
    const std::optional<double> c = GetTerrainFieldSiAt(above, spread.index);
    if (!b || !a || !c || !(*b < *a && *a < *c)) continue;
    axis.below = *b;
    axis.at = *a;
    axis.above = *c;
    if (!SolveSide(vehicle, options, below, nominal, slip_limit, &axis.state_below) ||
        !SolveSide(vehicle, options, above, nominal, slip_limit, &axis.state_above)) {
      continue;
    }
    axes_.push_back(std::move(axis));
  }
}

void LevelStart::Predict(const TerrainParams& drawn, VehicleState* start) const {
  *start = nominal_;
  if (axes_.empty()) return;
  double drawbar_N = nominal_.drawbar_N;
  for (const Axis& axis : axes_) {
    const std::optional<double> value = GetTerrainFieldSiAt(drawn, axis.index);
    if (!value || *value == axis.at) continue;
    const double p = *value;
    // Lagrange's basis polynomials of the nodes below, at, above, at p.
    const double w_below =
        (p - axis.at) * (p - axis.above) / ((axis.below - axis.at) * (axis.below - axis.above));
    const double w_above =
        (p - axis.below) * (p - axis.at) / ((axis.above - axis.below) * (axis.above - axis.at));
    const VehicleState& lo = axis.state_below;
    const VehicleState& hi = axis.state_above;
    drawbar_N += Correction(nominal_.drawbar_N, w_below, lo.drawbar_N, w_above, hi.drawbar_N);
    for (std::size_t k = 0; k < start->axles.size(); ++k) {
      const AxleState& n = nominal_.axles[k];
      const AxleState& l = lo.axles[k];
      const AxleState& h = hi.axles[k];
      AxleState& s = start->axles[k];
      s.load_N += Correction(n.load_N, w_below, l.load_N, w_above, h.load_N);
      s.wheel.load_N +=
          Correction(n.wheel.load_N, w_below, l.wheel.load_N, w_above, h.wheel.load_N);
      if (l.wheel.mode != n.wheel.mode || h.wheel.mode != n.wheel.mode) continue;
      // The unknown with the force it carries (W8, "Warm starts").
      s.wheel.vertical_N +=
          Correction(n.wheel.vertical_N, w_below, l.wheel.vertical_N, w_above, h.wheel.vertical_N);
      s.wheel.sinkage_m +=
          Correction(n.wheel.sinkage_m, w_below, l.wheel.sinkage_m, w_above, h.wheel.sinkage_m);
      s.wheel.deflection_m += Correction(n.wheel.deflection_m, w_below, l.wheel.deflection_m,
                                         w_above, h.wheel.deflection_m);
    }
  }
  start->drawbar_N = std::isfinite(drawbar_N) ? drawbar_N : nominal_.drawbar_N;
  for (std::size_t k = 0; k < start->axles.size(); ++k) {
    const AxleState& n = nominal_.axles[k];
    AxleState& s = start->axles[k];
    s.load_N = PositiveOr(s.load_N, n.load_N);
    s.wheel.load_N = PositiveOr(s.wheel.load_N, n.wheel.load_N);
    s.wheel.vertical_N = PositiveOr(s.wheel.vertical_N, n.wheel.vertical_N);
    s.wheel.sinkage_m = PositiveOr(s.wheel.sinkage_m, n.wheel.sinkage_m);
    if (n.wheel.mode == WheelMode::kElastic) {
      s.wheel.deflection_m = PositiveOr(s.wheel.deflection_m, n.wheel.deflection_m);
    }
  }
}

}  // namespace terramob
