#include "terramob/vehicle/nested_start.hpp"

#include <algorithm>

namespace terramob {

bool UsesNestedStart(const VehicleParams& vehicle, const TerrainParams& terrain,
                     const VehicleOptions& options) {
  const bool two_driven_axles =
      vehicle.axles.size() == 2 && std::all_of(vehicle.axles.begin(), vehicle.axles.end(),
                                               [](const AxleParams& axle) { return axle.driven; });
  const PressureSinkageForm form = terrain.Form();
  const bool quadrature =
      form == PressureSinkageForm::kBekker || form == PressureSinkageForm::kEquivalent;
  return options.nested_start && two_driven_axles && quadrature &&
         options.wheel.quadrature_points > kNestedQuadraturePoints;
}

VehicleOptions NestedStartOptions(const VehicleOptions& options) {
  VehicleOptions coarse = options;
  coarse.nested_start = false;
  coarse.wheel.quadrature_points = kNestedQuadraturePoints;
  coarse.wheel.vertical_tolerance =
      std::max(options.wheel.vertical_tolerance, kNestedVerticalTolerance);
  coarse.drawbar_tolerance = std::max(options.drawbar_tolerance, kNestedDrawbarTolerance);
  return coarse;
}

}  // namespace terramob
