#include "io/checkpoint.hpp"

#include <fmt/core.h>

#include "core/error.hpp"
#include "core/hash.hpp"
#include "io/binary_stream.hpp"
#include "io/durable_file.hpp"
#include "io/input_file.hpp"

namespace demdfn {

namespace {

constexpr char kMagic[8] = {'D', 'E', 'M', 'D', 'F', 'N', 'C', 'K'};

std::uint64_t checksum(const std::vector<unsigned char>& bytes) {
  Fnv1a h;
  h.add_bytes(bytes.data(), bytes.size());
  return h.value();
}

}  // namespace

std::uint64_t fingerprint(const std::string& text) {
  Fnv1a h;
  h.add_bytes(text.data(), text.size());
  return h.value();
}

void write_checkpoint(const std::string& path, const CheckpointHeader& header,
                      const std::vector<unsigned char>& payload) {
  BinaryWriter head;
  for (char c : kMagic) head.value(c);
  head.value(header.version);
  head.value(header.config_fingerprint);
  head.value(header.step);
  head.value<std::uint64_t>(payload.size());
  head.value(checksum(payload));
  const auto view = [](const std::vector<unsigned char>& b) {
    return std::string_view(reinterpret_cast<const char*>(b.data()), b.size());
  };
  write_file_durably(path, {view(head.bytes()), view(payload)});
}

std::vector<unsigned char> read_checkpoint(const std::string& path,
                                           std::uint64_t expected_fingerprint,
                                           CheckpointHeader* header_out) {
  return parse_checkpoint(read_input_bytes(path, "checkpoint file"), path, expected_fingerprint,
                          header_out);
}

std::vector<unsigned char> parse_checkpoint(const std::vector<unsigned char>& bytes,
                                            const std::string& path,
                                            std::uint64_t expected_fingerprint,
                                            CheckpointHeader* header_out) {
  constexpr std::size_t head_size = 8 + 4 + 8 + 8 + 8 + 8;
  if (bytes.size() < head_size)
    throw Error(fmt::format("checkpoint '{}' is truncated ({} bytes, header needs {})", path,
                            bytes.size(), head_size));
  BinaryReader r(bytes.data(), head_size);
  for (char c : kMagic)
    if (r.value<char>() != c) throw Error(fmt::format("'{}' is not a demdfn checkpoint", path));
  CheckpointHeader h;
  h.version = r.value<std::uint32_t>();
  h.config_fingerprint = r.value<std::uint64_t>();
  h.step = r.value<std::uint64_t>();
  const auto size = r.value<std::uint64_t>();
  const auto sum = r.value<std::uint64_t>();
  if (h.version != kCheckpointVersion)
    throw Error(fmt::format("checkpoint '{}' has format version {}, this demdfn reads version {}",
                            path, h.version, kCheckpointVersion));
  if (bytes.size() - head_size != size)
    throw Error(
        fmt::format("checkpoint '{}' is truncated or padded: payload {} bytes, header says {}",
                    path, bytes.size() - head_size, size));
  std::vector<unsigned char> payload(bytes.begin() + head_size, bytes.end());
  if (checksum(payload) != sum)
    throw Error(fmt::format("checkpoint '{}' is corrupt (checksum mismatch)", path));
  if (expected_fingerprint != 0 && h.config_fingerprint != expected_fingerprint)
    throw Error(
        fmt::format("checkpoint '{}' was written for a different configuration; "
                    "resume with the config it was made from",
                    path));
  if (header_out) *header_out = h;
  return payload;
}

}  // namespace demdfn
