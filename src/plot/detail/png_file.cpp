// PNG files of drawn pictures, written with libpng (png_file.hpp).
#include "plot/detail/png_file.hpp"

#include <fmt/format.h>
#include <png.h>
#include <zlib.h>

#include <cerrno>
#include <csetjmp>
#include <cstdio>
#include <cstring>

#include "core/error.hpp"

namespace demdfn {
namespace {

constexpr int kDeflateLevel = 3;

// libpng reports errors by longjmp; its message is kept here for the exception thrown after.
struct PngErrors {
  char message[256] = "";
};

[[noreturn]] void on_png_error(png_structp png, png_const_charp message) {
  auto* errors = static_cast<PngErrors*>(png_get_error_ptr(png));
  std::snprintf(errors->message, sizeof errors->message, "%s", message);
  png_longjmp(png, 1);
}

void on_png_warning(png_structp, png_const_charp) {}

// The libpng calls between setjmp and the end, with no C++ object that a longjmp would skip
// the destructor of. Returns false with errors->message set when libpng failed.
bool encode(const PngPicture& p, std::FILE* file, PngErrors* errors) {
  png_structp png =
      png_create_write_struct(PNG_LIBPNG_VER_STRING, errors, on_png_error, on_png_warning);
  if (png == nullptr) {
    std::snprintf(errors->message, sizeof errors->message, "out of memory");
    return false;
  }
  png_infop info = png_create_info_struct(png);
  if (info == nullptr || setjmp(png_jmpbuf(png))) {
    if (errors->message[0] == '\0')
      std::snprintf(errors->message, sizeof errors->message, "out of memory");
    png_destroy_write_struct(&png, &info);
    return false;
  }
  png_init_io(png, file);
  png_set_IHDR(png, info, static_cast<png_uint_32>(p.width), static_cast<png_uint_32>(p.height), 8,
               p.channels == 1 ? PNG_COLOR_TYPE_GRAY : PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_set_filter(png, PNG_FILTER_TYPE_BASE, PNG_FILTER_NONE);
  png_set_compression_level(png, kDeflateLevel);
  png_write_info(png, info);
  if (p.channels == 3) png_set_bgr(png);
  for (int r = 0; r < p.height; ++r)
    png_write_row(png, p.pixels + static_cast<std::size_t>(r) * p.stride);
  png_write_end(png, info);
  png_destroy_write_struct(&png, &info);
  return true;
}

}  // namespace

void write_png_file(const PngPicture& picture, const std::string& path) {
  if (picture.pixels == nullptr || picture.width <= 0 || picture.height <= 0 ||
      (picture.channels != 1 && picture.channels != 3) ||
      picture.stride < static_cast<std::size_t>(picture.width) * picture.channels)
    throw Error(fmt::format("cannot write figure '{}': not an 8-bit grey or colour picture", path));
  std::FILE* file = std::fopen(path.c_str(), "wb");
  if (file == nullptr)
    throw Error(fmt::format("cannot write figure '{}': {}", path, std::strerror(errno)));
  PngErrors errors;
  const bool encoded = encode(picture, file, &errors);
  const bool stream_ok = std::ferror(file) == 0;
  const bool closed = std::fclose(file) == 0;
  if (encoded && stream_ok && closed) return;
  std::remove(path.c_str());  // no half-written figure
  throw Error(
      fmt::format("cannot write figure '{}': {}", path, encoded ? "write failed" : errors.message));
}

}  // namespace demdfn
