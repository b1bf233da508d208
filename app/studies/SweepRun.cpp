#include "app/studies/SweepRun.h"

#include <atomic>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <ostream>
#include <stdexcept>
#include <thread>

#include "app/output/OutputFiles.h"
#include "app/output/ProgressBar.h"
#include "app/run/RunScenario.h"

namespace app {

namespace fs = std::filesystem;

namespace {

std::string sixDigits(std::size_t index) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%06zu", index);
  return buf;
}

Json readJsonFile(const std::string& path) {
  std::ifstream f(path);
  if (!f) throw std::invalid_argument("cannot read " + path);
  const Json j = Json::parse(f, nullptr, /*allow_exceptions=*/false);
  if (j.is_discarded()) throw std::invalid_argument(path + ": not valid JSON");
  return j;
}

Json folderJson(const SweepFolder& folder) {
  Json j = sweepGridJson(folder.grid);
  j["keep_runs"] = folder.keepRuns;
  j["chunk"] = folder.chunk;
  return j;
}

void writeJsonAtomically(const std::string& path, const Json& j) {
  writeFileAtomically(path, [&](std::ostream& out) { out << j.dump(2) << '\n'; });
}

std::string describeValues(const SweepGrid& grid, std::size_t index) {
  std::string s;
  const std::vector<std::string> values = grid.pointValues(index);
  for (std::size_t a = 0; a < values.size(); ++a)
    s += (a ? " " : "") + grid.axes[a].name + "=" + values[a];
  return s;
}

}  // namespace

std::string sweepGridPath(const std::string& dir) { return (fs::path(dir) / "sweep-grid.json").string(); }
std::string sweepPointPath(const std::string& dir, std::size_t index) {
  return (fs::path(dir) / "points" / (sixDigits(index) + ".json")).string();
}
std::string sweepCsvPath(const std::string& dir) { return (fs::path(dir) / "sweep.csv").string(); }

void prepareSweepFolder(const std::string& dir, const SweepFolder& folder, bool resume) {
  const std::string gridPath = sweepGridPath(dir);
  const Json wanted = folderJson(folder);
  if (resume && fs::exists(gridPath)) {
    if (readJsonFile(gridPath) != wanted)
      throw std::invalid_argument("--resume: " + gridPath +
                                  " describes another sweep (scenario, options or --vary differ)");
  }
  prepareOutputFolder(dir);
  prepareOutputFolder((fs::path(dir) / "points").string());
  if (folder.keepRuns) prepareOutputFolder((fs::path(dir) / "runs").string());
  if (!resume) {
    // An earlier sweep's points must not be merged into this one.
    std::error_code ec;
    for (const auto& entry : fs::directory_iterator(fs::path(dir) / "points", ec))
      if (entry.path().extension() == ".json") fs::remove(entry.path(), ec);
    fs::remove(sweepCsvPath(dir), ec);
  }
  writeJsonAtomically(gridPath, wanted);
}

SweepFolder readSweepFolder(const std::string& dir) {
  const std::string path = sweepGridPath(dir);
  if (!fs::exists(path))
    throw std::invalid_argument("'" + dir + "' is not a sweep folder (no " + path + ")");
  const Json j = readJsonFile(path);
  SweepFolder folder;
  folder.grid = sweepGridFromJson(j, path);
  try {
    folder.keepRuns = j.at("keep_runs").get<bool>();
    folder.chunk = j.at("chunk").get<std::size_t>();
  } catch (const std::exception& e) {
    throw std::invalid_argument(path + ": not a sweep grid description (" + e.what() + ")");
  }
  if (folder.chunk == 0) throw std::invalid_argument(path + ": chunk must be >= 1");
  return folder;
}

SweepRow runSweepPoint(const std::string& dir, const SweepFolder& folder, std::size_t index) {
  OptionMap options = folder.grid.pointOptions(index);
  RunRequest request;
  if (folder.keepRuns) {
    options["out"] = (fs::path(dir) / "runs").string();
    options["name"] = "point-" + sixDigits(index);
    request.writeFiles = true;
  }
  const RunOutcome o = runScenario(folder.grid.scenario, options, request);
  const SweepRow row = sweepRow(index, folder.grid.pointValues(index), o);
  writeJsonAtomically(sweepPointPath(dir, index), sweepRowJson(row));
  return row;
}

SweepRunCounts runSweepPoints(const std::string& dir, const SweepFolder& folder,
                              const std::vector<std::size_t>& indices, unsigned jobs,
                              bool skipFinished, std::ostream* log, ProgressBar* progress) {
  std::vector<std::size_t> todo;
  SweepRunCounts counts;
  for (std::size_t i : indices) {
    if (skipFinished && fs::exists(sweepPointPath(dir, i))) {
      ++counts.skipped;
      // Its exit code counts too: the sweep's exit code (3) covers every point, run now or before.
      const std::string path = sweepPointPath(dir, i);
      if (sweepRowFromJson(readJsonFile(path), path).exitCode != 0) ++counts.skippedFailed;
    } else
      todo.push_back(i);
  }
  if (progress != nullptr) {
    progress->setTotal(static_cast<long>(todo.size()));
    if (log != nullptr && progress->enabled()) log = &progress->lines();
  }
  std::atomic<std::size_t> next{0};
  std::mutex mutex;  // counts, log, firstError
  std::exception_ptr firstError;
  const auto worker = [&] {
    while (true) {
      const std::size_t k = next++;
      if (k >= todo.size()) return;
      {
        std::lock_guard<std::mutex> lock(mutex);
        if (firstError) return;
      }
      try {
        const SweepRow row = runSweepPoint(dir, folder, todo[k]);
        if (progress != nullptr) progress->add();
        std::lock_guard<std::mutex> lock(mutex);
        ++counts.ran;
        if (row.exitCode != 0) {
          ++counts.failed;
          if (log != nullptr)
            *log << "point " << row.index << " (" << describeValues(folder.grid, row.index)
                 << "): exit code " << row.exitCode
                 << (row.message.empty() ? "" : ": " + row.message)
                 << (row.exitCode == 3 ? ": " + std::to_string(row.lpNonOptimal) +
                                             " sample LP(s) did not end optimal"
                                       : std::string())
                 << "\n";
        }
      } catch (...) {
        std::lock_guard<std::mutex> lock(mutex);
        if (!firstError) firstError = std::current_exception();
      }
    }
  };
  const unsigned n = std::max(1u, std::min<unsigned>(jobs, static_cast<unsigned>(todo.size())));
  std::vector<std::thread> threads;
  for (unsigned t = 1; t < n; ++t) threads.emplace_back(worker);
  worker();
  for (std::thread& t : threads) t.join();
  if (firstError) std::rethrow_exception(firstError);
  return counts;
}

SweepCollection collectSweepPoints(const std::string& dir, const SweepFolder& folder) {
  SweepCollection c;
  for (std::size_t i = 0; i < folder.grid.size(); ++i) {
    const std::string path = sweepPointPath(dir, i);
    if (!fs::exists(path)) {
      c.missing.push_back(i);
      continue;
    }
    SweepRow row = sweepRowFromJson(readJsonFile(path), path);
    if (row.index != i || row.values != folder.grid.pointValues(i))
      throw std::invalid_argument(path + ": belongs to another grid (point " +
                                  std::to_string(row.index) + ", values differ from " +
                                  describeValues(folder.grid, i) + ")");
    c.rows.push_back(std::move(row));
  }
  return c;
}

std::string indexList(const std::vector<std::size_t>& indices, std::size_t limit) {
  std::string s;
  for (std::size_t k = 0; k < indices.size() && k < limit; ++k)
    s += (k ? ", " : "") + std::to_string(indices[k]);
  if (indices.size() > limit) s += ", ... (" + std::to_string(indices.size()) + " in all)";
  return s;
}

}  // namespace app
