// Output files whose every write is checked: a file that cannot be written (a full
// disk, a removed folder) throws OutputError naming the file and the reason, and what
// was written before stays whole (complete lines, or the previous complete file).
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>

namespace swarmsim {

/// A file that could not be written: what() is "cannot write PATH: REASON" (REASON as
/// strerror says, e.g. "No space left on device").
class OutputError : public std::runtime_error {
 public:
  /// `path` as given; `error` an errno value.
  OutputError(const std::string& path, int error);
};

/// A file written by appending whole records (lines): records are buffered and written
/// in one go by Flush(); when a write fails, the file is cut back to the end of the last
/// record written whole and OutputError is thrown, so that a reader never sees half a
/// record. Not copyable; the file is closed by the destructor (unchecked: call Close()).
class AppendFile {
 public:
  /// Creates (truncates) `path`; throws OutputError if it cannot.
  explicit AppendFile(std::string path);
  ~AppendFile();
  AppendFile(const AppendFile&) = delete;
  AppendFile& operator=(const AppendFile&) = delete;

  /// Buffers `record` (one or more whole lines); writes the buffer when it has grown
  /// past 64 KiB. Throws OutputError (see Flush).
  void Append(std::string_view record);
  /// Writes everything buffered; throws OutputError if the file cannot take it.
  void Flush();
  /// Flushes and closes the file; throws OutputError. Idempotent.
  void Close();

  /// The file's path, as given.
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  int fd_ = -1;
  std::string buffer_;        // whole records not yet written
  std::int64_t written_ = 0;  // bytes in the file, all of them whole records
};

/// Writes `text` to `path` atomically: to `path`.tmp, then renamed over `path`, so that
/// a reader sees the old or the new file, whole. Throws OutputError (the temporary
/// file removed) if it cannot.
void WriteFileAtomically(const std::string& path, std::string_view text);

/// Writes `text` to the file a user named on a command line: a regular file (or a new
/// one) is replaced atomically (WriteFileAtomically), anything else (/dev/stdout, a
/// pipe, a device) is written in place, every write checked. Throws OutputError.
void WriteOutputFile(const std::string& path, std::string_view text);

}  // namespace swarmsim
