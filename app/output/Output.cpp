#include "app/output/Output.h"

#include <charconv>
#include <chrono>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <ostream>
#include <sstream>
#include <stdexcept>
#include <system_error>
#include <unistd.h>

#include "lp/solver/Solver.h"

namespace app {

namespace fs = std::filesystem;

namespace {

// Appends v with 17 significant digits (the %.17g form: round-trip exact). to_chars is several
// times faster than printf, which matters for the chain's 800-column CSV.
void appendNumber(std::string* out, double v) {
  char buf[32];
  const auto res = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::general, 17);
  out->append(buf, res.ptr);
}

void appendInt(std::string* out, long v) {
  char buf[24];
  const auto res = std::to_chars(buf, buf + sizeof buf, v);
  out->append(buf, res.ptr);
}

// Minimal JSON writer: objects, arrays, strings, numbers (non-finite as null). Keeps track of
// commas so that callers only say what to write.
class JsonWriter {
 public:
  explicit JsonWriter(std::ostream& out) : out_(out) {}

  void beginObject(const char* key = nullptr) { open(key, '{'); }
  void endObject() { close('}'); }
  void beginArray(const char* key = nullptr) { open(key, '['); }
  void endArray() { close(']'); }

  void value(const char* key, double v) {
    item(key);
    writeNumber(v);
  }
  void value(const char* key, int v) {
    item(key);
    out_ << v;
  }
  void value(const char* key, long v) {
    item(key);
    out_ << v;
  }
  void value(const char* key, bool v) {
    item(key);
    out_ << (v ? "true" : "false");
  }
  void value(const char* key, const std::string& v) {
    item(key);
    writeString(v);
  }
  void value(const char* key, const char* v) { value(key, std::string(v)); }
  // Numeric arrays on one line: [1, 2, 3].
  void value(const char* key, const Eigen::VectorXd& v) {
    item(key);
    out_ << '[';
    for (Eigen::Index i = 0; i < v.size(); ++i) {
      if (i) out_ << ", ";
      writeNumber(v[i]);
    }
    out_ << ']';
  }
  void finish() { out_ << '\n'; }

 private:
  void item(const char* key) {
    if (!first_.empty()) {
      if (!first_.back()) out_ << ',';
      first_.back() = false;
      out_ << '\n' << std::string(2 * first_.size(), ' ');
    }
    if (key != nullptr) {
      writeString(key);
      out_ << ": ";
    }
  }
  void open(const char* key, char c) {
    item(key);
    out_ << c;
    first_.push_back(true);
  }
  void close(char c) {
    const bool empty = first_.back();
    first_.pop_back();
    if (!empty) out_ << '\n' << std::string(2 * first_.size(), ' ');
    out_ << c;
  }
  void writeNumber(double v) {
    if (!std::isfinite(v)) {
      out_ << "null";
      return;
    }
    std::string s;
    appendNumber(&s, v);
    out_ << s;
  }
  void writeString(const std::string& s) {
    out_ << '"';
    for (unsigned char c : s) {
      switch (c) {
        case '"': out_ << "\\\""; break;
        case '\\': out_ << "\\\\"; break;
        case '\n': out_ << "\\n"; break;
        case '\t': out_ << "\\t"; break;
        case '\r': out_ << "\\r"; break;
        default:
          if (c < 0x20) {
            char buf[8];
            std::snprintf(buf, sizeof buf, "\\u%04x", c);
            out_ << buf;
          } else {
            out_ << static_cast<char>(c);
          }
      }
    }
    out_ << '"';
  }

  std::ostream& out_;
  std::vector<bool> first_;  // per open container: no item written yet
};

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

std::vector<std::string> csvColumns(const Recorder& rec) {
  std::vector<std::string> c{"t"};
  for (int i = 1; i <= rec.numStates(); ++i) c.push_back("x" + std::to_string(i));
  for (int i = 1; i <= rec.numStates(); ++i) c.push_back("xd" + std::to_string(i));
  for (int i = 1; i <= rec.numInputs(); ++i) c.push_back("u" + std::to_string(i));
  if (rec.hasEndEffector()) c.insert(c.end(), {"ee_x", "ee_y", "ee_x_ref", "ee_y_ref"});
  if (rec.hasLpStats()) c.insert(c.end(), {"lp_status", "lp_iterations", "lp_time_us"});
  return c;
}

void writeCsv(std::ostream& out, const Recorder& rec) {
  std::string buf;
  const std::vector<std::string> cols = csvColumns(rec);
  for (std::size_t i = 0; i < cols.size(); ++i) {
    if (i) buf += ',';
    buf += cols[i];
  }
  buf += '\n';
  const int n = rec.numStates(), r = rec.numInputs();
  constexpr std::size_t kFlushBytes = 1 << 20;
  for (int k = 0; k < rec.numSamples(); ++k) {
    appendNumber(&buf, rec.time()[k]);
    for (int i = 0; i < n; ++i) {
      buf += ',';
      appendNumber(&buf, rec.state()(i, k));
    }
    for (int i = 0; i < n; ++i) {
      buf += ',';
      appendNumber(&buf, rec.reference()(i, k));
    }
    for (int i = 0; i < r; ++i) {
      buf += ',';
      appendNumber(&buf, rec.input()(i, k));
    }
    if (rec.hasEndEffector())
      for (int i = 0; i < 4; ++i) {
        buf += ',';
        appendNumber(&buf, rec.endEffector()(i, k));
      }
    if (rec.hasLpStats()) {
      buf += ',';
      buf += lp::toString(rec.lpStatus()[k]);
      buf += ',';
      appendInt(&buf, rec.lpIterations()[k]);
      buf += ',';
      appendNumber(&buf, rec.lpMicros()[k]);
    }
    buf += '\n';
    if (buf.size() >= kFlushBytes) {
      out.write(buf.data(), static_cast<std::streamsize>(buf.size()));
      buf.clear();
    }
  }
  out.write(buf.data(), static_cast<std::streamsize>(buf.size()));
  if (!out) throw std::runtime_error("writing the CSV failed");
}

void writeJson(std::ostream& out, const RunReport& report) {
  const ScenarioSettings& s = *report.settings;
  const RunSummary& sum = *report.summary;
  const RunTiming& tm = *report.timing;
  const std::vector<std::string> xUnits = stateUnits(s);
  const std::vector<std::string> uUnits = inputUnits(s);
  const bool lqr = s.kind == ScenarioKind::kMassLqr;

  JsonWriter j(out);
  j.beginObject();
  j.value("scenario", toString(s.kind));
  j.value("name", s.name);
  j.value("controller", lqr ? "lqr" : "lp");
  j.value("exit_code", report.exitCode);

  j.beginObject("parameters");
  j.value("dt_s", s.dt);
  j.value("duration_s", s.duration);
  j.value("samples", sum.numSamples);
  j.value("steps", sum.numSamples - 1);
  j.value("umax", s.umax);
  j.value("umax_unit", uUnits.front());
  j.value("integrator_accuracy", s.accuracy);
  j.value("out", s.outDir);
  j.value("start", "on the reference, x(0) = x_d(0)");
  switch (s.kind) {
    case ScenarioKind::kMass:
    case ScenarioKind::kMassLqr:
      j.value("mass_kg", s.mass);
      j.value("reference", "x_d = [5 sin t, 5 cos t] (m, m/s)");
      break;
    case ScenarioKind::kChain:
      j.value("order", s.order);
      j.value("reference", "x_d,i = (i-1)-th derivative of 5 sin t");
      break;
    case ScenarioKind::kArmCircle:
      j.value("l1_m", s.l1);
      j.value("l2_m", s.l2);
      j.value("m1_kg", s.m1);
      j.value("m2_kg", s.m2);
      j.value("elbow", s.elbow);
      j.value("center_m", Eigen::VectorXd(s.center));
      j.value("radius_m", s.radius);
      j.value("period_s", s.period);
      j.value("reference", "circle at constant speed, joint reference by inverse kinematics");
      break;
  }
  if (lqr) {
    j.value("lqr_q_diagonal", s.lqrQ);
    j.value("lqr_r", s.lqrR);
    j.value("clip", s.clip);
    j.beginArray("lqr_gain");
    for (Eigen::Index i = 0; i < report.lqrGain.rows(); ++i)
      j.value(nullptr, Eigen::VectorXd(report.lqrGain.row(i).transpose()));
    j.endArray();
  } else {
    j.value("weights", s.weights);
    j.value("x_min", s.xLower);
    j.value("x_max", s.xUpper);
    j.value("formulation", s.formulation);
    j.value("solver", s.solver);
    j.value("reference_at", s.referenceAtNextSample ? "k+1" : "k");
  }
  j.endObject();

  j.beginArray("tracking_error");
  for (std::size_t i = 0; i < sum.stateError.size(); ++i) {
    j.beginObject();
    j.value("state", "x" + std::to_string(i + 1));
    j.value("unit", xUnits[i]);
    j.value("max", sum.stateError[i].max);
    j.value("rms", sum.stateError[i].rms);
    j.endObject();
  }
  j.endArray();
  if (sum.hasEndEffector) {
    j.beginObject("end_effector_error");
    j.value("unit", "m");
    j.value("max", sum.endEffectorError.max);
    j.value("rms", sum.endEffectorError.rms);
    j.endObject();
  }
  j.beginArray("input");
  for (std::size_t i = 0; i < sum.maxAbsInput.size(); ++i) {
    j.beginObject();
    j.value("input", "u" + std::to_string(i + 1));
    j.value("unit", uUnits[i]);
    j.value("max_abs", sum.maxAbsInput[i]);
    j.value("effort", sum.inputEffort[i]);
    j.value("effort_unit", uUnits[i] + "·s");
    j.endObject();
  }
  j.endArray();
  j.value("max_abs_u", sum.maxAbsU);
  j.value("max_abs_u_unit", uUnits.front());
  j.value("samples_at_input_bound", sum.samplesAtInputBound);

  if (sum.hasLp) {
    j.beginObject("lp");
    j.value("solve_time_unit", "us");
    j.value("solve_time_median_us", sum.lpMedianMicros);
    j.value("solve_time_p99_us", sum.lpP99Micros);
    j.value("solve_time_max_us", sum.lpMaxMicros);
    j.value("solve_time_mean_us", sum.lpMeanMicros);
    j.value("warm_max_us", sum.lpWarmMaxMicros);
    j.value("warm_max_sample", sum.lpWarmMaxSample);
    j.value("warm_max_iterations", sum.lpWarmMaxIterations);
    j.value("warm_max_over_median", sum.lpWarmMaxOverMedian);
    j.value("total_iterations", sum.lpTotalIterations);
    j.value("non_optimal", sum.lpNonOptimal);
    j.beginObject("status_counts");
    for (const auto& [status, count] : sum.lpStatusCounts) j.value(status.c_str(), count);
    j.endObject();
    j.endObject();
  }

  j.beginObject("integrator");
  j.value("steps_taken", report.integrator.stepsTaken);
  j.value("steps_attempted", report.integrator.stepsAttempted);
  j.value("realizations", report.integrator.realizations);
  j.endObject();

  j.beginObject("run_time_s");
  j.value("setup", tm.setup);
  j.value("loop", tm.loop);
  j.value("plant_step", tm.plantStep);
  j.value("model", tm.model);
  j.value("reference", tm.reference);
  j.value("controller", tm.controller);
  j.value("recording", tm.recording);
  j.value("csv_write", report.csvWriteSeconds);
  j.value("total", tm.setup + tm.loop + report.csvWriteSeconds);
  j.endObject();
  j.endObject();
  j.finish();
  if (!out) throw std::runtime_error("writing the JSON summary failed");
}

std::string csvPathOf(const ScenarioSettings& s) {
  return (fs::path(s.outDir) / (s.name + ".csv")).string();
}
std::string jsonPathOf(const ScenarioSettings& s) {
  return (fs::path(s.outDir) / (s.name + ".json")).string();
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

void writeRunFiles(const ScenarioSettings& s, const Recorder& record, RunReport report) {
  const std::string csv = csvPathOf(s), json = jsonPathOf(s);
  const std::string csvTmp = csv + ".tmp", jsonTmp = json + ".tmp";
  bool csvRenamed = false;
  try {
    const auto start = std::chrono::steady_clock::now();
    writeToFile(csvTmp, [&](std::ostream& o) { writeCsv(o, record); });
    report.csvWriteSeconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    writeToFile(jsonTmp, [&](std::ostream& o) { writeJson(o, report); });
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
