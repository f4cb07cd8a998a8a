// The sample of the inversion tests: a 40 x 30 mm bonded hexagonal lattice with cracks
// inserted, and the two nearby collinear cracks that large windows merge.
#pragma once
#include <utility>
#include <vector>

#include "coupling/fracture_coupling.hpp"
#include "dfn/fracture.hpp"
#include "inversion/window_sweep.hpp"
#include "model_fixtures.hpp"

namespace demdfn::testing {

struct CrackedSample {
  Model model;
  FractureSet truth;
  Domain domain = Domain::rectangle(0, 0, 0.04, 0.03);
};

// The lattice of disks of radius `radius` with `cracks` inserted (couple_fractures).
inline CrackedSample cracked_sample(std::vector<Fracture> cracks, double radius) {
  CrackedSample s{build_model(lattice_config(PackingParams::Kind::hexagonal, 0.04, 0.03, radius)),
                  {}};
  s.truth.fractures = std::move(cracks);
  couple_fractures(s.model, s.truth);
  return s;
}

// Two horizontal cracks of 10 mm (ids 1 and 2) on one line, 2 mm apart.
inline CrackedSample two_collinear_cracks(double radius) {
  return cracked_sample({make_segment_fracture({0.0141, 0.01663}, 0.01, 0.0, 1),
                         make_segment_fracture({0.0261, 0.01663}, 0.01, 0.0, 2)},
                        radius);
}

// The sweep at R_w/2R 0.5 (the cracks apart) and 1.6 (merged) over two_collinear_cracks.
inline SweepResult small_and_large_windows(const CrackedSample& s, double radius,
                                           const InversionOptions& inversion = {}) {
  SweepOptions opt;
  opt.ratios = {0.5, 1.6};
  opt.margin = 2.0 * radius;
  opt.inversion = inversion;
  return run_window_sweep(s.model, s.domain, s.truth, opt);
}

}  // namespace demdfn::testing
