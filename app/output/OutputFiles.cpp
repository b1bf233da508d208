#include "app/output/OutputFiles.h"

#include <cerrno>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <system_error>

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include "app/output/Csv.h"
#include "app/output/TemporaryFile.h"

namespace app {

namespace fs = std::filesystem;

namespace {

// An exclusive flock(2) of a folder, held while a run's pair is renamed into it.
class FolderLock {
 public:
  explicit FolderLock(const std::string& dir) : fd_(::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC)) {
    if (fd_ < 0) throw std::runtime_error("cannot open the folder " + dir + ": " + std::strerror(errno));
    while (::flock(fd_, LOCK_EX) != 0) {
      if (errno == EINTR) continue;
      const int e = errno;
      ::close(fd_);
      throw std::runtime_error("cannot lock the folder " + dir + ": " + std::strerror(e));
    }
  }
  ~FolderLock() { ::close(fd_); }  // closing releases the lock
  FolderLock(const FolderLock&) = delete;
  FolderLock& operator=(const FolderLock&) = delete;

 private:
  int fd_;
};

// Throws when `target` exists as something a file cannot be renamed over (a folder).
void requireReplaceable(const std::string& target) {
  struct stat st;
  if (::lstat(target.c_str(), &st) == 0 && S_ISDIR(st.st_mode))
    throw std::runtime_error(target + " is a folder: cannot replace it with the new file");
}

// A hard link to the file at `target` (if there is one), taken before it is replaced so that
// it can be put back; the destructor removes the link.
class Backup {
 public:
  explicit Backup(const std::string& target) : target_(target) {
    struct stat st;
    existed_ = ::lstat(target.c_str(), &st) == 0;
    if (!existed_) return;
    for (int attempt = 0; attempt < 100; ++attempt) {
      const std::string name = temporaryNameFor(target);
      if (::link(target.c_str(), name.c_str()) == 0) {
        path_ = name;
        return;
      }
      if (errno != EEXIST) return;
    }
  }
  ~Backup() {
    if (!path_.empty()) ::unlink(path_.c_str());
  }
  Backup(const Backup&) = delete;
  Backup& operator=(const Backup&) = delete;
  // Puts the target back as it was: the earlier file, or no file if there was none. False when
  // the earlier file could not be linked (a file system without hard links) or renamed back.
  bool restore() {
    if (!existed_) return ::unlink(target_.c_str()) == 0;
    if (path_.empty() || ::rename(path_.c_str(), target_.c_str()) != 0) return false;
    path_.clear();
    return true;
  }

 private:
  std::string target_, path_;
  bool existed_ = false;
};

}  // namespace

std::string csvPathOf(const std::string& dir, const std::string& name) {
  return (fs::path(dir) / (name + ".csv")).string();
}
std::string jsonPathOf(const std::string& dir, const std::string& name) {
  return (fs::path(dir) / (name + ".json")).string();
}

bool isSameFile(const std::string& a, const std::string& b) {
  std::error_code ea, eb;
  const fs::path ca = fs::weakly_canonical(a, ea), cb = fs::weakly_canonical(b, eb);
  return !ea && !eb ? ca == cb : fs::path(a).lexically_normal() == fs::path(b).lexically_normal();
}

void prepareOutputFolder(const std::string& dir) {
  std::error_code ec;
  if (!fs::exists(dir, ec)) {
    fs::create_directories(dir, ec);
    if (ec)
      throw std::invalid_argument("--out '" + dir + "': cannot create the output folder (" +
                                  ec.message() + ")");
  }
  if (!fs::is_directory(dir, ec))
    throw std::invalid_argument("--out '" + dir + "': exists but is not a folder");
  // Root may write where permissions say no, so ask the file system rather than the mode bits:
  // with an unnamed file (O_TMPFILE), which leaves nothing behind even when a signal kills the
  // process mid-check (a named probe did: seen once in CI as a stray .tmp after SIGTERM). Where
  // the file system has no O_TMPFILE (procfs, some network file systems), with a named
  // temporary like the real ones, removed at once.
  const int fd = ::open(dir.c_str(), O_TMPFILE | O_WRONLY | O_CLOEXEC, 0600);
  if (fd >= 0) {
    ::close(fd);
    return;
  }
  const int openError = errno;
  if (openError != EOPNOTSUPP && openError != EISDIR && openError != EINVAL)
    throw std::invalid_argument("--out '" + dir + "': the output folder is not writable (" +
                                std::strerror(openError) + ")");
  try {
    TemporaryFile probe((fs::path(dir) / ".lpctl-write-test").string());
  } catch (const std::runtime_error& e) {
    throw std::invalid_argument("--out '" + dir + "': the output folder is not writable (" +
                                e.what() + ")");
  }
}

void writeFileAtomically(const std::string& path,
                         const std::function<void(std::ostream&)>& writer) {
  try {
    TemporaryFile tmp(path);
    writer(tmp.stream());
    tmp.finish();
    requireReplaceable(path);
    tmp.renameOverTarget();
    syncFolder(folderOf(path));
  } catch (const std::exception& e) {
    throw std::runtime_error(path + ": " + e.what());
  }
}

void writeRunFiles(const std::string& csv, const std::string& json, const Recorder& record,
                   const std::function<void(std::ostream&, double)>& writeJson) {
  try {
    const auto start = std::chrono::steady_clock::now();
    TemporaryFile csvTmp(csv);
    writeCsv(csvTmp.stream(), record);
    csvTmp.finish();
    const double csvSeconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    TemporaryFile jsonTmp(json);
    writeJson(jsonTmp.stream(), csvSeconds);
    jsonTmp.finish();

    const std::string dir = folderOf(csv);
    const FolderLock lock(dir);
    requireReplaceable(csv);
    requireReplaceable(json);
    Backup previousCsv(csv);
    csvTmp.renameOverTarget();
    try {
      jsonTmp.renameOverTarget();
    } catch (...) {
      if (!previousCsv.restore())
        throw std::runtime_error(json + ": cannot rename the new JSON into place, and the earlier " +
                                 csv + " could not be restored (the new CSV is in its place)");
      throw;
    }
    syncFolder(dir);
  } catch (const std::exception& e) {
    throw std::runtime_error(std::string("writing the run files failed: ") + e.what());
  }
}

}  // namespace app
