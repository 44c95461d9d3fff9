// libFuzzer target for the config loader: arbitrary bytes through
// ParseRunConfig, the same path `quadtune check` takes after reading a file.
//
// Leading lines of the form `#!set key.path=value` (YAML comments, so a seed
// stays a valid config) are passed as --set overrides, so that ApplyOverride
// is fuzzed too.
//
// A bad input may only be answered with a ConfigError or a
// std::invalid_argument (both exit status 2 in the CLI). Any other exception
// escapes and aborts, and a crash, a leak or undefined behaviour is reported
// by the sanitizers: each is a finding.
//
// An input that loads must round-trip (config/config_tree.h): its resolved text
// loads, and resolves to the same text. A resolved config that is refused, or
// that resolves differently, aborts: `tune --resume` reads the resolved form.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <string>
#include <vector>

#include "quadtune/config/config_tree.h"
#include "quadtune/config/run_config.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  std::vector<std::string> overrides;
  const std::string marker = "#!set ";
  size_t at = 0;
  while (text.compare(at, marker.size(), marker) == 0) {
    const size_t end = text.find('\n', at);
    overrides.push_back(
        text.substr(at + marker.size(), end == std::string::npos ? end : end - at - marker.size()));
    if (end == std::string::npos) break;
    at = end + 1;
  }
  // `cost.references: auto` simulates the nominal scenario while the config
  // is read. The loader is what is fuzzed, not the simulator: a cap on the
  // steps (the last override, so it wins) keeps every input within the
  // fuzzer's time limit under the sanitizers; a longer run is refused by
  // the same limit a user meets.
  overrides.push_back("limits.max_steps_per_simulation=50000");
  std::string resolved;
  try {
    resolved = quadtune::config::EmitYaml(
        quadtune::config::ParseRunConfig(text, "fuzz.yaml", overrides).resolved);
  } catch (const quadtune::config::ConfigError&) {
    return 0;
  } catch (const std::invalid_argument&) {
    return 0;
  }
  std::string again;
  try {
    again = quadtune::config::EmitYaml(
        quadtune::config::ParseRunConfig(resolved, "fuzz.resolved.yaml").resolved);
  } catch (const std::exception& e) {
    std::fprintf(stderr,
                 "the resolved form of a config that loads is refused: %s\n--- resolved:\n%s",
                 e.what(), resolved.c_str());
    std::abort();
  }
  if (again != resolved) {
    std::fprintf(stderr,
                 "the resolved form resolves differently\n--- resolved:\n%s--- resolved again:\n%s",
                 resolved.c_str(), again.c_str());
    std::abort();
  }
  return 0;
}
