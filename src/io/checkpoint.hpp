// Checkpoint files: a versioned, checksummed container written durably (to a temporary file
// in the same folder, flushed to the disk, renamed over the old one, the folder flushed:
// io/durable_file.hpp), so neither a crash nor a power cut leaves a half-written checkpoint.
// Reading refuses a wrong magic, version, size, checksum or config fingerprint with a message
// saying which.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

namespace demdfn {

// 2: smooth-joint law, joint planes and fracture aperture series.
inline constexpr std::uint32_t kCheckpointVersion = 3;

struct CheckpointHeader {
  std::uint32_t version = kCheckpointVersion;
  std::uint64_t config_fingerprint = 0;  // hash of the resolved config text
  std::uint64_t step = 0;
};

void write_checkpoint(const std::string& path, const CheckpointHeader& header,
                      const std::vector<unsigned char>& payload);

// Returns the payload; `expected_fingerprint` 0 skips the config check.
std::vector<unsigned char> read_checkpoint(const std::string& path,
                                           std::uint64_t expected_fingerprint,
                                           CheckpointHeader* header = nullptr);

// The same checks on the bytes of a checkpoint held in memory; `source` names it in messages.
std::vector<unsigned char> parse_checkpoint(const std::vector<unsigned char>& bytes,
                                            const std::string& source,
                                            std::uint64_t expected_fingerprint,
                                            CheckpointHeader* header = nullptr);

std::uint64_t fingerprint(const std::string& text);

}  // namespace demdfn
