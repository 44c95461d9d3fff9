// Reading a config's bytes and checking they are UTF-8: the text, the file
// name and a --set value (see the limits at the top of config_tree.h).
#include "quadtune/config/internal/config_bytes.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>

#include "quadtune/config/config_tree.h"

namespace quadtune::config::detail {

namespace fs = std::filesystem;

// A byte sequence that is not UTF-8 (RFC 3629: no overlong forms, no
// surrogates, nothing above U+10FFFF) would be copied into result.json and
// metrics.json, whose writer refuses it after all the work is done; so it is
// refused here, at load time. Returns the offset of the first bad byte, or
// npos.
size_t FirstInvalidUtf8(const std::string& s) {
  const auto* p = reinterpret_cast<const unsigned char*>(s.data());
  const size_t n = s.size();
  size_t i = 0;
  while (i < n) {
    const unsigned char c = p[i];
    if (c < 0x80) {
      ++i;
      continue;
    }
    size_t len = 0;
    unsigned char lo = 0x80, hi = 0xBF;
    if (c >= 0xC2 && c <= 0xDF)
      len = 2;
    else if (c >= 0xE0 && c <= 0xEF) {
      len = 3;
      if (c == 0xE0) lo = 0xA0;
      if (c == 0xED) hi = 0x9F;
    } else if (c >= 0xF0 && c <= 0xF4) {
      len = 4;
      if (c == 0xF0) lo = 0x90;
      if (c == 0xF4) hi = 0x8F;
    } else {
      return i;
    }
    if (i + len > n) return i;
    if (p[i + 1] < lo || p[i + 1] > hi) return i;
    for (size_t k = 2; k < len; ++k)
      if (p[i + k] < 0x80 || p[i + k] > 0xBF) return i;
    i += len;
  }
  return std::string::npos;
}

std::string HexByte(unsigned char c) {
  char buf[8];
  std::snprintf(buf, sizeof buf, "0x%02x", c);
  return buf;
}

// Throws for the first non-UTF-8 byte of a text, located at its line and
// column (the column counts bytes).
void RequireUtf8Text(const std::string& text, const std::string& name) {
  const size_t bad = FirstInvalidUtf8(text);
  if (bad == std::string::npos) return;
  const size_t line_start = text.rfind('\n', bad == 0 ? 0 : bad - 1);
  const size_t line =
      1 + std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(bad), '\n');
  const size_t column =
      bad - (line_start == std::string::npos || bad == 0 ? 0 : line_start + 1) + 1;
  throw ConfigError(name + ":" + std::to_string(line) + ":" + std::to_string(column) +
                    ": config: byte " + HexByte(static_cast<unsigned char>(text[bad])) +
                    " is not UTF-8 (configs are UTF-8 text: re-save the file as UTF-8)");
}

// Reads at most kMaxConfigBytes + 1 bytes of `path`, so that a device
// (/dev/zero), a FIFO or an endless stream is refused once it is too long
// instead of growing without bound. `prefix` locates messages about the file.
std::string ReadConfigBytes(const fs::path& path, const std::string& prefix) {
  const std::string shown = "'" + path.string() + "'";
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) {
    const int err = errno;
    std::string why;
    if (err == ENOENT)
      why = "no such file";
    else if (err == ELOOP)
      why = "a symbolic link loop: the links point at each other";
    else if (err == EACCES)
      why = "permission denied";
    else if (err == ENOTDIR)
      why = "a part of the path is not a folder";
    else
      why = std::strerror(err);
    throw ConfigError(prefix + "cannot read config file " + shown + " (" + why + ")");
  }
  struct stat st {};
  if (::fstat(fd, &st) == 0 && S_ISDIR(st.st_mode)) {
    ::close(fd);
    throw ConfigError(prefix + shown + " is a folder, not a config file");
  }
  std::string text;
  char buffer[65536];
  for (;;) {
    const ssize_t n = ::read(fd, buffer, sizeof buffer);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) {
      const int err = errno;
      ::close(fd);
      throw ConfigError(prefix + "cannot read config file " + shown +
                        " (read error: " + std::strerror(err) + ")");
    }
    if (n == 0) break;
    text.append(buffer, static_cast<size_t>(n));
    if (text.size() > kMaxConfigBytes) {
      ::close(fd);
      throw ConfigError(prefix + "config file " + shown + " is larger than the limit of " +
                        std::to_string(kMaxConfigBytes) +
                        " bytes (a config is a few KB; is it a device or a stream?)");
    }
  }
  ::close(fd);
  return text;
}

// A file name is copied into every result (result.json's "config"), whose
// writer refuses bytes that are not UTF-8: refused here, before any work.
void RequireUtf8Path(const fs::path& path, const std::string& prefix) {
  const std::string name = path.string();
  const size_t bad = FirstInvalidUtf8(name);
  if (bad == std::string::npos) return;
  std::string escaped;
  for (unsigned char c : name) {
    if (c >= 0x20 && c < 0x7f)
      escaped += static_cast<char>(c);
    else
      escaped += "\\x" + HexByte(c).substr(2);
  }
  throw ConfigError(
      prefix + "config file name '" + escaped + "': byte " +
      HexByte(static_cast<unsigned char>(name[bad])) + " at offset " + std::to_string(bad) +
      " is not UTF-8 (results record the name; rename the file or a folder above it)");
}

}  // namespace quadtune::config::detail
