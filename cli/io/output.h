// Writing results: every file is written to a temporary file in its folder
// and renamed into place, so a reader sees the old file or the new one,
// never half of one.
#pragma once

#include <filesystem>
#include <string>

#include "core/format.h"
#include "core/simulation_options.h"

namespace quadtune::cli {

// Writes `content` to `path` atomically (temporary file + fsync + rename).
// Throws std::runtime_error naming the path on failure.
void WriteFileAtomic(const std::filesystem::path& path, const std::string& content);

// CSV with a header row; numbers in FormatDouble form.
std::string TrajectoryCsv(const Trajectory& trajectory);

// The output folder a command would use: `out` if given, else a new
// timestamped folder results/runs/<stamp>-<command> under the working dir.
// Creates nothing.
std::filesystem::path ResolveOutputDir(const std::string& out, const std::string& command);

// Throws ConfigError (exit 2) unless `dir` can be used as an output folder:
// an existing non-empty folder is refused unless `force`, and a folder that
// cannot be made or written (read-only, under a regular file, in /proc) is
// refused with the system's reason. It proves this by making the missing
// folders and a probe file, then removes them again, so it leaves nothing
// behind: commands call it before their work, and create the folder after.
void CheckOutputDir(const std::filesystem::path& dir, bool force);

// ResolveOutputDir + CheckOutputDir, then creates the folder. If
// `created_root` is given it receives the topmost folder this call created
// (empty when the folder existed), for DiscardOutputDir.
std::filesystem::path PrepareOutputDir(const std::string& out, bool force,
                                       const std::string& command,
                                       std::filesystem::path* created_root = nullptr);

// Removes `created_root` (from PrepareOutputDir) and everything under it;
// nothing when it is empty. For a refusal (exit 2) found after the folder
// was made: exit 2 must leave nothing behind. Never throws.
void DiscardOutputDir(const std::filesystem::path& created_root) noexcept;

}  // namespace quadtune::cli
