// Starting another program (gnuplot) without a shell: the program's path and
// each argument go to the kernel as an argument vector, so no byte of a file
// name, a folder name or a CSV header is ever read as shell syntax. The only
// way quadtune starts a program (`plot`, `bench --scaling`).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace quadtune::cli {

// The absolute path of the executable `name` in one of PATH's folders, first
// match, as a shell finds it, but only in absolute folders: an empty or
// relative entry ("", ".") would resolve against the working directory, and
// a program run in a results folder must never be the folder's own
// `gnuplot`. Empty when there is none.
std::filesystem::path FindProgram(const std::string& name);

struct ProgramRun {
  std::filesystem::path program;  // absolute (FindProgram)
  std::vector<std::string> args;  // argv[1..], each passed as it is
  // The program's working directory (empty: ours), so that a command can
  // name its files relative to it instead of writing our paths into them.
  std::filesystem::path cwd;
  // Standard output and error both go to this file, created afresh (an
  // existing file or link of that name is replaced, never written through);
  // empty: /dev/null. Standard input is /dev/null.
  std::filesystem::path log;
};

// Runs `run` and waits for it. Returns its exit status, or 128 + the signal
// that ended it. Throws std::runtime_error when it cannot be started (the
// program, the log or the folder cannot be opened).
int RunProgram(const ProgramRun& run);

}  // namespace quadtune::cli
