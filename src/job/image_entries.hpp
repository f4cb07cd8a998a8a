// The run's builder for [[dfn]] kind = "image" entries (dfn/dfn_spec.hpp's
// ImageFractureBuilder): runs the image pipeline (imaging/image_dfn_source.hpp) for the
// sample and writes each entry's stage pictures, report and traces into the run folder:
// dfn_image/ for the first image entry, dfn_image_2/, ... for the next ones. An image that
// gives no traces is an error (a wrong threshold would otherwise run an intact sample).
#pragma once
#include <filesystem>

#include "dfn/dfn_spec.hpp"

namespace demdfn {

ImageFractureBuilder run_image_builder(const std::filesystem::path& out);

}  // namespace demdfn
