#pragma once
// The repository's bundled data for tests that read it through the file
// readers (fixtures.hpp holds hand-filled parameter sets instead).

#include <string>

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

}  // namespace terramob::testing
