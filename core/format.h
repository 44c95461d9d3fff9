// Numbers as text, the same way everywhere: files, messages, the resolved
// config.
#pragma once

#include <string>

namespace quadtune {

// The shortest decimal text (%.15g to %.17g) that reads back as the same
// double: files keep full precision with it.
std::string FormatDouble(double value);

}  // namespace quadtune
