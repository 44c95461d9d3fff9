// The version quadtune reports (--version, result.json, metrics.json,
// bench.json): CMake's project(VERSION), the one place it is written.
#pragma once

namespace quadtune::cli {

inline constexpr const char* kVersion = QUADTUNE_VERSION;

}  // namespace quadtune::cli
