// Writing files that survive a power cut, and output folders.
//
// A file written with write_file_durably is written to a temporary file beside it, flushed
// to the disk (fsync), renamed over the old one, and its folder flushed too: after a crash or
// a power cut the path holds either the old file or the whole new one. Checkpoints, stage
// states and each run's config.toml and summary.json are written this way; a finished run
// flushes its whole folder (sync_tree) before it writes summary.json, its mark of completion
// (docs/outputs.md, "What survives a power cut").
#pragma once
#include <cstddef>
#include <filesystem>
#include <initializer_list>
#include <string_view>

namespace demdfn {

// Creates the folder (and its parents); throws demdfn::Error naming the path when it exists
// as something else (a file) or cannot be made. `what` names it in messages ("output folder").
void make_output_folder(const std::filesystem::path& dir, std::string_view what = "output folder");

// The parts are written one after the other (a header and a payload without a copy).
void write_file_durably(const std::filesystem::path& path,
                        std::initializer_list<std::string_view> parts);
inline void write_file_durably(const std::filesystem::path& path, std::string_view text) {
  write_file_durably(path, {text});
}

// fsync of one file or folder; throws demdfn::Error naming it when the disk reports an error.
void sync_path(const std::filesystem::path& path);
// fsync of every file and folder under `dir`, and of `dir` itself.
void sync_tree(const std::filesystem::path& dir);

}  // namespace demdfn
