// What a model will take before it is built: particles and bonds from the packing's estimate
// (particles/packing_estimate.hpp) and the bytes a run needs for them (the model, its contact
// lists, a checkpoint's copy and an output file's text at the peak), so that a command can
// refuse a model beyond the memory limit (core/resources.hpp) with the estimate in the
// message instead of growing until the machine runs out. The bytes per disk and per link are
// measured (tests/test_resource_estimates.cpp checks them against a built model).
#pragma once
#include <string>

#include "solver/model_params.hpp"

namespace demdfn {

struct ModelEstimate {
  double particles = 0.0, bonds = 0.0, bytes = 0.0;
  // "about 1,234 particles, 3,600 bonds, 2.1 MiB"
  std::string describe() const;
};

ModelEstimate estimate_model(const ModelParams& params);

// Throws ResourceError (core/resources.hpp) when the model exceeds the memory limit, or when
// it holds more disks than a model can index (2^31 - 1); `source` names the config.
void require_model_fits(const ModelEstimate& estimate, const ModelParams& params,
                        const std::string& source);

}  // namespace demdfn
