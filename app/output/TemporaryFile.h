// app::TemporaryFile — a new file beside a target, written through an std::ostream and then
// renamed over the target (app/output/OutputFiles.h says how the output files use it).
//
// The name is TARGET.XXXXXXXX.tmp with 8 random hex digits, created with
// O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC and mode 0644 (the umask applies): it never opens an
// existing file and never follows a symbolic link; on a name collision it draws another name.
// Unless renamed, the file is removed by the destructor, so no path out of a scope (an exception
// included) leaves a temporary behind.
#pragma once

#include <memory>
#include <ostream>
#include <string>

namespace app {

class TemporaryFile {
 public:
  // Creates the temporary in target's folder. Throws std::runtime_error naming the file.
  explicit TemporaryFile(const std::string& target);
  ~TemporaryFile();  // removes the file unless renameOverTarget() succeeded
  TemporaryFile(const TemporaryFile&) = delete;
  TemporaryFile& operator=(const TemporaryFile&) = delete;

  const std::string& path() const { return path_; }
  const std::string& target() const { return target_; }
  std::ostream& stream() { return *stream_; }

  // Flushes, fsyncs and closes the file. Throws std::runtime_error naming it on a write error.
  void finish();
  // rename(2) over the target (finish() first). Throws std::runtime_error naming both.
  void renameOverTarget();

 private:
  class Buffer;
  std::string target_, path_;
  int fd_ = -1;
  bool renamed_ = false;
  std::unique_ptr<Buffer> buffer_;
  std::unique_ptr<std::ostream> stream_;
};

// A unique name beside `target` as TemporaryFile uses: TARGET.XXXXXXXX.tmp.
std::string temporaryNameFor(const std::string& target);

// fsync(2) of a folder, so renames in it are durable. Errors are ignored (not every file system
// syncs folders; the rename itself is already atomic).
void syncFolder(const std::string& dir);

// The folder of a file path ("." for a bare name).
std::string folderOf(const std::string& path);

}  // namespace app
