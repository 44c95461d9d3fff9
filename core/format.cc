#include "quadtune/core/format.h"

#include <cstdio>
#include <cstdlib>

namespace quadtune {

std::string FormatDouble(double d) {
  char buf[40];
  for (int precision = 15; precision <= 17; ++precision) {
    std::snprintf(buf, sizeof buf, "%.*g", precision, d);
    if (std::strtod(buf, nullptr) == d) break;
  }
  return buf;
}

}  // namespace quadtune
