#include "swarmsim/cli/run_lock.h"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <thread>

#include "swarmsim/core/output_file.h"

namespace swarmsim::cli {

namespace {

// A reader checking the lock holds it for an instant: try a few times before refusing.
constexpr int kAttempts = 5;
constexpr std::chrono::milliseconds kRetry{20};

// The pid written in the lock file ("?" if it holds none).
std::string HolderPid(int fd) {
  char text[32] = {};
  const ssize_t n = ::pread(fd, text, sizeof text - 1, 0);
  std::string pid(text, n > 0 ? static_cast<std::size_t>(n) : 0);
  while (!pid.empty() && (pid.back() == '\n' || pid.back() == ' ')) pid.pop_back();
  return pid.empty() ? "?" : pid;
}

// What refuses a folder whose lock process `pid` holds.
FolderInUse InUse(const std::string& dir, const std::string& pid) {
  return FolderInUse(dir + " is in use by a running run (pid " + pid + ")");
}

}  // namespace

RunLock::RunLock(const std::string& dir) : path_(dir + "/.lock") {
  const std::string& path = path_;
  fd_ = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0) throw OutputError(path, errno);
  for (int attempt = 1;; ++attempt) {
    if (::flock(fd_, LOCK_EX | LOCK_NB) == 0) break;
    if (errno != EWOULDBLOCK || attempt == kAttempts) {
      const int error = errno;
      const std::string pid = HolderPid(fd_);
      ::close(fd_);
      fd_ = -1;
      if (error != EWOULDBLOCK) throw OutputError(path, error);
      throw InUse(dir, pid);
    }
    std::this_thread::sleep_for(kRetry);
  }
  const std::string pid = std::to_string(::getpid()) + "\n";
  if (::ftruncate(fd_, 0) != 0 || ::pwrite(fd_, pid.data(), pid.size(), 0) < 0) {
    const int error = errno;
    ::close(fd_);
    fd_ = -1;
    throw OutputError(path, error);
  }
}

RunLock::~RunLock() {
  if (fd_ < 0) return;
  ::unlink(path_.c_str());  // still held: a run that opens it now finds it in use
  ::close(fd_);
}

}  // namespace swarmsim::cli
