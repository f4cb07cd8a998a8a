// The crack-aperture series of a run as a table and a figure (coupling/aperture_series.hpp).
#pragma once
#include <filesystem>
#include <vector>

#include "coupling/aperture_series.hpp"

namespace demdfn {

// step,time_s,fracture_id,pairs,mean_opening,max_opening,mean_slip,max_abs_slip. Written to a
// temporary file and renamed over `path`, so a reader never sees half a table.
void write_aperture_csv(const std::filesystem::path& path, const std::vector<ApertureRow>& rows);

// Mean opening versus time, one line per fracture (the first 8 when there are more: the
// palette's distinct colours). Writes nothing when fewer than two steps were sampled.
void write_aperture_png(const std::filesystem::path& path, const std::vector<ApertureRow>& rows);

}  // namespace demdfn
