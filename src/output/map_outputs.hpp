// The files of a coordination map (measure/coordination_map.hpp): CSV, PNG and VTI; the
// columns and arrays are listed there and in docs/outputs.md.
#pragma once
#include <filesystem>
#include <string>
#include <vector>

#include "dfn/mauldon.hpp"
#include "measure/coordination_map.hpp"

namespace demdfn {

void write_map_csv(const std::filesystem::path& path, const CoordinationMap& map,
                   const std::vector<MauldonEstimate>* mauldon = nullptr);
void write_map_png(const std::filesystem::path& path, const CoordinationMap& map,
                   const FractureSet* truth = nullptr, const std::string& title = {});
void write_map_vti(const std::filesystem::path& path, const CoordinationMap& map);

}  // namespace demdfn
