// Reading a file the user named (a config, a fracture file, an image, a checkpoint, a table):
// the checks every reader makes before it parses, so that a directory, a missing, unreadable
// or empty file, or one too large to hold in memory, is refused with the file and the reason
// instead of being read as no data. `what` names the kind of file in messages:
//   "runs/x: is a directory, not a checkpoint file"
//   "traces.txt: empty file (0 bytes), not a fracture file"
#pragma once
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace demdfn {

// Throws demdfn::Error unless `path` names a readable regular file (a link to one is fine);
// `allow_empty` accepts a 0-byte file. Returns the file's size in bytes.
std::uintmax_t check_input_file(const std::string& path, std::string_view what,
                                bool allow_empty = false);

// The whole file, after check_input_file; a file larger than the memory limit
// (core/resources.hpp) is refused before it is read.
std::string read_input_text(const std::string& path, std::string_view what,
                            bool allow_empty = false);
std::vector<std::uint8_t> read_input_bytes(const std::string& path, std::string_view what);

}  // namespace demdfn
