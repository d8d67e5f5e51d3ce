#include "swarmsim/core/output_file.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <system_error>

namespace swarmsim {

namespace {

constexpr std::size_t kFlushBytes = 64 * 1024;

// Writes all of `text` to `fd`; the errno of the failure, or 0.
int WriteAll(int fd, std::string_view text) {
  while (!text.empty()) {
    const ssize_t n = ::write(fd, text.data(), text.size());
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) return errno;
    if (n == 0) return ENOSPC;
    text.remove_prefix(static_cast<std::size_t>(n));
  }
  return 0;
}

}  // namespace

OutputError::OutputError(const std::string& path, int error)
    : std::runtime_error("cannot write " + path + ": " + std::strerror(error)) {}

AppendFile::AppendFile(std::string path) : path_(std::move(path)) {
  fd_ = ::open(path_.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd_ < 0) throw OutputError(path_, errno);
}

AppendFile::~AppendFile() {
  if (fd_ >= 0) ::close(fd_);
}

void AppendFile::Append(std::string_view record) {
  buffer_.append(record);
  if (buffer_.size() >= kFlushBytes) Flush();
}

void AppendFile::Flush() {
  if (buffer_.empty()) return;
  if (fd_ < 0) throw OutputError(path_, EBADF);
  if (const int error = WriteAll(fd_, buffer_); error != 0) {
    // Cut off the part of a record that made it: the file ends with a whole record.
    if (::ftruncate(fd_, written_) == 0) ::lseek(fd_, written_, SEEK_SET);
    buffer_.clear();
    throw OutputError(path_, error);
  }
  written_ += static_cast<std::int64_t>(buffer_.size());
  buffer_.clear();
}

void AppendFile::Close() {
  if (fd_ < 0) return;
  Flush();
  const int fd = fd_;
  fd_ = -1;
  if (::close(fd) != 0) throw OutputError(path_, errno);
}

void WriteFileAtomically(const std::string& path, std::string_view text) {
  const std::string tmp = path + ".tmp";
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) throw OutputError(path, errno);
  int error = WriteAll(fd, text);
  if (::close(fd) != 0 && error == 0) error = errno;
  if (error == 0 && std::rename(tmp.c_str(), path.c_str()) != 0) error = errno;
  if (error != 0) {
    std::remove(tmp.c_str());
    throw OutputError(path, error);
  }
}

void WriteOutputFile(const std::string& path, std::string_view text) {
  std::error_code error;
  const auto type = std::filesystem::status(path, error).type();
  if (type == std::filesystem::file_type::regular ||
      type == std::filesystem::file_type::not_found) {
    WriteFileAtomically(path, text);
    return;
  }
  AppendFile file(path);
  file.Append(text);
  file.Close();
}

}  // namespace swarmsim
