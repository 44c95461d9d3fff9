// File helpers shared by the CLI suites: read a whole file, and a fresh,
// empty temporary folder named after the test and the process.
#pragma once

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace quadtune::testing {

inline std::string ReadFile(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// <tmp>/quadtune_<name>_<pid>, removed first if it exists (not created).
inline std::filesystem::path FreshDir(const std::string& name) {
  const std::filesystem::path d = std::filesystem::temp_directory_path() /
                                  ("quadtune_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(d);
  return d;
}

// Writes dir/name holding one top-level section `section:` followed by
// `body` (its lines indented by the caller), creating dir; returns the path.
inline std::string WriteSection(const std::filesystem::path& dir, const std::string& name,
                                const std::string& section, const std::string& body) {
  std::filesystem::create_directories(dir);
  std::ofstream(dir / name) << section << ":\n" << body;
  return (dir / name).string();
}

}  // namespace quadtune::testing
