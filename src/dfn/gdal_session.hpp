// Internal to the GDAL-backed files of src/dfn (map_crs.cpp, ogr_reader.cpp, gis_layers.cpp):
// drivers registered once, and GDAL's error printing silenced while demdfn calls it, its last
// message turned into ours.
#pragma once
#include <string>

namespace demdfn::gdal {

// Registers GDAL's drivers (once per process; thread-safe).
void register_drivers();

// While alive, GDAL errors are collected instead of printed.
class QuietErrors {
 public:
  QuietErrors();
  ~QuietErrors();
  QuietErrors(const QuietErrors&) = delete;
  QuietErrors& operator=(const QuietErrors&) = delete;
  // GDAL's last error message, or `fallback` when it gave none.
  static std::string last(const std::string& fallback = "no reason given");
};

}  // namespace demdfn::gdal
