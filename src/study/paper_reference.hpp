// What Xu et al. (2021) report for each study, as the reports quote it ("Guidelines for
// optimal measurement window selection" and "Method verification and application").
// Comparison values only: nothing in demdfn is tuned to them.
#pragma once

namespace demdfn {

struct PaperReference {
  const char* figure;  // where the paper shows it
  double error_level;  // errors for R_w/2R < 1 "concentrated around" this value
  const char* error_text;
  double optimal_min, optimal_max;  // reported optimal R_w/2R
  const char* optimal_text;
};

inline const PaperReference& paper_single_crack() {
  static const PaperReference r{"Figures 7 and 8",
                                0.05,
                                "errors concentrated around 0.05 for R_w/2R < 1",
                                0.7,
                                1.5,
                                "optimal R_w/2R from 0.7 to 1.5"};
  return r;
}
inline const PaperReference& paper_double_crack() {
  static const PaperReference r{"Figures 10 and 11",
                                0.1,
                                "errors concentrated around 0-0.1 for R_w/2R < 1",
                                0.6,
                                1.1,
                                "optimal R_w/2R from 0.6 to 1.1"};
  return r;
}
inline const PaperReference& paper_case_1() {
  static const PaperReference r{"Figure 12", 0.0, "", 0.9, 0.9, "optimal R_w/2R about 0.9"};
  return r;
}
inline const PaperReference& paper_case_2() {
  static const PaperReference r{"Figure 14", 0.0, "", 0.6, 0.7, "best R_w/2R 0.6-0.7"};
  return r;
}

}  // namespace demdfn
