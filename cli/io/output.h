// Writing results: every file is written to a temporary file in its folder
// and renamed into place, so a reader sees the old file or the new one,
// never half of one. One run writes a folder at a time (OutputLock), and
// everything a run will write is checked before its work (CheckOutputDir,
// CheckOutputFile), so that an unusable target costs no run.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "quadtune/core/format.h"
#include "quadtune/core/simulation_options.h"

namespace quadtune::cli {

// The temporary file WriteFileAtomic writes `path` through: ".NAME.tmp.PID"
// beside it. The checks before the work test this very name, the longest a
// write passes to the system.
std::filesystem::path TemporaryFileFor(const std::filesystem::path& path);

// A text from a file or a folder name as a message shows it: control
// characters escaped (\n, \t, \xNN), so that a hostile name cannot fake a
// line or move the cursor; cut to `max` characters and "..." when longer.
std::string Shown(const std::string& text, size_t max = std::string::npos);

// Writes `content` to `path` atomically (temporary file + fsync + rename).
// Throws std::runtime_error naming the path and the system's reason ("No
// space left on device").
void WriteFileAtomic(const std::filesystem::path& path, const std::string& content);

// CSV with a header row; numbers in FormatDouble form.
std::string TrajectoryCsv(const Trajectory& trajectory);

// The output folder a command would use: `out` if given, else a new
// timestamped folder results/runs/<stamp>-<command> under the working dir.
// Creates nothing.
std::filesystem::path ResolveOutputDir(const std::string& out, const std::string& command);

// The lock file of an output folder (OutputLock).
inline constexpr char kLockFileName[] = ".quadtune.lock";

// One writer per output folder. A run claims its folder before it writes by
// creating DIR/.quadtune.lock with O_CREAT | O_EXCL, which exactly one of
// any number of runs can do, whatever their timing; the file holds the run's
// pid, host, command and start time, for the message the others get. The
// lock is removed when its holder ends: on return, on an exception (exit 2
// or 1) by unwinding, and on the second interrupt signal, whose immediate
// exit removes it first (cli/interrupt.h). A lock whose process was killed
// stays: the next run reports it and never takes it over. Move-only.
class OutputLock {
 public:
  OutputLock() = default;  // holds nothing
  OutputLock(OutputLock&& other) noexcept;
  OutputLock& operator=(OutputLock&& other) noexcept;
  OutputLock(const OutputLock&) = delete;
  OutputLock& operator=(const OutputLock&) = delete;
  ~OutputLock() { Release(); }

  bool held() const { return !path_.empty(); }
  // Removes the lock file if it is still this lock's (never another run's,
  // should someone have replaced it). Never throws.
  void Release() noexcept;

 private:
  friend class OutputLockClaim;  // output.cc: creates the file and fills these
  std::filesystem::path path_;   // DIR/.quadtune.lock; empty: none held
  std::string content_;          // what this lock wrote there
};

// Claims the existing folder `dir` for `command` ("tune"). Throws
// ConfigError (exit 2), with `option` ("--out", "--resume") naming the
// folder: "in use by quadtune tune (pid N, started ...)" while another run
// holds it; "a lock left by ... which is no longer running: remove
// DIR/.quadtune.lock if no run uses the folder" when its holder is gone (a
// process of this host that no longer exists, or whose pid a later process
// took); "cannot write there: REASON" when the lock cannot be made at all
// (a read-only folder).
OutputLock ClaimOutputDir(const std::filesystem::path& dir, const std::string& command,
                          const std::string& option = "--out");

// Throws ConfigError (exit 2), naming `option` and `dir`, unless each of
// `files` (paths relative to `dir`, as the command writes them) can be
// written there: its temporary file's path (TemporaryFileFor) within the
// system's PATH_MAX and its names within NAME_MAX, and `dir` writable, shown
// by creating and removing the temporary file of the longest name directly
// in `dir`. `dir` must exist.
void CheckOutputNames(const std::filesystem::path& dir,
                      const std::vector<std::filesystem::path>& files, const std::string& option);

// Throws ConfigError (exit 2) unless `dir` can be used as an output folder:
// a folder another run holds (OutputLock) is refused, also with `force`; an
// existing non-empty folder is refused unless `force`; a folder that cannot
// be made or written (read-only, under a regular file, in /proc), or where
// one of `files` (CheckOutputNames; the lock file is always checked) would
// be too long a path, is refused with the reason. It proves this by making
// the missing folders and a probe file, then removes them again (only what
// it made, and only while empty), so it leaves nothing behind: commands call
// it before their work, and PrepareOutputDir after.
void CheckOutputDir(const std::filesystem::path& dir, bool force,
                    const std::vector<std::filesystem::path>& files = {});

// An output folder in use: where it is, what of it this run made, and the
// run's claim on it (released when this is destroyed).
struct OutputDir {
  std::filesystem::path path;
  // The topmost folder this run created, for DiscardOutputDir; empty when
  // the folder existed (or another run made it first).
  std::filesystem::path created_root;
  // Whether this run made `path` itself (its own mkdir succeeded).
  bool made_path = false;
  OutputLock lock;
};

// ResolveOutputDir + CheckOutputDir, then creates the folder and claims it
// (ClaimOutputDir). Only after the claim, as the folder's one writer, does
// it decide that the folder is empty enough (the lock itself does not
// count): a check before the claim could be overtaken by another run. With
// `out` empty it makes a new timestamped folder of its own, never one
// another run made in the same second.
OutputDir PrepareOutputDir(const std::string& out, bool force, const std::string& command,
                           const std::vector<std::filesystem::path>& files = {});

// Throws ConfigError (exit 2), naming `option`, unless `file` can be written
// as one file (bench --json FILE): not a folder or other non-regular file,
// its folder exists, and the temporary file beside it can be made
// (CheckOutputNames). Creates nothing.
void CheckOutputFile(const std::filesystem::path& file, const std::string& option);

// Removes what PrepareOutputDir made for `out`: the folder and everything
// in it when this run made it, then the empty folders above it up to
// `created_root`. Nothing another run made goes: a folder above that holds
// another run's folder stays. For a refusal (exit 2) found after the folder
// was made: exit 2 must leave nothing behind. Never throws.
void DiscardOutputDir(const OutputDir& out) noexcept;

}  // namespace quadtune::cli
