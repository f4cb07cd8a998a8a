// Image input: PNG/TIFF/JPEG reading, 8/16-bit and alpha, the WhiteIsZero TIFF convention,
// and one test per kind of unreadable input, each checking that the message names the file.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "imaging/grey_conversion.hpp"
#include "imaging/image_reader.hpp"
#include "imaging_test_support.hpp"

namespace demdfn {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;
namespace fs = std::filesystem;

void write_bytes(const std::string& path, const std::vector<std::uint8_t>& bytes) {
  std::ofstream out(path, std::ios::binary);
  out.write(reinterpret_cast<const char*>(bytes.data()),
            static_cast<std::streamsize>(bytes.size()));
}

std::vector<std::uint8_t> read_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::string read_error(const std::string& path, const ImageLimits& limits = {}) {
  try {
    read_image(path, limits);
  } catch (const Error& e) {
    return e.what();
  }
  ADD_FAILURE() << "no error for " << path;
  return {};
}

// A PNG signature and an IHDR chunk claiming w x h (no image data: the header is checked
// before any decoding).
std::vector<std::uint8_t> png_header_only(std::uint32_t w, std::uint32_t h) {
  std::vector<std::uint8_t> b = {0x89, 'P', 'N', 'G', 0x0D, 0x0A, 0x1A, 0x0A,
                                 0,    0,   0,   13,  'I',  'H',  'D',  'R'};
  for (std::uint32_t v : {w, h})
    for (int k = 3; k >= 0; --k) b.push_back(static_cast<std::uint8_t>((v >> (8 * k)) & 0xFF));
  for (int v : {8, 0, 0, 0, 0, 0, 0, 0, 0})
    b.push_back(static_cast<std::uint8_t>(v));  // depth, type, ..., CRC
  return b;
}

// A big-endian uncompressed grey TIFF of w x 1 pixels with `bits` (1, 8 or 16) per sample and
// the given photometric interpretation (0 WhiteIsZero, 1 BlackIsZero); samples as stored.
std::vector<std::uint8_t> tiff_row(const std::vector<std::uint16_t>& samples, int photometric,
                                   int bits = 8) {
  std::vector<std::uint8_t> b = {'M', 'M', 0, 42, 0, 0, 0, 8, 0, 8};
  const std::uint32_t data_at = 8 + 2 + 8 * 12 + 4;
  const std::uint32_t w = static_cast<std::uint32_t>(samples.size());
  const std::uint32_t bytes = bits == 1 ? (w + 7) / 8 : w * static_cast<std::uint32_t>(bits / 8);
  const std::uint32_t entries[8][3] = {{256, 3, w},
                                       {257, 3, 1},
                                       {258, 3, static_cast<std::uint32_t>(bits)},
                                       {259, 3, 1},
                                       {262, 3, static_cast<std::uint32_t>(photometric)},
                                       {273, 4, data_at},
                                       {278, 3, 1},
                                       {279, 4, bytes}};
  for (const auto& e : entries) {
    b.push_back(static_cast<std::uint8_t>(e[0] >> 8));
    b.push_back(static_cast<std::uint8_t>(e[0] & 0xFF));
    b.push_back(0);
    b.push_back(static_cast<std::uint8_t>(e[1]));
    for (int v : {0, 0, 0, 1}) b.push_back(static_cast<std::uint8_t>(v));
    if (e[1] == 3) {  // SHORT, left-justified
      b.push_back(static_cast<std::uint8_t>(e[2] >> 8));
      b.push_back(static_cast<std::uint8_t>(e[2] & 0xFF));
      b.push_back(0);
      b.push_back(0);
    } else {
      for (int k = 3; k >= 0; --k) b.push_back(static_cast<std::uint8_t>((e[2] >> (8 * k)) & 0xFF));
    }
  }
  for (int k = 0; k < 4; ++k) b.push_back(0);
  if (bits == 1) {  // packed, first pixel in the high bit
    for (std::size_t k = 0; k < samples.size(); k += 8) {
      std::uint8_t byte = 0;
      for (std::size_t j = 0; j < 8 && k + j < samples.size(); ++j)
        if (samples[k + j]) byte = static_cast<std::uint8_t>(byte | (0x80 >> j));
      b.push_back(byte);
    }
    return b;
  }
  for (std::uint16_t s : samples) {
    if (bits == 16) b.push_back(static_cast<std::uint8_t>(s >> 8));
    b.push_back(static_cast<std::uint8_t>(s & 0xFF));
  }
  return b;
}

class ImageReaderTest : public ::testing::Test {
 protected:
  std::string dir = imaging_test::output_dir("reader");
  std::string path(const std::string& name) const { return (fs::path(dir) / name).string(); }
  // A valid 64 x 48 grey PNG with a gradient.
  std::string gradient_png() const {
    Image8 g(64, 48);
    for (int r = 0; r < 48; ++r)
      for (int c = 0; c < 64; ++c) g.at(c, r) = static_cast<std::uint8_t>(4 * c);
    const std::string p = path("gradient.png");
    write_png(g, p);
    return p;
  }
};

TEST_F(ImageReaderTest, ReadsAGreyPngItWrote) {
  const Raster r = read_image(gradient_png());
  EXPECT_EQ(r.width, 64);
  EXPECT_EQ(r.height, 48);
  EXPECT_EQ(r.channels, 1);
  EXPECT_EQ(r.bit_depth, 8);
  EXPECT_EQ(r.sample(10, 5, 0), 40);
  EXPECT_FALSE(r.white_is_zero);
}

TEST_F(ImageReaderTest, Keeps16BitSamples) {
  Raster r;
  r.width = 3;
  r.height = 2;
  r.bit_depth = 16;
  r.samples = {0, 1000, 65535, 30000, 257, 12345};
  write_png(r, path("deep.png"));
  const Raster back = read_image(path("deep.png"));
  EXPECT_EQ(back.bit_depth, 16);
  EXPECT_EQ(back.samples, r.samples);
  // Grey conversion scales 16-bit to 8-bit; stretch maps the used range to 0..255.
  const Image8 g = to_grey(back, {}, 255);
  EXPECT_EQ(g.at(2, 0), 255);
  EXPECT_EQ(g.at(1, 1), 1);
  EXPECT_EQ(g.at(0, 1), 117);  // 30000 / 65535 * 255 = 116.7
  // Stretch maps the range used (here 1000..2000) to 0..255.
  Raster narrow = r;
  narrow.samples = {1000, 1250, 2000, 1000, 1000, 1000};
  GreyOptions stretch;
  stretch.stretch = true;
  const Image8 s = to_grey(narrow, stretch, 255);
  EXPECT_EQ(s.at(0, 0), 0);
  EXPECT_EQ(s.at(1, 0), 64);  // 250 / 1000 * 255 = 63.75
  EXPECT_EQ(s.at(2, 0), 255);
}

TEST_F(ImageReaderTest, CompositesAlphaOverTheRockColour) {
  Raster r;
  r.width = 2;
  r.height = 1;
  r.channels = 4;
  r.samples = {10, 20, 30, 255, 10, 20, 30, 0};  // opaque dark, fully transparent dark
  write_png(r, path("alpha.png"));
  const Raster back = read_image(path("alpha.png"));
  ASSERT_EQ(back.channels, 4);
  EXPECT_EQ(back.sample(0, 0, 2), 30);  // RGB order kept
  const Image8 on_white = to_grey(back, {}, 255);
  EXPECT_EQ(on_white.at(0, 0), 18);  // 0.299 * 10 + 0.587 * 20 + 0.114 * 30 = 18.1
  EXPECT_EQ(on_white.at(1, 0), 255);
  EXPECT_EQ(to_grey(back, {}, 0).at(1, 0), 0);
  GreyOptions blue;
  blue.mode = GreyMode::blue;
  EXPECT_EQ(to_grey(back, blue, 255).at(0, 0), 30);
}

TEST_F(ImageReaderTest, WhiteIsZeroTiffReadsAsDisplayed) {
  // Stored 0 = white and 255 = black under WhiteIsZero; a viewer shows white, black.
  write_bytes(path("wiz.tif"), tiff_row({0, 255, 200}, 0));
  const Raster r = read_image(path("wiz.tif"));
  EXPECT_TRUE(r.white_is_zero);
  EXPECT_EQ(r.sample(0, 0, 0), 255);
  EXPECT_EQ(r.sample(1, 0, 0), 0);
  EXPECT_EQ(r.sample(2, 0, 0), 55);
  // 16-bit WhiteIsZero (which this OpenCV build decodes without inverting) as well.
  write_bytes(path("wiz16.tif"), tiff_row({0, 65535, 1000}, 0, 16));
  const Raster deep = read_image(path("wiz16.tif"));
  EXPECT_TRUE(deep.white_is_zero);
  EXPECT_EQ(deep.bit_depth, 16);
  EXPECT_EQ(deep.sample(0, 0, 0), 65535);
  EXPECT_EQ(deep.sample(1, 0, 0), 0);
  EXPECT_EQ(deep.sample(2, 0, 0), 64535);
  // Bilevel (1-bit) WhiteIsZero, the default of fax-style binary maps: bit 1 is black.
  write_bytes(path("wiz1.tif"), tiff_row({1, 0, 0, 1, 0, 0, 0, 0}, 0, 1));
  const Raster bits = read_image(path("wiz1.tif"));
  EXPECT_TRUE(bits.white_is_zero);
  EXPECT_EQ(bits.sample(0, 0, 0), 0);
  EXPECT_EQ(bits.sample(1, 0, 0), 255);
  EXPECT_EQ(bits.sample(3, 0, 0), 0);
  // BlackIsZero is read as stored.
  write_bytes(path("biz.tif"), tiff_row({0, 255, 200}, 1));
  const Raster b = read_image(path("biz.tif"));
  EXPECT_FALSE(b.white_is_zero);
  EXPECT_EQ(b.sample(2, 0, 0), 200);
}

TEST_F(ImageReaderTest, OrkneyBinaryTiffHasDarkFractures) {
  const std::string tif = imaging_test::fracpaq_file("Orkney1aBinary.tif");
  if (tif.empty()) GTEST_SKIP() << "../shared/data/fracpaq/Orkney1aBinary.tif is not available";
  // The file stores fracture pixels as 255 under WhiteIsZero (black): 5.5 % of the pixels.
  const Raster r = read_image(tif);
  EXPECT_TRUE(r.white_is_zero);
  ASSERT_EQ(r.channels, 1);
  std::size_t black = 0;
  for (std::uint16_t s : r.samples) black += s == 0;
  EXPECT_NEAR(static_cast<double>(black) / static_cast<double>(r.pixel_count()), 0.0551, 0.0005);
}

TEST_F(ImageReaderTest, ReadsTheColourPhotograph) {
  const std::string jpg = imaging_test::fracpaq_file("Orkney1a.jpg");
  if (jpg.empty()) GTEST_SKIP() << "../shared/data/fracpaq/Orkney1a.jpg is not available";
  const Raster r = read_image(jpg);
  EXPECT_EQ(r.width, 512);
  EXPECT_EQ(r.height, 512);
  EXPECT_EQ(r.channels, 3);
  EXPECT_EQ(read_image_header(read_bytes(jpg), jpg).width, 512);
}

TEST_F(ImageReaderTest, MissingFile) {
  const std::string p = path("no-such-image.png");
  EXPECT_THAT(read_error(p), AllOf(HasSubstr(p), HasSubstr("no such image file")));
}

TEST_F(ImageReaderTest, Directory) {
  EXPECT_THAT(read_error(dir), AllOf(HasSubstr(dir), HasSubstr("is a directory")));
}

TEST_F(ImageReaderTest, TextFileNamedPng) {
  const std::string p = path("notes.png");
  std::ofstream(p) << "these are field notes, not a picture\n";
  EXPECT_THAT(read_error(p), AllOf(HasSubstr(p), HasSubstr("not a PNG, TIFF or JPEG image")));
}

TEST_F(ImageReaderTest, TruncatedPng) {
  std::vector<std::uint8_t> bytes = read_bytes(gradient_png());
  ASSERT_GT(bytes.size(), 100u);
  bytes.resize(bytes.size() / 2);
  const std::string p = path("truncated.png");
  write_bytes(p, bytes);
  EXPECT_THAT(read_error(p), AllOf(HasSubstr(p), HasSubstr("truncated PNG")));
  // Cut inside the header.
  bytes.resize(12);
  write_bytes(p, bytes);
  EXPECT_THAT(read_error(p), AllOf(HasSubstr(p), HasSubstr("truncated or corrupt PNG")));
}

TEST_F(ImageReaderTest, TruncatedTiffAndJpeg) {
  const std::string t = path("truncated.tif");
  std::vector<std::uint8_t> tiff = tiff_row({1, 2, 3}, 1);
  tiff.resize(40);
  write_bytes(t, tiff);
  EXPECT_THAT(read_error(t), AllOf(HasSubstr(t), HasSubstr("truncated or corrupt TIFF")));
  const std::string j = path("truncated.jpg");
  write_bytes(j, {0xFF, 0xD8, 0xFF, 0xE0, 0x00, 0x10, 'J', 'F', 'I', 'F'});
  EXPECT_THAT(read_error(j), AllOf(HasSubstr(j), HasSubstr("truncated or corrupt JPEG")));
}

TEST_F(ImageReaderTest, EmptyFileAndEmptyImage) {
  const std::string zero = path("zero-bytes.png");
  write_bytes(zero, {});
  EXPECT_THAT(read_error(zero), AllOf(HasSubstr(zero), HasSubstr("empty file (0 bytes)")));
  const std::string none = path("zero-by-zero.png");
  write_bytes(none, png_header_only(0, 0));
  EXPECT_THAT(read_error(none), AllOf(HasSubstr(none), HasSubstr("empty image (0 x 0 pixels)")));
}

TEST_F(ImageReaderTest, AbsurdlyLargeImageIsRefusedBeforeDecoding) {
  const std::string wide = path("wide.png");
  write_bytes(wide, png_header_only(30000, 10));
  EXPECT_THAT(read_error(wide),
              AllOf(HasSubstr(wide), HasSubstr("30000 x 10 pixels is too large")));
  const std::string big = path("big.png");
  write_bytes(big, png_header_only(19000, 19000));  // 3.6e8 pixels
  EXPECT_THAT(read_error(big), HasSubstr("too large"));
  ImageLimits small;
  small.max_side = 50;
  EXPECT_THAT(read_error(gradient_png(), small), HasSubstr("64 x 48 pixels is too large"));
}

}  // namespace
}  // namespace demdfn
