#pragma once
// The repository's bundled data for tests that read it through the file
// readers (fixtures.hpp holds hand-filled parameter sets instead).

#include <string>
#include <vector>

#include "terramob/io/terrain_db_reader.hpp"
#include "terramob/io/vehicle_reader.hpp"

namespace terramob::testing {

/// terrain_db/ of the source tree, loaded once.
inline const TerrainDatabase& BundledTerrainDb() {
  static const TerrainDatabase db =
      TerrainDatabase::LoadDirectory(std::string(TERRAMOB_SOURCE_DIR) + "/terrain_db");
  return db;
}

/// vehicles/fed_alpha.ini of the source tree, read once.
inline const VehicleParams& BundledFedAlpha() {
  static const VehicleParams vehicle =
      ReadVehicleFile(std::string(TERRAMOB_SOURCE_DIR) + "/vehicles/fed_alpha.ini");
  return vehicle;
}

/// The ids of the seven KRC 2018 soils in terrain_db/krc_2018.csv (the
/// asphalt row left out).
inline const std::vector<std::string>& KrcSoilIds() {
  static const std::vector<std::string> ids = {"krc_fgs_dry_2018_06_05", "krc_fgs_wet_2018_06_05",
                                               "krc_cgs_dry_2018_06_05", "krc_2ns_sand_2018_06_01",
                                               "krc_fgs_dry_2018_06_29", "krc_fgs_wet_2018_06_29",
                                               "krc_cgs_dry_2018_06_29"};
  return ids;
}

}  // namespace terramob::testing
