#include "app/output/TemporaryFile.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <random>
#include <stdexcept>
#include <streambuf>
#include <vector>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace app {

namespace {

std::string errnoText() { return std::strerror(errno); }

// 8 random hex digits; the generator is seeded once per process from std::random_device.
std::string randomHex8() {
  static std::mt19937_64 gen = [] {
    std::random_device rd;
    std::seed_seq seq{rd(), rd(), rd(), static_cast<unsigned>(::getpid())};
    return std::mt19937_64(seq);
  }();
  char buf[9];
  std::snprintf(buf, sizeof buf, "%08x", static_cast<unsigned>(gen() & 0xffffffffu));
  return buf;
}

}  // namespace

// A std::streambuf writing to a file descriptor through a 64 KiB buffer; write errors make the
// stream fail (overflow/sync return an error) and are remembered in errorNumber().
class TemporaryFile::Buffer : public std::streambuf {
 public:
  explicit Buffer(int fd) : fd_(fd), storage_(1 << 16) {
    setp(storage_.data(), storage_.data() + storage_.size());
  }
  int errorNumber() const { return error_; }

 protected:
  int_type overflow(int_type c) override {
    if (!drain()) return traits_type::eof();
    if (!traits_type::eq_int_type(c, traits_type::eof())) {
      *pptr() = traits_type::to_char_type(c);
      pbump(1);
    }
    return traits_type::not_eof(c);
  }
  int sync() override { return drain() ? 0 : -1; }
  std::streamsize xsputn(const char* s, std::streamsize n) override {
    if (n >= static_cast<std::streamsize>(storage_.size())) {  // large blocks bypass the buffer
      if (!drain() || !writeAll(s, static_cast<std::size_t>(n))) return 0;
      return n;
    }
    return std::streambuf::xsputn(s, n);
  }

 private:
  bool drain() {
    const std::size_t n = static_cast<std::size_t>(pptr() - pbase());
    const bool ok = writeAll(pbase(), n);
    setp(storage_.data(), storage_.data() + storage_.size());
    return ok;
  }
  bool writeAll(const char* p, std::size_t n) {
    if (error_ != 0) return false;
    while (n > 0) {
      const ssize_t w = ::write(fd_, p, n);
      if (w < 0) {
        if (errno == EINTR) continue;  // a signal handler ran (app/run/Interruption.h)
        error_ = errno;
        return false;
      }
      p += w;
      n -= static_cast<std::size_t>(w);
    }
    return true;
  }
  int fd_;
  int error_ = 0;
  std::vector<char> storage_;
};

std::string temporaryNameFor(const std::string& target) { return target + "." + randomHex8() + ".tmp"; }

std::string folderOf(const std::string& path) {
  const std::filesystem::path parent = std::filesystem::path(path).parent_path();
  return parent.empty() ? std::string(".") : parent.string();
}

void syncFolder(const std::string& dir) {
  const int fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) return;
  ::fsync(fd);
  ::close(fd);
}

TemporaryFile::TemporaryFile(const std::string& target) : target_(target) {
  constexpr int kAttempts = 100;
  for (int attempt = 0; attempt < kAttempts && fd_ < 0; ++attempt) {
    path_ = temporaryNameFor(target);
    fd_ = ::open(path_.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0644);
    if (fd_ < 0 && errno != EEXIST)
      throw std::runtime_error("cannot create " + path_ + ": " + errnoText());
  }
  if (fd_ < 0)
    throw std::runtime_error("cannot create a temporary file for " + target + ": " +
                             std::to_string(kAttempts) + " names taken");
  buffer_ = std::make_unique<Buffer>(fd_);
  stream_ = std::make_unique<std::ostream>(buffer_.get());
}

TemporaryFile::~TemporaryFile() {
  if (fd_ >= 0) ::close(fd_);
  if (!renamed_) ::unlink(path_.c_str());
}

void TemporaryFile::finish() {
  stream_->flush();
  if (!*stream_ || buffer_->errorNumber() != 0)
    throw std::runtime_error("write failed on " + path_ + ": " +
                             (buffer_->errorNumber() != 0 ? std::strerror(buffer_->errorNumber())
                                                          : "the writer failed"));
  if (::fsync(fd_) != 0 && errno != EINVAL && errno != EROFS)
    throw std::runtime_error("fsync failed on " + path_ + ": " + errnoText());
  const int fd = fd_;
  fd_ = -1;
  if (::close(fd) != 0) throw std::runtime_error("closing " + path_ + " failed: " + errnoText());
}

void TemporaryFile::renameOverTarget() {
  if (fd_ >= 0) throw std::logic_error("TemporaryFile::renameOverTarget before finish()");
  if (::rename(path_.c_str(), target_.c_str()) != 0)
    throw std::runtime_error("cannot rename " + path_ + " to " + target_ + ": " + errnoText());
  renamed_ = true;
}

}  // namespace app
