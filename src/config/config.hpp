// Typed run configuration: the model's parameters (solver/model_params.hpp, each part owned by
// its stage) and what a run adds: the test and its stages, the measurements, the outputs and
// the fractures. A TOML file is parsed once into these structs (config_parser); nothing
// downstream reads TOML, and config/ is the only folder that sees it (toml_reader.hpp). All values
// are SI (m, kg, s, N, Pa); angles in degrees where the key name says so.
#pragma once
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "dfn/dfn_spec.hpp"
#include "lab/test_params.hpp"
#include "output/measure_params.hpp"
#include "solver/model_params.hpp"

namespace demdfn {

struct OutputParams {
  std::uint64_t vtk_interval = 0;       // steps between VTK frames; 0: first and last only
  std::uint64_t progress_interval = 0;  // steps between progress lines; 0: automatic
  // false: no particle/bond state files (CSV, VTK frames, stage states) and no checkpoint
  // kept after the run finishes: a lean folder for studies of many models.
  bool state_files = true;
  // Steps between rows of fracture_apertures.csv (runs with fractures); 0: the test's
  // record_interval.
  std::uint64_t aperture_interval = 0;

  bool operator==(const OutputParams&) const = default;
};

// A run's configuration is the model's parameters (build_model takes it as ModelParams) plus
// the rest of the run.
struct Config : ModelParams {
  std::string source;  // file the config was read from (for messages)
  OutputParams output;
  TestParams test;
  std::vector<StageParams> stages;
  MeasureParams measure;
  // [[dfn]] entries: the fracture set is built from them when the model is built.
  std::vector<DfnSpec> dfn;

  // Equal configurations describe the same run: `source` (where it was read from) is not
  // compared, so that parse_config(to_toml(c)) == c whatever the file name.
  bool operator==(const Config& o) const {
    return static_cast<const ModelParams&>(*this) == o && output == o.output && test == o.test &&
           stages == o.stages && measure == o.measure && dfn == o.dfn;
  }
};

}  // namespace demdfn
