// Reading PNG, TIFF and JPEG images into a Raster, and writing pictures as PNG.
//
// The file's header is checked before anything is decoded: its format (by signature, not by
// extension), its size (ImageLimits) and, for TIFF, its photometric interpretation. Every
// failure throws demdfn::Error naming the file: missing, a directory, empty (0 bytes or a
// 0 x 0 image), not a PNG/TIFF/JPEG, too large, truncated (a PNG without its IEND chunk, a
// JPEG without its end-of-image marker, a TIFF whose strips run past the end) or corrupt,
// unsupported sample type.
//
// Samples are returned as a viewer shows them (0 = black): a TIFF that stores WhiteIsZero
// (photometric interpretation 0, e.g. ImageJ binary masks) is inverted when OpenCV's decoder
// has not already done so. Which of the two the decoder does is not documented and depends on
// the OpenCV/libtiff build and on the bits per sample, so it is measured once at run time by
// decoding tiny WhiteIsZero TIFFs of 1, 8 and 16 bits made in memory; the result carries
// white_is_zero = true either way.
// 8- and 16-bit samples are kept; alpha is kept (grey + alpha and RGBA); palette images are
// expanded to RGB; float images are refused.
#pragma once
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "raster/image.hpp"

namespace demdfn {

struct ImageLimits {
  int max_side = 20000;                // pixels per side
  std::size_t max_pixels = 200000000;  // width x height
};

enum class ImageFileFormat : std::uint8_t { unknown, png, tiff, jpeg };
const char* to_string(ImageFileFormat format);

// What the header says, before decoding.
struct ImageHeader {
  ImageFileFormat format = ImageFileFormat::unknown;
  long long width = -1, height = -1;  // -1 when the header does not say (decoder decides)
  int photometric = -1;               // TIFF photometric interpretation, -1 if absent
  int bits_per_sample = -1;           // TIFF, one-sample images; -1 if absent
  long long data_end = -1;            // TIFF: where the last strip or tile ends; -1 unknown
};

// Parses the header of an image held in memory; `source` names it in messages. Throws for an
// unknown signature or a header too short to hold the image size.
ImageHeader read_image_header(const std::vector<std::uint8_t>& bytes, const std::string& source);

Raster read_image(const std::string& path, const ImageLimits& limits = {});
Raster decode_image(const std::vector<std::uint8_t>& bytes, const std::string& source,
                    const ImageLimits& limits = {});

// Writes a picture as PNG; throws demdfn::Error naming the file when it cannot be written.
void write_png(const Image8& image, const std::string& path);
void write_png(const ImageRgb& image, const std::string& path);
// Any Raster (8 or 16 bit, 1 to 4 channels) as PNG; WhiteIsZero is not written back.
void write_png(const Raster& image, const std::string& path);

// True when this OpenCV build inverts WhiteIsZero TIFFs of `bits` (1, 8 or 16) bits per
// sample itself (measured once, see above).
bool decoder_inverts_white_is_zero(int bits);

}  // namespace demdfn
