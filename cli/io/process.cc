#include "cli/io/process.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <stdexcept>

extern char** environ;

namespace quadtune::cli {
namespace {

namespace fs = std::filesystem;

// Closes a descriptor when it goes out of scope.
struct Fd {
  int fd = -1;
  Fd() = default;
  explicit Fd(int f) : fd(f) {}
  Fd(const Fd&) = delete;
  Fd& operator=(const Fd&) = delete;
  ~Fd() {
    if (fd >= 0) ::close(fd);
  }
};

[[noreturn]] void Fail(const std::string& what, int err) {
  throw std::runtime_error(what + " (" + std::strerror(err) + ")");
}

// The log, created afresh: whatever has its name (a file, or a link someone
// left to point elsewhere) is removed first, and O_EXCL | O_NOFOLLOW refuse
// anything that appears in between, so the program's output never goes
// through a link into another file.
int OpenLog(const fs::path& log) {
  if (log.empty()) return ::open("/dev/null", O_WRONLY | O_CLOEXEC);
  if (::unlink(log.c_str()) != 0 && errno != ENOENT)
    Fail("cannot replace '" + log.string() + "'", errno);
  return ::open(log.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0644);
}

std::string StartFailure(const ProgramRun& run) {
  return "cannot start '" + run.program.string() + "'" +
         (run.cwd.empty() ? "" : " in '" + run.cwd.string() + "'");
}

int WaitFor(pid_t pid) {
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) Fail("waiting for a child process failed", errno);
  }
  if (WIFEXITED(status)) return WEXITSTATUS(status);
  if (WIFSIGNALED(status)) return 128 + WTERMSIG(status);
  return 1;
}

}  // namespace

fs::path FindProgram(const std::string& name) {
  if (name.empty() || name.find('/') != std::string::npos) return {};
  const char* path = std::getenv("PATH");
  if (path == nullptr) return {};
  const std::string dirs = path;
  for (size_t start = 0; start <= dirs.size();) {
    size_t end = dirs.find(':', start);
    if (end == std::string::npos) end = dirs.size();
    const std::string dir = dirs.substr(start, end - start);
    start = end + 1;
    if (dir.empty() || dir.front() != '/') continue;  // relative: see the header
    const fs::path candidate = fs::path(dir) / name;
    struct stat st {};
    if (::stat(candidate.c_str(), &st) == 0 && S_ISREG(st.st_mode) &&
        ::access(candidate.c_str(), X_OK) == 0)
      return candidate;
  }
  return {};
}

int RunProgram(const ProgramRun& run) {
  if (!run.program.is_absolute())
    throw std::runtime_error("RunProgram: '" + run.program.string() + "' is not an absolute path");
  std::vector<std::string> words = {run.program.string()};
  words.insert(words.end(), run.args.begin(), run.args.end());
  std::vector<char*> argv;
  for (std::string& w : words) argv.push_back(w.data());
  argv.push_back(nullptr);

  const Fd in(::open("/dev/null", O_RDONLY | O_CLOEXEC));
  if (in.fd < 0) Fail("cannot open /dev/null", errno);
  const Fd out(OpenLog(run.log));
  if (out.fd < 0) Fail("cannot create '" + run.log.string() + "'", errno);

  pid_t pid = -1;
#if QUADTUNE_HAVE_SPAWN_CHDIR
  posix_spawn_file_actions_t actions;
  if (int err = posix_spawn_file_actions_init(&actions); err != 0) Fail("posix_spawn", err);
  // dup2 onto 0, 1 and 2 clears close-on-exec on the copies only.
  int err = posix_spawn_file_actions_adddup2(&actions, in.fd, 0);
  if (err == 0) err = posix_spawn_file_actions_adddup2(&actions, out.fd, 1);
  if (err == 0) err = posix_spawn_file_actions_adddup2(&actions, out.fd, 2);
  if (err == 0 && !run.cwd.empty())
    err = posix_spawn_file_actions_addchdir_np(&actions, run.cwd.c_str());
  if (err == 0) err = posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (err != 0) Fail(StartFailure(run), err);
#else
  // No posix_spawn_file_actions_addchdir_np (glibc < 2.29): fork and exec,
  // the child calling only async-signal-safe functions, and telling its
  // errno through a close-on-exec pipe (which closes empty on success).
  int pipe_fds[2];
  if (::pipe2(pipe_fds, O_CLOEXEC) != 0) Fail("pipe", errno);
  const Fd report_read(pipe_fds[0]);
  Fd report_write(pipe_fds[1]);
  const char* cwd = run.cwd.empty() ? nullptr : run.cwd.c_str();
  pid = ::fork();
  if (pid < 0) Fail("fork", errno);
  if (pid == 0) {
    if (::dup2(in.fd, 0) >= 0 && ::dup2(out.fd, 1) >= 0 && ::dup2(out.fd, 2) >= 0 &&
        (cwd == nullptr || ::chdir(cwd) == 0))
      ::execve(argv[0], argv.data(), environ);
    const int child_err = errno;
    [[maybe_unused]] const ssize_t n = ::write(report_write.fd, &child_err, sizeof child_err);
    ::_exit(127);
  }
  ::close(report_write.fd);
  report_write.fd = -1;
  int child_err = 0;
  ssize_t n;
  while ((n = ::read(report_read.fd, &child_err, sizeof child_err)) < 0 && errno == EINTR) {
  }
  if (n == static_cast<ssize_t>(sizeof child_err)) {
    WaitFor(pid);
    Fail(StartFailure(run), child_err);
  }
#endif
  return WaitFor(pid);
}

}  // namespace quadtune::cli
