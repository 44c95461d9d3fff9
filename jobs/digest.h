// Fingerprints of what a result was computed from: the SHA-256 of the
// resolved config, recorded in every result.json and checkpoint.json.
#pragma once

#include <string>

namespace quadtune::jobs {

// SHA-256 (FIPS 180-4) of `data`, as 64 lowercase hexadecimal digits. Every
// byte counts, NUL included.
std::string Sha256Hex(const std::string& data);

}  // namespace quadtune::jobs
