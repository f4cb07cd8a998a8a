// The files of a window sweep (inversion/window_sweep.hpp): CSVs of the sizes and of every
// draw, PNG and JSON.
#pragma once
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "inversion/window_sweep.hpp"

namespace demdfn {

// ratio,radius_m,windows,cracked,cracks,merged,missed,false_positives (the first phase's map),
// dfn_error (mean over the draws),mean_crack_error (first phase),first_difference (NaN in the
// last row),mauldon_windows,mauldon_n,mauldon_m,mauldon_mean_length_m,mauldon_p21,
// mauldon_p20,draws,dfn_error_std,dfn_error_p10,dfn_error_p90,mean_windows,
// mean_member_visits,map_cpu_seconds
void write_sweep_csv(const std::filesystem::path& path, const SweepResult& sweep);
// ratio,draw,phase_x,phase_y,windows,cracked,cracks,merged,missed,false_positives,
// member_visits,estimated_length_m,dfn_error: one row per map.
void write_sweep_draws_csv(const std::filesystem::path& path, const SweepResult& sweep);
void write_sweep_png(const std::filesystem::path& path, const SweepResult& sweep,
                     const std::string& title = {});
nlohmann::json sweep_json(const SweepResult& sweep);

}  // namespace demdfn
