// Image reading (header checks, decoding, WhiteIsZero) and PNG writing.
#include "imaging/image_reader.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <array>
#include <mutex>
#include <opencv2/core.hpp>
#include <opencv2/core/utils/logger.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "core/error.hpp"
#include "imaging/opencv_bridge.hpp"
#include "io/input_file.hpp"

namespace demdfn {

const char* to_string(ImageFileFormat format) {
  switch (format) {
    case ImageFileFormat::png:
      return "PNG";
    case ImageFileFormat::tiff:
      return "TIFF";
    case ImageFileFormat::jpeg:
      return "JPEG";
    case ImageFileFormat::unknown:
      break;
  }
  return "unknown";
}

namespace {

using Bytes = std::vector<std::uint8_t>;

std::uint32_t be32(const Bytes& b, std::size_t i) {
  return (std::uint32_t{b[i]} << 24) | (std::uint32_t{b[i + 1]} << 16) |
         (std::uint32_t{b[i + 2]} << 8) | std::uint32_t{b[i + 3]};
}
std::uint32_t be16(const Bytes& b, std::size_t i) {
  return (std::uint32_t{b[i]} << 8) | std::uint32_t{b[i + 1]};
}

void header_png(const Bytes& b, const std::string& source, ImageHeader& h) {
  // Signature (8), IHDR length (4), "IHDR" (4), width (4), height (4).
  if (b.size() < 24 || b[12] != 'I' || b[13] != 'H' || b[14] != 'D' || b[15] != 'R')
    throw Error(fmt::format("{}: truncated or corrupt PNG (no IHDR header chunk)", source));
  h.width = be32(b, 16);
  h.height = be32(b, 20);
}

void header_jpeg(const Bytes& b, const std::string& source, ImageHeader& h) {
  std::size_t i = 2;
  while (i + 3 < b.size()) {
    if (b[i] != 0xFF) break;
    const std::uint8_t marker = b[i + 1];
    if (marker == 0xFF) {  // fill byte
      ++i;
      continue;
    }
    if (marker == 0xD8 || (marker >= 0xD0 && marker <= 0xD7) || marker == 0x01) {
      i += 2;
      continue;
    }
    const std::size_t length = be16(b, i + 2);
    const bool sof =
        marker >= 0xC0 && marker <= 0xCF && marker != 0xC4 && marker != 0xC8 && marker != 0xCC;
    if (sof) {
      if (i + 9 > b.size()) break;
      h.height = be16(b, i + 5);
      h.width = be16(b, i + 7);
      return;
    }
    if (length < 2) break;
    i += 2 + length;
  }
  throw Error(
      fmt::format("{}: truncated or corrupt JPEG (no frame header with the image size)", source));
}

void header_tiff(const Bytes& b, const std::string& source, ImageHeader& h) {
  const bool little = b[0] == 'I';
  auto u16 = [&](std::size_t i) -> std::uint32_t {
    return little ? (std::uint32_t{b[i]} | (std::uint32_t{b[i + 1]} << 8)) : be16(b, i);
  };
  auto u32 = [&](std::size_t i) -> std::uint32_t {
    return little ? (u16(i) | (u16(i + 2) << 16)) : be32(b, i);
  };
  if (u16(2) == 43) return;  // BigTIFF: leave the size to the decoder
  const std::size_t ifd = u32(4);
  if (ifd + 2 > b.size())
    throw Error(
        fmt::format("{}: truncated or corrupt TIFF (first directory at byte {} lies "
                    "beyond the end of the {}-byte file)",
                    source, ifd, b.size()));
  const std::size_t entries = u16(ifd);
  if (ifd + 2 + 12 * entries > b.size())
    throw Error(fmt::format("{}: truncated or corrupt TIFF (directory of {} entries cut short)",
                            source, entries));
  // Strip or tile offsets (273, 324) and byte counts (279, 325): where the image data ends.
  struct Array {
    std::uint32_t type = 0, count = 0, field = 0;  // field: the value, or where the values are
    std::size_t at = 0;                            // where the entry's value field is
  };
  Array offsets, counts;
  for (std::size_t e = 0; e < entries; ++e) {
    const std::size_t at = ifd + 2 + 12 * e;
    const std::uint32_t tag = u16(at), type = u16(at + 2);
    const std::uint32_t value = type == 3 ? u16(at + 8) : u32(at + 8);  // SHORT or LONG
    if (tag == 256) h.width = value;
    if (tag == 257) h.height = value;
    if (tag == 262) h.photometric = static_cast<int>(value);
    if (tag == 258 && u32(at + 4) == 1) h.bits_per_sample = static_cast<int>(value);
    if (tag == 273 || tag == 324) offsets = {type, u32(at + 4), u32(at + 8), at + 8};
    if (tag == 279 || tag == 325) counts = {type, u32(at + 4), u32(at + 8), at + 8};
  }
  const bool known = offsets.count > 0 && offsets.count == counts.count &&
                     (offsets.type == 3 || offsets.type == 4) &&
                     (counts.type == 3 || counts.type == 4);
  if (!known) return;  // unusual layouts: left to the decoder
  // The k-th value of an array: in the entry when it fits 4 bytes, else at its offset.
  auto element = [&](const Array& a, std::size_t k, std::uint64_t& out) {
    const std::size_t width = a.type == 3 ? 2 : 4;
    const std::size_t at = a.count * width <= 4 ? a.at + k * width : a.field + k * width;
    if (at + width > b.size()) return false;
    out = width == 2 ? u16(at) : u32(at);
    return true;
  };
  std::uint64_t end = 0;
  for (std::size_t k = 0; k < offsets.count; ++k) {
    std::uint64_t o = 0, n = 0;
    if (!element(offsets, k, o) || !element(counts, k, n))
      throw Error(
          fmt::format("{}: truncated or corrupt TIFF (the table of its {} data blocks "
                      "lies beyond the end of the {}-byte file)",
                      source, offsets.count, b.size()));
    end = std::max(end, o + n);
  }
  h.data_end = static_cast<long long>(end);
}

// True when a PNG's chunks run to its IEND chunk within the bytes.
bool png_complete(const Bytes& b) {
  std::size_t i = 8;
  while (i + 8 <= b.size()) {
    const std::uint64_t length = be32(b, i);
    if (b[i + 4] == 'I' && b[i + 5] == 'E' && b[i + 6] == 'N' && b[i + 7] == 'D') return true;
    i += 12 + length;  // length, type, data, CRC
  }
  return false;
}

// True when a JPEG holds an end-of-image marker after its first scan: in the entropy-coded
// data a 0xFF byte is followed by 0 or a restart marker, so FF D9 there ends the image. (An
// EXIF thumbnail's own end marker sits in an APP segment, skipped by its length.)
bool jpeg_complete(const Bytes& b) {
  std::size_t i = 2;
  while (i + 3 < b.size()) {
    if (b[i] != 0xFF) return false;
    const std::uint8_t marker = b[i + 1];
    if (marker == 0xFF) {
      ++i;
      continue;
    }
    if (marker == 0xD8 || (marker >= 0xD0 && marker <= 0xD7) || marker == 0x01) {
      i += 2;
      continue;
    }
    if (marker == 0xD9) return false;  // the end before any scan
    const std::size_t length = be16(b, i + 2);
    if (marker == 0xDA) {
      for (std::size_t k = i + 2 + length; k + 1 < b.size(); ++k)
        if (b[k] == 0xFF && b[k + 1] == 0xD9) return true;
      return false;
    }
    if (length < 2) return false;
    i += 2 + length;
  }
  return false;
}

// Refuses a file cut short: the decoders fill a truncated JPEG with grey and say so only on
// stderr, which would give a picture with a false edge where the data stops.
void check_complete(const Bytes& b, const ImageHeader& h, const std::string& source) {
  const bool complete = h.format == ImageFileFormat::png ? png_complete(b)
                        : h.format == ImageFileFormat::jpeg
                            ? jpeg_complete(b)
                            : h.data_end < 0 || static_cast<std::size_t>(h.data_end) <= b.size();
  if (complete) return;
  if (h.format == ImageFileFormat::tiff)
    throw Error(
        fmt::format("{}: truncated TIFF: its image data runs to byte {}, the file has {} "
                    "bytes",
                    source, h.data_end, b.size()));
  throw Error(
      fmt::format("{}: truncated {}: the file ends before the image does ({} bytes, no "
                  "{} marker); was the download or copy cut short?",
                  source, to_string(h.format), b.size(),
                  h.format == ImageFileFormat::png ? "IEND" : "end-of-image"));
}

// A WhiteIsZero TIFF (uncompressed, little-endian) whose first two samples are 0 and the
// largest value: 8 x 1 pixels for 1 bit per sample, else 2 x 1.
Bytes white_is_zero_probe(int bits) {
  Bytes b = {'I', 'I', 42, 0, 8, 0, 0, 0};
  const int width = bits == 1 ? 8 : 2;
  const std::uint32_t data_bytes = bits == 1 ? 1 : static_cast<std::uint32_t>(2 * bits / 8);
  const std::uint32_t data_at = 8 + 2 + 9 * 12 + 4;
  const std::array<std::array<std::uint32_t, 3>, 9> entries = {{
      {256, 3, static_cast<std::uint32_t>(width)},  // ImageWidth
      {257, 3, 1},                                  // ImageLength
      {258, 3, static_cast<std::uint32_t>(bits)},   // BitsPerSample
      {259, 3, 1},                                  // Compression: none
      {262, 3, 0},                                  // Photometric: WhiteIsZero
      {273, 4, data_at},                            // StripOffsets
      {277, 3, 1},                                  // SamplesPerPixel
      {278, 3, 1},                                  // RowsPerStrip
      {279, 4, data_bytes},                         // StripByteCounts
  }};
  b.push_back(9);
  b.push_back(0);
  for (const auto& [tag, type, value] : entries) {
    for (std::uint32_t v : {tag, type}) {
      b.push_back(static_cast<std::uint8_t>(v & 0xFF));
      b.push_back(static_cast<std::uint8_t>(v >> 8));
    }
    for (int k = 0; k < 4; ++k) b.push_back(k == 0 ? 1 : 0);  // count 1
    for (int k = 0; k < 4; ++k) b.push_back(static_cast<std::uint8_t>((value >> (8 * k)) & 0xFF));
  }
  for (int k = 0; k < 4; ++k) b.push_back(0);  // no next directory
  if (bits == 1) {
    b.push_back(0x40);  // pixels 0, 1, 0, 0, ...
  } else {
    for (int k = 0; k < bits / 8; ++k) b.push_back(0);
    for (int k = 0; k < bits / 8; ++k) b.push_back(0xFF);
  }
  return b;
}

int decode_flags(ImageFileFormat format) {
  // JPEG has no alpha; ANYCOLOR keeps grey JPEGs grey and applies the EXIF orientation.
  // PNG and TIFF are read unchanged so that alpha and 16-bit samples survive.
  return format == ImageFileFormat::jpeg ? (cv::IMREAD_ANYDEPTH | cv::IMREAD_ANYCOLOR)
                                         : cv::IMREAD_UNCHANGED;
}

cv::Mat decode_quietly(const Bytes& bytes, int flags) {
  // OpenCV logs decoder failures on stderr; the caller reports them as demdfn::Error instead.
  const auto level = cv::utils::logging::getLogLevel();
  cv::utils::logging::setLogLevel(cv::utils::logging::LOG_LEVEL_SILENT);
  cv::Mat m;
  try {
    m = cv::imdecode(cv::Mat(1, static_cast<int>(bytes.size()), CV_8UC1,
                             const_cast<std::uint8_t*>(bytes.data())),
                     flags);
  } catch (const cv::Exception&) {
    m.release();
  }
  cv::utils::logging::setLogLevel(level);
  return m;
}

}  // namespace

bool decoder_inverts_white_is_zero(int bits) {
  static std::once_flag once;
  static bool inverts[3] = {false, false, false};  // 1, 8, 16 bits per sample
  std::call_once(once, [] {
    const int depths[3] = {1, 8, 16};
    for (int k = 0; k < 3; ++k) {
      const cv::Mat m = decode_quietly(white_is_zero_probe(depths[k]), cv::IMREAD_UNCHANGED);
      if (m.empty() || m.channels() != 1) continue;
      // The file's first sample is 0 = white under WhiteIsZero.
      const double first =
          m.depth() == CV_16U ? m.at<std::uint16_t>(0, 0) : m.at<std::uint8_t>(0, 0);
      const double full = m.depth() == CV_16U ? 65535.0 : 255.0;
      inverts[k] = first == full;
    }
  });
  return inverts[bits == 1 ? 0 : bits == 16 ? 2 : 1];
}

ImageHeader read_image_header(const Bytes& b, const std::string& source) {
  ImageHeader h;
  static const std::uint8_t png_sig[8] = {0x89, 'P', 'N', 'G', 0x0D, 0x0A, 0x1A, 0x0A};
  if (b.size() >= 8 && std::equal(png_sig, png_sig + 8, b.begin())) {
    h.format = ImageFileFormat::png;
    header_png(b, source, h);
  } else if (b.size() >= 3 && b[0] == 0xFF && b[1] == 0xD8 && b[2] == 0xFF) {
    h.format = ImageFileFormat::jpeg;
    header_jpeg(b, source, h);
  } else if (b.size() >= 8 &&
             ((b[0] == 'I' && b[1] == 'I' && (b[2] == 42 || b[2] == 43) && b[3] == 0) ||
              (b[0] == 'M' && b[1] == 'M' && b[2] == 0 && (b[3] == 42 || b[3] == 43)))) {
    h.format = ImageFileFormat::tiff;
    header_tiff(b, source, h);
  } else {
    throw Error(
        fmt::format("{}: not a PNG, TIFF or JPEG image (unrecognised file signature)", source));
  }
  return h;
}

namespace {

void check_size(long long w, long long h, const std::string& source, const ImageLimits& limits) {
  if (w == 0 || h == 0) throw Error(fmt::format("{}: empty image ({} x {} pixels)", source, w, h));
  if (w > limits.max_side || h > limits.max_side ||
      static_cast<double>(w) * static_cast<double>(h) > static_cast<double>(limits.max_pixels))
    throw Error(
        fmt::format("{}: image of {} x {} pixels is too large (at most {} pixels per side "
                    "and {} pixels in all)",
                    source, w, h, limits.max_side, limits.max_pixels));
}

}  // namespace

Raster decode_image(const Bytes& bytes, const std::string& source, const ImageLimits& limits) {
  if (bytes.empty()) throw Error(fmt::format("{}: empty file (0 bytes), not an image", source));
  const ImageHeader header = read_image_header(bytes, source);
  if (header.width >= 0 && header.height >= 0)
    check_size(header.width, header.height, source, limits);
  check_complete(bytes, header, source);

  cv::Mat m = decode_quietly(bytes, decode_flags(header.format));
  if (m.empty())
    throw Error(
        fmt::format("{}: cannot decode the {} data (file truncated or corrupt, or a "
                    "variant the decoder does not support)",
                    source, to_string(header.format)));
  check_size(m.cols, m.rows, source, limits);
  if (m.depth() != CV_8U && m.depth() != CV_16U)
    throw Error(
        fmt::format("{}: unsupported sample type ({}); demdfn reads 8- and 16-bit "
                    "integer images",
                    source,
                    m.depth() == CV_32F   ? "32-bit float"
                    : m.depth() == CV_64F ? "64-bit float"
                                          : "signed or other integer"));
  Raster r;
  r.width = m.cols;
  r.height = m.rows;
  r.source = source;
  r.bit_depth = m.depth() == CV_16U ? 16 : 8;
  const int ch = m.channels();
  if (ch < 1 || ch > 4)
    throw Error(fmt::format("{}: unsupported number of channels ({})", source, ch));
  r.channels = ch;
  cv::Mat m16;
  m.convertTo(m16, CV_MAKETYPE(CV_16U, ch));
  if (ch >= 3) {
    // OpenCV stores B, G, R(, A); the Raster stores R, G, B(, A).
    cv::cvtColor(m16, m16, ch == 3 ? cv::COLOR_BGR2RGB : cv::COLOR_BGRA2RGBA);
  }
  r.samples.assign(m16.total() * ch, 0);
  cv::Mat view(m16.rows, m16.cols, m16.type(), r.samples.data());
  m16.copyTo(view);

  if (header.format == ImageFileFormat::tiff && header.photometric == 0) {
    r.white_is_zero = true;
    const int stored = header.bits_per_sample > 0 ? header.bits_per_sample : r.bit_depth;
    if (ch == 1 && !decoder_inverts_white_is_zero(stored)) {
      const std::uint16_t full = static_cast<std::uint16_t>(r.max_value());
      for (auto& s : r.samples) s = static_cast<std::uint16_t>(full - s);
    }
  }
  return r;
}

Raster read_image(const std::string& path, const ImageLimits& limits) {
  return decode_image(read_input_bytes(path, "image file"), path, limits);
}

namespace {

void write_mat(const cv::Mat& m, const std::string& path) {
  bool ok = false;
  try {
    ok = cv::imwrite(path, m);
  } catch (const cv::Exception& e) {
    throw Error(fmt::format("{}: cannot write the PNG picture ({})", path, e.what()));
  }
  if (!ok) throw Error(fmt::format("{}: cannot write the PNG picture", path));
}

}  // namespace

void write_png(const Image8& image, const std::string& path) {
  if (image.empty()) throw Error(fmt::format("{}: cannot write an empty picture", path));
  write_mat(imaging_detail::as_mat(image), path);
}

void write_png(const ImageRgb& image, const std::string& path) {
  if (image.pixels.empty()) throw Error(fmt::format("{}: cannot write an empty picture", path));
  cv::Mat bgr;
  cv::cvtColor(imaging_detail::as_mat(image), bgr, cv::COLOR_RGB2BGR);
  write_mat(bgr, path);
}

void write_png(const Raster& image, const std::string& path) {
  if (image.samples.empty()) throw Error(fmt::format("{}: cannot write an empty picture", path));
  const int ch = image.channels;
  cv::Mat m16(image.height, image.width, CV_MAKETYPE(CV_16U, ch),
              const_cast<std::uint16_t*>(image.samples.data()));
  cv::Mat m;
  if (image.bit_depth == 16)
    m = m16.clone();
  else
    m16.convertTo(m, CV_MAKETYPE(CV_8U, ch));
  if (ch == 3) cv::cvtColor(m, m, cv::COLOR_RGB2BGR);
  if (ch == 4) cv::cvtColor(m, m, cv::COLOR_RGBA2BGRA);
  if (ch == 2) throw Error(fmt::format("{}: grey + alpha rasters are not written", path));
  write_mat(m, path);
}

}  // namespace demdfn
