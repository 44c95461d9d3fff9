// Fingerprints of what a result was computed from: the SHA-256 of the
// resolved config, recorded in every result.json. OpenSSL computes it.
#pragma once

#include <string>

namespace quadtune::cli {

// SHA-256 (FIPS 180-4) of `data`, as 64 lowercase hexadecimal digits.
// Throws std::runtime_error if OpenSSL fails (it does not for SHA-256 on
// memory, short of running out of it).
std::string Sha256Hex(const std::string& data);

}  // namespace quadtune::cli
