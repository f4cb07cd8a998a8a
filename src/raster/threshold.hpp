// Thresholds of rasters, shared by the image pipeline (imaging/binarisation.hpp: grey levels)
// and the crack inversion (inversion/binarise.hpp: coordination values):
//   fixed          a given value;
//   otsu           Otsu's (1979) threshold: the split of the sorted values into a lower and an
//                  upper class that maximises the between-class variance w0 w1 (m0 - m1)^2;
//   adaptive       against the mean of a neighbourhood (images only);
//   matrix_margin  the map's dominant value minus a margin (coordination maps only).
// Each binarisation accepts the methods that apply to it and says so for the others.
#pragma once
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>

namespace demdfn {

enum class ThresholdMethod : std::uint8_t { fixed, otsu, adaptive, matrix_margin };
const char* to_string(ThresholdMethod method);  // "fixed", "otsu", "adaptive", "matrix"

// Otsu's split of classes of values (sorted increasing; equal neighbours are one class and
// are not split) with weights (pixel counts, or 1 per sample): the index k of the last class
// of the lower group, the first of the largest between-class variances. Sums run in index
// order. nullopt when no split leaves weight on both sides (fewer than two distinct values
// with weight).
std::optional<std::size_t> otsu_split(std::span<const double> values,
                                      std::span<const double> weights);

}  // namespace demdfn
