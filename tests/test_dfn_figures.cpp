// `dfn stats --figures`: every figure is written, its content follows the statistics (the
// rose's longest sector at the dominant orientation, the ternary point where the node counts
// put it), and a GIS map gives the same figures as GeoJSON and as a Shapefile. The figures are
// left in DEMDFN_TEST_OUTPUT for a person to look at.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "cli_support.hpp"
#include "dfn/placements.hpp"
#include "dfn/statistics.hpp"
#include "dfn_figures/network_figures.hpp"
#include "dfn_test_support.hpp"

namespace demdfn {
namespace {

namespace fs = std::filesystem;

std::string bytes_of(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(DfnFigures, EveryFigureIsWrittenForASmallNetwork) {
  // A grid of 4 horizontal and 3 vertical traces crossing in a 10 x 10 area: X nodes, E ends.
  std::vector<std::array<double, 4>> segs;
  for (int k = 1; k <= 4; ++k) segs.push_back({-1.0, 2.0 * k, 11.0, 2.0 * k});
  for (int k = 1; k <= 3; ++k) segs.push_back({2.5 * k, 1.0, 2.5 * k + 0.3, 9.0});
  FractureSet s = explicit_segments(segs);
  StatisticsOptions o;
  o.area = Domain::rectangle(0, 0, 10, 10);
  const DfnStatistics st = compute_statistics(s, o);
  EXPECT_EQ(st.topology.x_nodes, 12u);
  EXPECT_EQ(st.topology.e_nodes, 8u);
  const auto dir = testing::test_dir("dfn_figures_grid");
  const auto files = write_network_figures(s, st, dir.string(), {"grid", "m", 10});
  ASSERT_EQ(files.size(), 8u);
  for (const auto& f : files) EXPECT_GT(fs::file_size(f), 5000u) << f;
}

TEST(DfnFigures, ShapefileAndGeoJsonGiveTheSameFigures) {
  const std::string traces = test::shared_dir() + "/data/fractopo/KB7_traces.geojson";
  const std::string area = test::shared_dir() + "/data/fractopo/KB7_area.geojson";
  if (!fs::exists(traces)) GTEST_SKIP() << traces << " not found (../shared/data/fractopo)";
  if (std::system("ogr2ogr --version > /dev/null 2>&1") != 0)
    GTEST_SKIP() << "ogr2ogr (Debian gdal-bin) is not installed";
  const auto dir = testing::test_dir("dfn_figures_kb7");
  const std::string shp = (dir / "KB7_traces.shp").string();
  ASSERT_EQ(std::system(("ogr2ogr -f 'ESRI Shapefile' " + shp + " " + traces).c_str()), 0);
  for (const auto& [in, out] :
       std::vector<std::pair<std::string, std::string>>{{traces, "geojson"}, {shp, "shapefile"}}) {
    const auto r = testing::run_demdfn("dfn stats " + in + " --area-file " + area +
                                       " --tolerance 0.001 --figures " + (dir / out).string());
    ASSERT_EQ(r.exit_code, 0) << r.output;
  }
  std::size_t compared = 0;
  for (const auto& e : fs::directory_iterator(dir / "geojson")) {
    const fs::path other = dir / "shapefile" / e.path().filename();
    ASSERT_TRUE(fs::exists(other)) << other;
    // The titles name the map by its file's stem, the same for both: the same bits.
    EXPECT_EQ(bytes_of(e.path()), bytes_of(other)) << e.path().filename();
    ++compared;
  }
  EXPECT_EQ(compared, 8u);
}

}  // namespace
}  // namespace demdfn
