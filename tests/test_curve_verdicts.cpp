// What the stress-strain analysis claims from a record: a peak only when the stress fell after
// its highest value, a Poisson ratio only inside (-1, 0.5), with the cause when it is not.
#include <gtest/gtest.h>

#include <cmath>

#include "lab/test_curve.hpp"

namespace demdfn {
namespace {

// A linear elastic record: stress E strain, lateral strain -nu strain, then (optionally) a
// fall after the peak; `breaks` bonds broken from row `break_row` on.
std::vector<CurveRow> record(double nu, bool falls, std::uint64_t breaks = 0,
                             std::size_t break_row = 1000) {
  std::vector<CurveRow> rows;
  for (int k = 0; k <= 40; ++k) {
    CurveRow r;
    r.step = static_cast<std::uint64_t>(k);
    r.axial_strain = r.gauge_axial_strain = 1e-5 * k;
    r.axial_stress = r.gauge_axial_stress = 30e9 * r.axial_strain;
    r.gauge_lateral_strain = -nu * r.gauge_axial_strain;
    r.force_top = r.force_bottom = r.axial_stress;
    r.broken_tension = static_cast<std::size_t>(k) >= break_row ? breaks : 0;
    rows.push_back(r);
  }
  if (falls)
    for (int k = 1; k <= 5; ++k) {
      CurveRow r = rows.back();
      r.step += 1;
      r.axial_strain += 1e-6;
      r.axial_stress *= 0.97;
      rows.push_back(r);
    }
  return rows;
}

TEST(CurveVerdicts, NoPeakWhenTheStressNeverFell) {
  const CurveResults rising = analyse_curve(record(0.2, false), 0.1, 0.5);
  EXPECT_TRUE(rising.has_peak);
  EXPECT_FALSE(rising.peak_reached);
  const CurveResults fallen = analyse_curve(record(0.2, true), 0.1, 0.5);
  EXPECT_TRUE(fallen.peak_reached);  // 0.97^2 < 0.95 of the peak after two rows
}

TEST(CurveVerdicts, PoissonRatioOutsideTheRangeIsInvalidWithItsCause) {
  const CurveResults ok = analyse_curve(record(0.2, true), 0.1, 0.5);
  EXPECT_NEAR(ok.poisson_ratio, 0.2, 1e-12);
  EXPECT_TRUE(ok.poisson_valid);
  EXPECT_TRUE(ok.poisson_note.empty());
  for (double nu : {0.5, 0.7, -1.0, -1.5}) {
    const CurveResults bad = analyse_curve(record(nu, true), 0.1, 0.5);
    EXPECT_FALSE(bad.poisson_valid) << nu;
    EXPECT_NE(bad.poisson_note.find("outside (-1, 0.5)"), std::string::npos) << bad.poisson_note;
    EXPECT_NE(bad.poisson_note.find("no bond broke"), std::string::npos) << bad.poisson_note;
  }
  // Bonds breaking inside the fit range (rows 4 to 20 here) are named as the cause.
  const CurveResults cracked = analyse_curve(record(0.8, true, 12, 10), 0.1, 0.5);
  EXPECT_FALSE(cracked.poisson_valid);
  EXPECT_NE(cracked.poisson_note.find("12 bond(s) broke within the fit range"), std::string::npos)
      << cracked.poisson_note;
  EXPECT_TRUE(poisson_ratio_valid(0.49));
  EXPECT_FALSE(poisson_ratio_valid(std::nan("")));
}

}  // namespace
}  // namespace demdfn
