// Checkpoint files: a versioned, checksummed container written atomically (to a temporary
// file in the same folder, flushed, then renamed over the old one), so a crash never leaves
// a half-written checkpoint. Reading refuses a wrong magic, version, size, checksum or
// config fingerprint with a message saying which.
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

std::uint64_t fingerprint(const std::string& text);

}  // namespace demdfn
