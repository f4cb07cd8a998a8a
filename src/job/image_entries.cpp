// [[dfn]] kind = "image" entries of a run (see image_entries.hpp).
#include "job/image_entries.hpp"

#include <fmt/core.h>

#include <memory>

#include "core/error.hpp"
#include "imaging/image_dfn_source.hpp"
#include "imaging/image_outputs.hpp"

namespace demdfn {

ImageFractureBuilder run_image_builder(const std::filesystem::path& out) {
  auto entries = std::make_shared<int>(0);
  return [out, entries](const DfnSpec& spec, const Domain& sample) {
    const ImageDfnEntry e = extract_image_entry(spec.image, sample);
    const int k = ++*entries;
    const std::filesystem::path dir =
        out / (k == 1 ? std::string("dfn_image") : fmt::format("dfn_image_{}", k));
    if (spec.image.pictures) write_image_dfn_outputs(e.image, e.result, e.options, dir.string());
    if (e.result.dfn.fractures.empty())
      throw Error(fmt::format(
          "no fracture traces found in '{}' (threshold {}, {} fracture pixels after "
          "cleaning){}: adjust threshold, min_component or min_length",
          spec.image.path, e.result.report.threshold, e.result.report.cleaned_pixels,
          spec.image.pictures ? fmt::format("; the stage pictures are in {}", dir.string())
                              : std::string()));
    return e.result.dfn;
  };
}

}  // namespace demdfn
