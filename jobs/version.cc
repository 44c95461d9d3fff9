#include "quadtune/jobs/version.h"

namespace quadtune::jobs {

// QUADTUNE_VERSION is set on this file alone (jobs/CMakeLists.txt), so that
// no consumer's compile line carries it.
const char* Version() { return QUADTUNE_VERSION; }

}  // namespace quadtune::jobs
