// The figures a structural geologist expects from `dfn stats --figures DIR` (src/plot types,
// physical units):
//   network.png          the traces, the nodes by class (I, Y, X, E, V) and the area, in the
//                        map's own orientation (y down for image-like maps);
//   rose_count.png       rose of trace orientations, sector area ~ number of traces;
//   rose_length.png      the same weighted by trace length;
//   ternary_nodes.png    the I-Y-X triangle (Sanderson & Nixon 2015) with lines of constant
//                        connections per branch;
//   ternary_branches.png the I-I / C-I / C-C branch triangle, same lines;
//   trace_lengths.png, branch_lengths.png
//                        complementary cumulative number per unit area against length
//                        (log-log), with the fitted power law, lognormal and exponential above
//                        the cut-off and their statistics (dfn/length_fits.hpp);
//   p21_map.png          P21 on a grid over the area (dfn/intensity_grid.hpp).
#pragma once
#include <string>
#include <vector>

#include "dfn/statistics.hpp"

namespace demdfn {

struct NetworkFigureOptions {
  std::string name;        // the map's name in titles (e.g. the file name)
  std::string unit = "m";  // of the coordinates, for axis labels
  int p21_cells = 20;      // cells along the area's longer side
};

// Writes the figures into `folder` (created) and returns their paths. `set` is the file's
// set, drawn as given; `stats` its statistics (with the topology).
std::vector<std::string> write_network_figures(const FractureSet& set, const DfnStatistics& stats,
                                               const std::string& folder,
                                               const NetworkFigureOptions& options = {});

}  // namespace demdfn
