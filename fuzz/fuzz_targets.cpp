#include "fuzz_targets.hpp"

#include <unistd.h>

#include <exception>
#include <filesystem>
#include <fstream>
#include <string_view>

#include "config/config_parser.hpp"
#include "core/error.hpp"
#include "dfn/fracture_io.hpp"
#include "imaging/image_reader.hpp"
#include "io/binary_stream.hpp"
#include "io/checkpoint.hpp"
#include "solver/model.hpp"

namespace demdfn::fuzz {

namespace {

std::string_view text_of(const std::uint8_t* data, std::size_t size) {
  return {reinterpret_cast<const char*>(data), size};
}

void config(const std::uint8_t* data, std::size_t size) {
  parse_config(text_of(data, size), "fuzz.toml");
}

void fractures(const std::uint8_t* data, std::size_t size, FractureFormat format) {
  ImportOptions options;
  parse_fractures(text_of(data, size), format, "fuzz", options, nullptr);
}

void fracpaq(const std::uint8_t* d, std::size_t n) { fractures(d, n, FractureFormat::fracpaq); }
void csv(const std::uint8_t* d, std::size_t n) { fractures(d, n, FractureFormat::csv); }
void geojson(const std::uint8_t* d, std::size_t n) { fractures(d, n, FractureFormat::geojson); }
void json(const std::uint8_t* d, std::size_t n) { fractures(d, n, FractureFormat::json); }

// The framing (magic, version, size, checksum), then the payload as a model state: a
// mutated file rarely passes the checksum, so the payload is also loaded on its own.
void checkpoint(const std::uint8_t* data, std::size_t size) {
  const std::vector<unsigned char> bytes(data, data + size);
  try {
    parse_checkpoint(bytes, "fuzz.bin", 0);
  } catch (const Error&) {
  }
  BinaryReader reader(bytes.data(), bytes.size());
  Model m;
  m.load(reader);
}

void image(const std::uint8_t* data, std::size_t size) {
  ImageLimits limits;
  limits.max_pixels = 1u << 22;  // a fuzzer's header may claim any size
  decode_image(std::vector<std::uint8_t>(data, data + size), "fuzz.img", limits);
}

// GDAL reads from a file: the input is written to one per process and opened as GDAL would
// open a user's file of unknown kind.
void gis(const std::uint8_t* data, std::size_t size) {
  static const std::string path =
      (std::filesystem::temp_directory_path() / ("demdfn_fuzz_" + std::to_string(::getpid()) +
                                                 ".gpkg"))
          .string();
  {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  }
  ImportOptions options;
  ImportReport report;
  read_ogr(path, FractureFormat::ogr, options, report);
}

}  // namespace

const std::vector<NamedTarget>& targets() {
  static const std::vector<NamedTarget> all = {
      {"config", config},   {"fracpaq", fracpaq},       {"csv", csv},     {"geojson", geojson},
      {"json", json},       {"checkpoint", checkpoint}, {"image", image}, {"gis", gis},
  };
  return all;
}

bool run_target(const NamedTarget& target, const std::vector<std::uint8_t>& input,
                std::string* failure) {
  try {
    target.run(input.data(), input.size());
  } catch (const Error&) {
  } catch (const std::exception& e) {
    if (failure) *failure = std::string("an exception that is not demdfn::Error: ") + e.what();
    return false;
  }
  return true;
}

}  // namespace demdfn::fuzz
