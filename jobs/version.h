// The version of this build of quadtune (project(VERSION) in the top-level
// CMakeLists.txt), as every result.json, bench.json and --version state it.
#pragma once

namespace quadtune::jobs {

// "MAJOR.MINOR.PATCH".
const char* Version();

}  // namespace quadtune::jobs
