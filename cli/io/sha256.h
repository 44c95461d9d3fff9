// SHA-256 (FIPS 180-4) of a byte string, as lowercase hex: the config
// fingerprint recorded in every result.
#pragma once

#include <string>

namespace quadtune::cli {

std::string Sha256Hex(const std::string& data);

}  // namespace quadtune::cli
