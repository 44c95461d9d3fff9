#include "cli/io/output.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <stdexcept>

#include "config/config_tree.h"

namespace quadtune::cli {

namespace fs = std::filesystem;

void WriteFileAtomic(const fs::path& path, const std::string& content) {
  const fs::path dir = path.has_parent_path() ? path.parent_path() : fs::path(".");
  const fs::path tmp =
      dir / ("." + path.filename().string() + ".tmp." + std::to_string(::getpid()));
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0)
    throw std::runtime_error("cannot write '" + path.string() + "': cannot create temporary file");
  size_t written = 0;
  while (written < content.size()) {
    const ssize_t n = ::write(fd, content.data() + written, content.size() - written);
    if (n < 0) {
      ::close(fd);
      ::unlink(tmp.c_str());
      throw std::runtime_error("cannot write '" + path.string() + "': write failed");
    }
    written += static_cast<size_t>(n);
  }
  if (::fsync(fd) != 0 || ::close(fd) != 0) {
    ::unlink(tmp.c_str());
    throw std::runtime_error("cannot write '" + path.string() + "': sync failed");
  }
  if (::rename(tmp.c_str(), path.c_str()) != 0) {
    ::unlink(tmp.c_str());
    throw std::runtime_error("cannot write '" + path.string() + "': rename failed");
  }
}

std::string TrajectoryCsv(const Trajectory& t) {
  std::string out;
  for (size_t i = 0; i < t.columns.size(); ++i) out += (i ? "," : "") + t.columns[i];
  out += "\n";
  for (const auto& row : t.rows) {
    for (size_t i = 0; i < row.size(); ++i) {
      if (i) out += ",";
      out += FormatDouble(row[i]);
    }
    out += "\n";
  }
  return out;
}

fs::path ResolveOutputDir(const std::string& out, const std::string& command) {
  if (!out.empty()) return out;
  const auto now = std::chrono::system_clock::now();
  const std::time_t tt = std::chrono::system_clock::to_time_t(now);
  std::tm tm{};
  gmtime_r(&tt, &tm);
  char stamp[32];
  std::strftime(stamp, sizeof stamp, "%Y%m%d-%H%M%S", &tm);
  const fs::path base = fs::path("results") / "runs";
  fs::path dir = base / (std::string(stamp) + "-" + command);
  std::error_code ec;
  for (int i = 2; fs::exists(dir, ec); ++i)
    dir = base / (std::string(stamp) + "-" + command + "-" + std::to_string(i));
  return dir;
}

namespace {

[[noreturn]] void Refuse(const fs::path& dir, const std::string& why) {
  throw config::ConfigError("--out '" + dir.string() + "': " + why);
}

// The topmost of `dir` and its ancestors that does not exist yet (empty when
// `dir` exists): what creating `dir` would make, and so what to remove.
fs::path TopMissing(const fs::path& dir) {
  fs::path top;
  std::error_code ec;
  for (fs::path p = dir; !p.empty(); p = p.parent_path()) {
    if (fs::exists(fs::symlink_status(p, ec))) break;
    top = p;
    if (p == p.parent_path()) break;
  }
  return top;
}

// Creates and removes a file in `dir`: the one test of writability that
// holds for every reason a write can fail (permissions, a read-only mount,
// a pseudo file system), also for root, whom permission bits do not stop.
void ProbeWritable(const fs::path& dir) {
  const fs::path probe = dir / (".quadtune-probe." + std::to_string(::getpid()));
  const int fd = ::open(probe.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0600);
  if (fd < 0) Refuse(dir, std::string("cannot write there: ") + std::strerror(errno));
  ::close(fd);
  ::unlink(probe.c_str());
}

}  // namespace

void CheckOutputDir(const fs::path& dir, bool force) {
  std::error_code ec;
  const fs::file_status st = fs::status(dir, ec);
  if (ec && st.type() != fs::file_type::not_found) Refuse(dir, "cannot be used: " + ec.message());
  if (fs::exists(st)) {
    if (!fs::is_directory(st)) Refuse(dir, "exists and is not a folder");
    const bool empty = fs::is_empty(dir, ec);
    if (ec) Refuse(dir, "cannot be read: " + ec.message());
    if (!empty && !force)
      Refuse(dir, "folder exists and is not empty (use --force to write into it)");
    ProbeWritable(dir);
    return;
  }
  // Missing: make it to see that it can be made and written, then undo.
  const fs::path top = TopMissing(dir);
  fs::create_directories(dir, ec);
  if (ec) {
    const std::string why = ec.message();
    if (!top.empty()) fs::remove_all(top, ec);
    Refuse(dir, "cannot create the folder: " + why);
  }
  try {
    ProbeWritable(dir);
  } catch (...) {
    if (!top.empty()) fs::remove_all(top, ec);
    throw;
  }
  if (!top.empty()) fs::remove_all(top, ec);
}

fs::path PrepareOutputDir(const std::string& out, bool force, const std::string& command,
                          fs::path* created_root) {
  const fs::path dir = ResolveOutputDir(out, command);
  CheckOutputDir(dir, force);
  const fs::path top = TopMissing(dir);
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) {
    const std::string why = ec.message();
    if (!top.empty()) fs::remove_all(top, ec);
    Refuse(dir, "cannot create the folder: " + why);
  }
  if (created_root) *created_root = top;
  return dir;
}

void DiscardOutputDir(const fs::path& created_root) noexcept {
  if (created_root.empty()) return;
  std::error_code ec;
  fs::remove_all(created_root, ec);
}

}  // namespace quadtune::cli
