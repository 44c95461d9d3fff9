// Internal to quadtune::config, not installed: the byte and UTF-8 checks of
// config_bytes.cc, shared by the YAML reader (config_yaml.cc), the extends:
// chain (config_load.cc) and --set (config_overrides.cc).
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>

namespace quadtune::config::detail {

// The offset of the first byte of `s` that is not UTF-8, or npos.
size_t FirstInvalidUtf8(const std::string& s);
// A byte as the messages show it: "0x3f".
std::string HexByte(unsigned char c);
// Throws ConfigError at the first non-UTF-8 byte of a config text `name`.
void RequireUtf8Text(const std::string& text, const std::string& name);
// The bytes of a config file, at most kMaxConfigBytes; `prefix` locates
// the messages about the file (where an `extends:` named it).
std::string ReadConfigBytes(const std::filesystem::path& path, const std::string& prefix);
// Throws ConfigError for a file name that is not UTF-8.
void RequireUtf8Path(const std::filesystem::path& path, const std::string& prefix);

}  // namespace quadtune::config::detail
