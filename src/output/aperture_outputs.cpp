#include "output/aperture_outputs.hpp"

#include <fmt/core.h>

#include <map>

#include "io/csv_writer.hpp"
#include "plot/line_plot.hpp"
#include "plot/palette.hpp"

namespace demdfn {

void write_aperture_csv(const std::filesystem::path& path, const std::vector<ApertureRow>& rows) {
  std::filesystem::path partial = path;
  partial += ".partial";
  {
    CsvWriter csv(partial, {"step", "time_s", "fracture_id", "pairs", "mean_opening", "max_opening",
                            "mean_slip", "max_abs_slip"});
    for (const ApertureRow& r : rows)
      csv.row(r.step, r.time, r.fracture_id, r.pairs, r.mean_opening, r.max_opening, r.mean_slip,
              r.max_abs_slip);
    csv.close();
  }
  std::filesystem::rename(partial, path);
}

void write_aperture_png(const std::filesystem::path& path, const std::vector<ApertureRow>& rows) {
  // Series in the order the fractures first appear (the coupling report's order).
  std::vector<std::int64_t> ids;
  std::map<std::int64_t, std::size_t> slot;
  std::vector<std::vector<double>> t, opening;
  std::size_t steps = 0;
  std::uint64_t last_step = 0;
  for (const ApertureRow& r : rows) {
    if (steps == 0 || r.step != last_step) ++steps;
    last_step = r.step;
    auto [it, added] = slot.emplace(r.fracture_id, ids.size());
    if (added) {
      ids.push_back(r.fracture_id);
      t.emplace_back();
      opening.emplace_back();
    }
    if (it->second >= static_cast<std::size_t>(plot::palette_size)) continue;
    t[it->second].push_back(r.time);
    opening[it->second].push_back(r.mean_opening);
  }
  if (steps < 2) return;
  plot::LinePlot p;
  const std::size_t shown = std::min<std::size_t>(ids.size(), plot::palette_size);
  p.title = ids.size() > shown
                ? fmt::format("crack aperture: mean opening (first {} of {} fractures)", shown,
                              ids.size())
                : std::string("crack aperture: mean opening of the joint pairs");
  p.x_axis = {"time (ms)", 1e3};
  p.y_axis = {"mean opening (um)", 1e6};
  for (std::size_t k = 0; k < shown; ++k)
    p.add(fmt::format("fracture {}", ids[k]), t[k], opening[k]);
  p.add_horizontal_line(0.0, "");
  p.save_png(path.string(), 1200, 800);
}

}  // namespace demdfn
