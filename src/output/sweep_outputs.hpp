// The files of a window sweep (inversion/window_sweep.hpp): CSV, PNG and JSON.
#pragma once
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "inversion/window_sweep.hpp"

namespace demdfn {

// ratio,radius_m,windows,cracked,cracks,merged,missed,false_positives,dfn_error,
// mean_crack_error,first_difference (NaN in the last row),mauldon_windows,mauldon_n,
// mauldon_m,mauldon_mean_length_m,mauldon_p21,mauldon_p20
void write_sweep_csv(const std::filesystem::path& path, const SweepResult& sweep);
void write_sweep_png(const std::filesystem::path& path, const SweepResult& sweep,
                     const std::string& title = {});
nlohmann::json sweep_json(const SweepResult& sweep);

}  // namespace demdfn
