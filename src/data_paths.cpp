#include "terramob/data_paths.hpp"

#include <sys/stat.h>

#include <cstdlib>

namespace terramob {
namespace {

bool IsDirectory(const std::string& path) {
  struct stat info {};
  return ::stat(path.c_str(), &info) == 0 && S_ISDIR(info.st_mode);
}

}  // namespace

std::string DefaultDataDir() {
  if (const char* env = std::getenv("TERRAMOB_DATA_DIR"); env && *env) return env;
  const std::string source = TERRAMOB_SOURCE_DATA_DIR;
  if (IsDirectory(source + "/terrain_db")) return source;
  return TERRAMOB_INSTALL_DATA_DIR;
}

std::string DefaultTerrainDbDir() { return DefaultDataDir() + "/terrain_db"; }

}  // namespace terramob
