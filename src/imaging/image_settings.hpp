// ImageSettings (dfn/dfn_image_source.hpp: plain values named as `demdfn dfn from-image`'s
// options) -> ImagePipelineOptions. One function for the command line and for [[dfn]] kind =
// "image" entries of run configurations, so that both accept the same names and values and
// give the same result.
#pragma once
#include <string>

#include "core/error.hpp"
#include "dfn/dfn_image_source.hpp"

// Light on purpose (the config parser includes it): the option types are declared only, so
// that the pipeline's headers (and OpenCV's) stay out of the configuration.
namespace demdfn {

struct BinariseOptions;
struct ImagePipelineOptions;

// A setting out of range or misspelled: `key` is the setting's name (TOML spelling, e.g.
// "background_median"; empty for a rule between settings), `rule` what is wrong.
class ImageSettingError : public Error {
 public:
  ImageSettingError(std::string key, std::string rule)
      : Error(key.empty() ? rule : key + ": " + rule),
        key_(std::move(key)),
        rule_(std::move(rule)) {}
  const std::string& key() const { return key_; }
  const std::string& rule() const { return rule_; }

 private:
  std::string key_, rule_;
};

// Parses a threshold as the command line writes it: "otsu", "adaptive" or a grey level
// 0..255 (a fixed threshold). Throws demdfn::Error.
void parse_threshold(const std::string& text, BinariseOptions& binarise);

// The pipeline options of `settings`: the preset for an image of width x height pixels (its
// sizes scaled to the image; <= 0: the 512 px reference), or the defaults, with every given
// setting applied over it. Settings are applied in pipeline order and checked as they are
// applied, so the first bad one is named (a threshold method is applied before its
// parameters). The region is checked against the image later, in extract_fractures. Throws
// ImageSettingError. Include imaging/image_pipeline.hpp to use the result.
ImagePipelineOptions image_pipeline_options(const ImageSettings& settings, int width = 0,
                                            int height = 0);
// The same checks without the result.
void check_image_settings(const ImageSettings& settings);

}  // namespace demdfn
