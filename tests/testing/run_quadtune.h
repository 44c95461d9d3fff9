// Running the built `quadtune` executable from a test: its exit status and
// what it printed. Shared by the CLI suites that check the binary itself
// (exit statuses, messages, that a refusal writes nothing).
#pragma once

#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "tests/testing/files.h"

namespace quadtune::testing {

struct Outcome {
  int status = -1;  // the exit status; -1 when it did not exit (a signal)
  std::string out, err;
};

// Runs `quadtune ARGS` with no standard input, in `cwd` (empty: the test's
// own folder). ARGS is read by the shell as written, so the caller quotes.
inline Outcome RunQuadtune(const std::string& args, const std::filesystem::path& cwd = {}) {
  static int calls = 0;  // a log folder per call: suites run their cases in turn
  const std::filesystem::path log = FreshDir("run_log_" + std::to_string(++calls));
  std::filesystem::create_directories(log);
  const std::string cd = cwd.empty() ? "" : "cd '" + cwd.string() + "' && ";
  const std::string cmd = cd + std::string(QUADTUNE_BINARY_DIR) + "/quadtune " + args + " >'" +
                          (log / "out").string() + "' 2>'" + (log / "err").string() +
                          "' </dev/null";
  const int status = std::system(cmd.c_str());
  Outcome o;
  o.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  o.out = ReadFile(log / "out");
  o.err = ReadFile(log / "err");
  std::filesystem::remove_all(log);
  return o;
}

// The same with each argument passed as one word.
inline Outcome RunQuadtune(const std::vector<std::string>& args,
                           const std::filesystem::path& cwd = {}) {
  std::string words;
  for (const std::string& a : args) {
    std::string quoted = "'";
    for (char c : a) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
    words += (words.empty() ? "" : " ") + quoted + "'";
  }
  return RunQuadtune(words, cwd);
}

}  // namespace quadtune::testing
