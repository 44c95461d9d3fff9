#include "cli/io/output.h"

#include <fcntl.h>
#include <limits.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <fstream>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "cli/interrupt.h"
#include "quadtune/config/config_tree.h"

namespace quadtune::cli {

namespace fs = std::filesystem;

namespace {

// Writes all of `content` to `fd`; false with errno set on failure.
bool WriteAll(int fd, const std::string& content) {
  size_t written = 0;
  while (written < content.size()) {
    const ssize_t n = ::write(fd, content.data() + written, content.size() - written);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) return false;
    written += static_cast<size_t>(n);
  }
  return true;
}

// The reason a write failed, as the system names it ("No space left on
// device"): what a user can act on.
[[noreturn]] void WriteFailed(const fs::path& path, const fs::path& tmp, int error,
                              const std::string& step) {
  ::unlink(tmp.c_str());
  throw std::runtime_error("cannot write '" + path.string() + "': " + std::strerror(error) + " (" +
                           step + ")");
}

}  // namespace

fs::path TemporaryFileFor(const fs::path& path) {
  const fs::path dir = path.has_parent_path() ? path.parent_path() : fs::path(".");
  return dir / ("." + path.filename().string() + ".tmp." + std::to_string(::getpid()));
}

std::string Shown(const std::string& text, size_t max) {
  std::string out;
  for (size_t i = 0; i < text.size(); ++i) {
    if (out.size() >= max) return out + "...";
    const unsigned char c = static_cast<unsigned char>(text[i]);
    if (c == '\n')
      out += "\\n";
    else if (c == '\t')
      out += "\\t";
    else if (c == '\r')
      out += "\\r";
    else if (c < 0x20 || c == 0x7f) {
      const char* hex = "0123456789abcdef";
      out += std::string("\\x") + hex[c >> 4] + hex[c & 15];
    } else {
      out += static_cast<char>(c);
    }
  }
  return out;
}

namespace {

// Creates `tmp` afresh for writing. Its name is predictable and its folder
// may be someone else's (a results folder being plotted, a --force run into
// a shared one): whatever has the name (a link planted there) is removed
// first, and O_EXCL | O_NOFOLLOW refuse anything that appears in between,
// so that a write never goes through a link into another file.
int CreateAfresh(const fs::path& tmp, mode_t mode) {
  if (::unlink(tmp.c_str()) != 0 && errno != ENOENT) return -1;
  return ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, mode);
}

}  // namespace

void WriteFileAtomic(const fs::path& path, const std::string& content) {
  const fs::path tmp = TemporaryFileFor(path);
  const int fd = CreateAfresh(tmp, 0644);
  if (fd < 0) {
    const int error = errno;
    throw std::runtime_error("cannot write '" + path.string() + "': " + std::strerror(error) +
                             " (creating its temporary file)");
  }
  if (!WriteAll(fd, content)) {
    const int error = errno;
    ::close(fd);
    WriteFailed(path, tmp, error, "writing");
  }
  // A full disk may only show at fsync or close (delayed allocation, NFS).
  if (::fsync(fd) != 0) {
    const int error = errno;
    ::close(fd);
    WriteFailed(path, tmp, error, "syncing");
  }
  if (::close(fd) != 0) WriteFailed(path, tmp, errno, "closing");
  if (::rename(tmp.c_str(), path.c_str()) != 0) WriteFailed(path, tmp, errno, "renaming");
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

[[noreturn]] void Refuse(const std::string& option, const fs::path& dir, const std::string& why) {
  throw config::ConfigError(option + " '" + dir.string() + "': " + why);
}
[[noreturn]] void Refuse(const fs::path& dir, const std::string& why) { Refuse("--out", dir, why); }

// `dir` without a trailing separator ("a/b/" names "a/b"), so that walking
// up its parents visits each folder once.
fs::path WithoutTrailingSeparator(fs::path dir) {
  while (!dir.empty() && dir.filename().empty() && dir != dir.root_path()) dir = dir.parent_path();
  return dir;
}

// The nearest of `dir` and its parents that exists ("." for a relative path
// none of whose folders exists yet).
fs::path NearestExisting(const fs::path& dir) {
  std::error_code ec;
  for (fs::path p = WithoutTrailingSeparator(dir); !p.empty(); p = p.parent_path()) {
    if (fs::exists(p, ec)) return p;
    if (p == p.parent_path()) break;
  }
  return ".";
}

// Removes the folders MakeFolders made (`top` and below, up from `dir`) as
// long as they are empty: what another run has put there meanwhile stays.
void RemoveEmptyFolders(const fs::path& top, const fs::path& dir_in) noexcept {
  if (top.empty()) return;
  const fs::path dir = WithoutTrailingSeparator(dir_in);
  for (fs::path p = dir; !p.empty(); p = p.parent_path()) {
    if (::rmdir(p.c_str()) != 0) return;
    if (p == top || p == p.parent_path()) return;
  }
}

// Creates the missing folders of `dir`, one mkdir at a time, and returns
// the topmost one this call created (empty: none). A folder another process
// creates at the same moment is not counted as this one's: only a mkdir that
// succeeded here is, so that a later discard never removes another run's
// folder. `leaf_existed` tells whether `dir` itself was there already.
fs::path MakeFolders(const fs::path& dir_in, bool* leaf_existed) {
  const fs::path dir = WithoutTrailingSeparator(dir_in);
  for (int attempt = 0;; ++attempt) {
    fs::path prefix, top;
    int error = 0;
    bool existed = true;
    for (const fs::path& part : dir) {
      prefix /= part;
      if (::mkdir(prefix.c_str(), 0777) == 0) {
        if (top.empty()) top = prefix;
        existed = false;
        continue;
      }
      struct stat st {};
      if (errno == EEXIST && ::stat(prefix.c_str(), &st) == 0) {
        if (S_ISDIR(st.st_mode)) {
          existed = true;
          continue;
        }
        error = ENOTDIR;
      } else {
        error = errno;
      }
      break;
    }
    if (error == 0) {
      if (leaf_existed) *leaf_existed = existed;
      return top;
    }
    RemoveEmptyFolders(top, prefix.parent_path());  // what this call made, up to the failure
    // A folder of the path vanished between two mkdirs: another run
    // undoing its check (CheckOutputDir). Walk again.
    if (error == ENOENT && attempt < 3) continue;
    Refuse(dir_in, std::string("cannot create the folder: ") + std::strerror(error));
  }
}

// The file systems' limits on one name and on a whole path.
long NameMax(const fs::path& dir) {
  const long n = ::pathconf(NearestExisting(dir).c_str(), _PC_NAME_MAX);
  return n > 0 ? n : NAME_MAX;
}

// Refuses `path` (which a run would pass to the system) when it is longer
// than PATH_MAX allows or one of its names longer than NAME_MAX: checked
// before the work, since the system would refuse it only at the write.
void CheckPathFits(const std::string& option, const fs::path& dir, const fs::path& path,
                   const fs::path& relative_part, long name_max) {
  const std::string text = path.string();
  if (text.size() >= PATH_MAX)
    Refuse(option, dir,
           "the path is too long: the run would write '" + text + "', " +
               std::to_string(text.size()) + " characters, and the system allows " +
               std::to_string(PATH_MAX - 1) + " (PATH_MAX)");
  for (const fs::path& name : relative_part)
    if (static_cast<long>(name.string().size()) > name_max)
      Refuse(option, dir,
             "the name '" + name.string() + "' is too long: " +
                 std::to_string(name.string().size()) + " characters, and the file system allows " +
                 std::to_string(name_max) + " (NAME_MAX)");
}

// The path and name checks of CheckOutputNames, which need no folder: so
// that a path that is too long is refused before any folder is made.
fs::path CheckNameLengths(const fs::path& dir, const std::vector<fs::path>& files,
                          const std::string& option) {
  const long name_max = NameMax(dir);
  fs::path longest;  // the longest temporary file directly in `dir`
  for (const fs::path& f : files) {
    const fs::path tmp = TemporaryFileFor(dir / f);
    CheckPathFits(option, dir, tmp, f.parent_path() / tmp.filename(), name_max);
    if (!f.has_parent_path() && tmp.filename().string().size() > longest.string().size())
      longest = tmp.filename();
  }
  if (longest.empty()) longest = TemporaryFileFor(dir / "quadtune-probe").filename();
  return longest;
}

// Refuses a target that exists as something other than a file (a folder
// named result.json in a used folder): the rename onto it would fail only
// after the work.
void CheckTargetsAreFiles(const std::string& option, const fs::path& dir,
                          const std::vector<fs::path>& files) {
  std::error_code ec;
  for (const fs::path& f : files) {
    const fs::file_status st = fs::symlink_status(dir / f, ec);
    if (fs::exists(st) && !fs::is_regular_file(st))
      Refuse(option, dir,
             "'" + (dir / f).string() + "' exists and is not a file, which the run writes there");
  }
}

// Creates and removes `name` in `dir`: the one test of writability that
// holds for every reason a write can fail (permissions, a read-only mount,
// a pseudo file system), also for root, whom permission bits do not stop.
// `shown` is what the refusal names (the option's own value).
void ProbeWritable(const std::string& option, const fs::path& dir, const fs::path& name,
                   const fs::path& shown) {
  const fs::path probe = dir / name;
  const int fd = CreateAfresh(probe, 0600);
  if (fd < 0) Refuse(option, shown, std::string("cannot write there: ") + std::strerror(errno));
  ::close(fd);
  ::unlink(probe.c_str());
}

// The whole of a small file read with system calls (for the lock, also from
// noexcept code); nullopt when it cannot be opened.
std::optional<std::string> ReadSmallFile(const fs::path& path) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return std::nullopt;
  std::string text;
  char buffer[4096];
  for (;;) {
    const ssize_t n = ::read(fd, buffer, sizeof buffer);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    text.append(buffer, static_cast<size_t>(n));
    if (text.size() > (64u << 10)) break;  // no lock is that long
  }
  ::close(fd);
  return text;
}

std::string HostName() {
  char name[256] = {};
  if (::gethostname(name, sizeof name - 1) != 0) return "";
  return name;
}

// When process `pid` started, in clock ticks since boot (/proc/PID/stat,
// field 22); "" where there is no /proc. A pid names one process only while
// it runs: a later process may get the number, and this tells them apart.
std::string ProcessStart(long pid) {
  const std::optional<std::string> stat = ReadSmallFile("/proc/" + std::to_string(pid) + "/stat");
  if (!stat) return "";
  const size_t close = stat->rfind(')');  // the command name may hold spaces
  if (close == std::string::npos) return "";
  std::istringstream fields(stat->substr(close + 1));
  std::string field;
  for (int k = 3; k <= 22 && fields >> field; ++k)
    if (k == 22) return field;
  return "";
}

std::string NowText() {
  const std::time_t tt = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  std::tm tm{};
  gmtime_r(&tt, &tm);
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%d %H:%M:%S UTC", &tm);
  return text;
}

// Throws the refusal for the lock in `dir`: who holds it, or that its holder
// is gone. Returns (nothing to report) when the lock has vanished meanwhile.
void ReportLock(const fs::path& dir, const std::string& option) {
  const fs::path path = dir / kLockFileName;
  std::optional<std::string> text = ReadSmallFile(path);
  // The holder writes its details right after creating the file.
  for (int i = 0; i < 20 && text && text->empty(); ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
    text = ReadSmallFile(path);
  }
  if (!text) {
    if (errno == ENOENT) return;
    Refuse(option, dir,
           "in use by another run (its lock " + path.string() +
               " cannot be read: " + std::strerror(errno) + ")");
  }
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(*text);
    if (!j.is_object() || !j["pid"].is_number_integer()) throw std::runtime_error("no pid");
  } catch (const std::exception&) {
    Refuse(option, dir,
           "in use by another run (its lock " + path.string() +
               " names no process: remove it if no run uses the folder)");
  }
  const long pid = j["pid"].get<long>();
  const std::string host = j.value("host", ""), command = j.value("command", "quadtune");
  const std::string started = j.value("started", ""), process_start = j.value("process_start", "");
  const bool here = host == HostName();
  // The lock may be a stranger's (a shared folder): its texts are shown
  // escaped and cut, never as terminal control.
  std::string holder = Shown(command, 80) + " (pid " + std::to_string(pid);
  if (!here) holder += " on host " + Shown(host, 80);
  if (!started.empty()) holder += ", started " + Shown(started, 40);
  holder += ")";
  bool gone = false;
  if (here) {
    gone = ::kill(static_cast<pid_t>(pid), 0) != 0 && errno == ESRCH;
    const std::string now = gone ? "" : ProcessStart(pid);
    gone = gone || (!process_start.empty() && !now.empty() && now != process_start);
  }
  if (gone)
    Refuse(option, dir,
           "a lock left by " + holder + ", which is no longer running: remove " + path.string() +
               " if no run uses the folder");
  Refuse(option, dir,
         "in use by " + holder + ": one run writes a folder at a time" +
             (here ? "" : " (if that run is gone, remove " + path.string() + ")"));
}

// The lock that the second signal's immediate exit removes (interrupt.h):
// a copy of its path that no move of the OutputLock can invalidate.
char g_registered_lock[PATH_MAX] = {};
bool g_lock_registered = false;

// Puts `content` at `path` unless a file is there (EEXIST), whole: written
// to this run's own temporary file first, which link() then gives the
// lock's name only if it is free, so that no reader ever sees the lock
// created but still empty (another run starting at the same moment reported
// such a lock as naming no process). Where the file system has no hard
// links, the lock is created with O_EXCL and written after.
int Claim(const fs::path& path, const std::string& content) {
  const fs::path tmp = TemporaryFileFor(path);  // ".quadtune.lock.tmp.PID"
  int fd = CreateAfresh(tmp, 0644);
  if (fd < 0) return errno;
  bool written = WriteAll(fd, content);
  int error = errno;
  ::close(fd);
  if (written) {
    const int linked = ::link(tmp.c_str(), path.c_str());
    error = errno;
    ::unlink(tmp.c_str());
    if (linked == 0) return 0;
    if (error != EPERM && error != ENOTSUP && error != EOPNOTSUPP) return error;
  } else {
    ::unlink(tmp.c_str());
    return error;
  }
  fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0644);
  if (fd < 0) return errno;
  written = WriteAll(fd, content);
  error = errno;
  ::close(fd);
  if (written) return 0;
  ::unlink(path.c_str());
  return error;
}

}  // namespace

// Creates a folder's lock file for an OutputLock.
class OutputLockClaim {
 public:
  // 0 with `lock` holding `dir`'s lock, or the errno of the failure
  // (EEXIST: another run holds it).
  static int Try(const fs::path& dir, const std::string& command, OutputLock* lock) {
    const fs::path path = dir / kLockFileName;
    const nlohmann::ordered_json j = {{"pid", static_cast<long>(::getpid())},
                                      {"host", HostName()},
                                      {"command", "quadtune " + command},
                                      {"started", NowText()},
                                      {"process_start", ProcessStart(::getpid())}};
    const std::string content = j.dump() + "\n";
    if (const int error = Claim(path, content); error != 0) return error;
    lock->Release();
    lock->path_ = path;
    lock->content_ = content;
    // The one lock a process registers: a second, held at the same time
    // (tests), is removed by unwinding only.
    if (!g_lock_registered && path.native().size() < sizeof g_registered_lock) {
      std::memcpy(g_registered_lock, path.c_str(), path.native().size() + 1);
      g_lock_registered = true;
      RemoveOnImmediateExit(g_registered_lock);
    }
    return 0;
  }
};

OutputLock::OutputLock(OutputLock&& other) noexcept
    : path_(std::move(other.path_)), content_(std::move(other.content_)) {
  other.path_.clear();
}

OutputLock& OutputLock::operator=(OutputLock&& other) noexcept {
  if (this != &other) {
    Release();
    path_ = std::move(other.path_);
    content_ = std::move(other.content_);
    other.path_.clear();
  }
  return *this;
}

void OutputLock::Release() noexcept {
  if (path_.empty()) return;
  if (g_lock_registered && path_.native() == g_registered_lock) {
    RemoveOnImmediateExit(nullptr);
    g_lock_registered = false;
  }
  // Only this lock's own file: if someone removed it and another run has
  // claimed the folder since, that run's lock stays.
  if (ReadSmallFile(path_) == content_) ::unlink(path_.c_str());
  path_.clear();
}

OutputLock ClaimOutputDir(const fs::path& dir, const std::string& command,
                          const std::string& option) {
  for (int attempt = 0;; ++attempt) {
    OutputLock lock;
    const int error = OutputLockClaim::Try(dir, command, &lock);
    if (error == 0) return lock;
    if (error != EEXIST)
      Refuse(option, dir, std::string("cannot write there: ") + std::strerror(error));
    ReportLock(dir, option);  // throws while the lock is there
    if (attempt >= 3) Refuse(option, dir, "in use by other runs, claiming and releasing it");
  }
}

void CheckOutputNames(const fs::path& dir, const std::vector<fs::path>& files,
                      const std::string& option) {
  CheckTargetsAreFiles(option, dir, files);
  ProbeWritable(option, dir, CheckNameLengths(dir, files, option), dir);
}

void CheckOutputDir(const fs::path& dir, bool force, const std::vector<fs::path>& files) {
  CheckPathFits("--out", dir, dir / kLockFileName, kLockFileName, NameMax(dir));
  const fs::path probe = CheckNameLengths(dir, files, "--out");
  // Another run's check of a missing folder (below) makes it and removes it
  // again, so a folder seen here can be gone a moment later: it is then
  // checked again as missing, not refused as unreadable.
  for (int attempt = 0;; ++attempt) {
    std::error_code ec;
    const fs::file_status st = fs::status(dir, ec);
    if (ec && st.type() != fs::file_type::not_found) Refuse(dir, "cannot be used: " + ec.message());
    if (fs::exists(st)) {
      if (!fs::is_directory(st)) Refuse(dir, "exists and is not a folder");
      if (fs::exists(fs::symlink_status(dir / kLockFileName, ec))) ReportLock(dir, "--out");
      const bool empty = fs::is_empty(dir, ec);
      if (ec == std::errc::no_such_file_or_directory && attempt < 3) continue;
      if (ec) Refuse(dir, "cannot be read: " + ec.message());
      if (!empty && !force)
        Refuse(dir, "folder exists and is not empty (use --force to write into it)");
      try {
        CheckTargetsAreFiles("--out", dir, files);
        ProbeWritable("--out", dir, probe, dir);
      } catch (const config::ConfigError&) {
        if (!fs::exists(fs::symlink_status(dir, ec)) && attempt < 3) continue;
        throw;
      }
      return;
    }
    // Missing: make it to see that it can be made and written, then undo.
    const fs::path top = MakeFolders(dir, nullptr);
    try {
      ProbeWritable("--out", dir, probe, dir);
    } catch (const config::ConfigError&) {
      RemoveEmptyFolders(top, dir);
      // Made by the other run's check too, and removed by it meanwhile.
      if (top.empty() && !fs::exists(fs::symlink_status(dir, ec)) && attempt < 3) continue;
      throw;
    } catch (...) {
      RemoveEmptyFolders(top, dir);
      throw;
    }
    RemoveEmptyFolders(top, dir);
    return;
  }
}

namespace {

// Whether `dir` holds nothing but its lock. Another run's probe (a
// temporary file name, CheckOutputDir) lasts microseconds, so a folder that
// holds only such names is looked at again before it counts as used.
bool EmptyButLock(const fs::path& dir) {
  for (int look = 0; look < 50; ++look) {
    bool only_temporaries = true, empty = true;
    std::error_code ec;
    for (const auto& entry : fs::directory_iterator(dir, ec)) {
      const std::string name = entry.path().filename().string();
      if (name == kLockFileName) continue;
      empty = false;
      only_temporaries =
          only_temporaries && name.front() == '.' && name.find(".tmp.") != std::string::npos;
    }
    if (empty) return true;
    if (!only_temporaries) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return false;
}

}  // namespace

OutputDir PrepareOutputDir(const std::string& out, bool force, const std::string& command,
                           const std::vector<fs::path>& files) {
  for (int attempt = 0;; ++attempt) {
    OutputDir d;
    d.path = ResolveOutputDir(out, command);
    CheckOutputDir(d.path, force, files);
    bool existed = false;
    d.created_root = MakeFolders(d.path, &existed);
    d.made_path = !existed;
    // A default folder is this run's own: if another run took the name in
    // the same second, take the next one.
    if (out.empty() && existed && attempt < 100) continue;
    const int error = OutputLockClaim::Try(d.path, command, &d.lock);
    if (error == ENOENT && attempt < 3) continue;  // another run's check removed the folder
    if (error != 0) {
      RemoveEmptyFolders(d.created_root, d.path);
      if (error != EEXIST)
        Refuse(d.path, std::string("cannot write there: ") + std::strerror(error));
      ReportLock(d.path, "--out");  // throws while the lock is there
      if (attempt >= 3) Refuse(d.path, "in use by other runs, claiming and releasing it");
      continue;  // released meanwhile: try again
    }
    // The folder's one writer now: whether it is empty is decided here, not
    // by the check above, which another run could have overtaken.
    if (!force && !EmptyButLock(d.path)) {
      d.lock.Release();
      RemoveEmptyFolders(d.created_root, d.path);
      Refuse(d.path, "folder exists and is not empty (use --force to write into it)");
    }
    return d;
  }
}

void CheckOutputFile(const fs::path& file, const std::string& option) {
  std::error_code ec;
  const fs::file_status st = fs::status(file, ec);
  if (fs::is_directory(st)) Refuse(option, file, "is a folder; give a file name");
  if (fs::exists(st) && !fs::is_regular_file(st))
    Refuse(option, file, "exists and is not a regular file");
  const fs::path dir = file.has_parent_path() ? file.parent_path() : fs::path(".");
  const fs::file_status dst = fs::status(dir, ec);
  if (!fs::exists(dst)) Refuse(option, file, "its folder '" + dir.string() + "' does not exist");
  if (!fs::is_directory(dst)) Refuse(option, file, "'" + dir.string() + "' is not a folder");
  const fs::path tmp = TemporaryFileFor(file);
  CheckPathFits(option, file, tmp, tmp.filename(), NameMax(dir));
  ProbeWritable(option, dir, tmp.filename(), file);
}

void DiscardOutputDir(const OutputDir& out) noexcept {
  if (out.created_root.empty()) return;
  std::error_code ec;
  if (!out.made_path) {
    RemoveEmptyFolders(out.created_root, out.path);
    return;
  }
  fs::remove_all(out.path, ec);
  if (WithoutTrailingSeparator(out.path) != WithoutTrailingSeparator(out.created_root))
    RemoveEmptyFolders(out.created_root, WithoutTrailingSeparator(out.path).parent_path());
}

}  // namespace quadtune::cli
