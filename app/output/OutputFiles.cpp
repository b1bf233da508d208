#include "app/output/OutputFiles.h"

#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <system_error>
#include <unistd.h>

#include "app/output/Csv.h"

namespace app {

namespace fs = std::filesystem;

namespace {

void removeQuietly(const std::string& path) {
  std::error_code ec;
  fs::remove(path, ec);
}

void writeToFile(const std::string& path, const std::function<void(std::ostream&)>& writer) {
  std::ofstream f(path, std::ios::binary | std::ios::trunc);
  if (!f) throw std::runtime_error("cannot create " + path + ": " + std::strerror(errno));
  writer(f);
  f.flush();
  if (!f) throw std::runtime_error("write failed on " + path);
  f.close();
  if (f.fail()) throw std::runtime_error("closing " + path + " failed");
}

void renameInto(const std::string& from, const std::string& to) {
  std::error_code ec;
  fs::rename(from, to, ec);
  if (ec) throw std::runtime_error("cannot rename " + from + " to " + to + ": " + ec.message());
}

}  // namespace

std::string csvPathOf(const std::string& dir, const std::string& name) {
  return (fs::path(dir) / (name + ".csv")).string();
}
std::string jsonPathOf(const std::string& dir, const std::string& name) {
  return (fs::path(dir) / (name + ".json")).string();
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
  // Root may write where permissions say no, so ask the file system rather than the mode bits.
  const std::string probe =
      (fs::path(dir) / (".lpctl-write-test-" + std::to_string(::getpid()) + ".tmp")).string();
  std::FILE* f = std::fopen(probe.c_str(), "wb");
  if (f == nullptr)
    throw std::invalid_argument("--out '" + dir + "': the output folder is not writable (" +
                                std::strerror(errno) + ")");
  std::fclose(f);
  removeQuietly(probe);
}

void writeFileAtomically(const std::string& path,
                         const std::function<void(std::ostream&)>& writer) {
  const std::string tmp = path + ".tmp";
  try {
    writeToFile(tmp, writer);
    renameInto(tmp, path);
  } catch (const std::exception& e) {
    removeQuietly(tmp);
    throw std::runtime_error(path + ": " + e.what());
  }
}

void writeRunFiles(const std::string& csv, const std::string& json, const Recorder& record,
                   const std::function<void(std::ostream&, double)>& writeJson) {
  const std::string csvTmp = csv + ".tmp", jsonTmp = json + ".tmp";
  bool csvRenamed = false;
  try {
    const auto start = std::chrono::steady_clock::now();
    writeToFile(csvTmp, [&](std::ostream& o) { writeCsv(o, record); });
    const double csvSeconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    writeToFile(jsonTmp, [&](std::ostream& o) { writeJson(o, csvSeconds); });
    renameInto(csvTmp, csv);
    csvRenamed = true;
    renameInto(jsonTmp, json);
  } catch (const std::exception& e) {
    removeQuietly(csvTmp);
    removeQuietly(jsonTmp);
    // A CSV renamed just before the JSON rename failed would otherwise be left without summary.
    if (csvRenamed) removeQuietly(csv);
    throw std::runtime_error(std::string("writing the run files failed: ") + e.what());
  }
}

}  // namespace app
