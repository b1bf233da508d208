// Shared by the benchmarks: environment settings and output files.
#pragma once

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "app/studies/TraceReplay.h"

namespace bench {

// FNV-1a step over the 8 bytes of v (its exact bits): the profile drivers' hash of every
// sample's solution, equal exactly when every value is bitwise the same.
inline std::uint64_t hashBits(std::uint64_t h, double v) {
  std::uint64_t bits;
  std::memcpy(&bits, &v, sizeof bits);
  for (int b = 0; b < 8; ++b) {
    h ^= (bits >> (8 * b)) & 0xFF;
    h *= 0x100000001B3ULL;
  }
  return h;
}

// SolverOptions::refactorAfterPivots = P (and refactorAfterPivotsFill = F) from the environment
// variable `name`, "P" or "P:F"; the options are unchanged when it is unset.
inline void refactorAfterPivotsFromEnv(const char* name, lp::SolverOptions* options) {
  const char* v = std::getenv(name);
  if (!v) return;
  options->refactorAfterPivots = std::atoi(v);
  if (const char* f = std::strchr(v, ':')) options->refactorAfterPivotsFill = std::atof(f + 1);
}

// Positive integer from the environment variable `name`, or fallback when it is unset.
inline int envInt(const char* name, int fallback) {
  const char* v = std::getenv(name);
  return v ? std::max(1, std::atoi(v)) : fallback;
}

// Comma-separated list from the environment variable `name`, or fallback when it is unset.
inline std::vector<std::string> envList(const char* name, std::vector<std::string> fallback) {
  const char* v = std::getenv(name);
  if (!v) return fallback;
  std::vector<std::string> out;
  std::stringstream ss(v);
  std::string item;
  while (std::getline(ss, item, ','))
    if (!item.empty()) out.push_back(item);
  return out;
}

// The results folder: LPCTL_BENCH_OUT, default "output" (created if missing).
inline std::filesystem::path outputDir() {
  const char* envOut = std::getenv("LPCTL_BENCH_OUT");
  const std::filesystem::path dir = envOut ? envOut : "output";
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  return dir;
}

// Writes text to path through a temporary file and a rename, so that an interrupted run never
// leaves a truncated result file; failures are reported on stderr prefixed by program.
inline void writeAtomically(const std::filesystem::path& path, const std::string& text,
                            const char* program) {
  const std::filesystem::path tmp = path.string() + ".tmp";
  {
    std::ofstream f(tmp, std::ios::binary | std::ios::trunc);
    f << text;
    if (!f) {
      std::cerr << program << ": cannot write " << tmp << "\n";
      return;
    }
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) std::cerr << program << ": cannot rename " << tmp << "\n";
}

// Each result's answers (objective and primal infeasibility per sample) checked against the
// in-house simplex's result of the same case (sameCase(a, b)); prints one warning naming the case
// (label(r)) for every result with failing answers. Result: solver, objective,
// primalInfeasibility, answers (app::AnswerCheck).
template <class Result, class SameCase, class Label>
void checkAnswersAgainstInHouse(std::vector<Result>& results, SameCase sameCase, Label label) {
  for (Result& r : results) {
    app::ReplayCosts mine, inHouse;
    mine.objective = r.objective;
    mine.primalInfeasibility = r.primalInfeasibility;
    bool haveInHouse = false;
    for (const Result& o : results)
      if (o.solver == "simplex" && sameCase(o, r) && &o != &r) {
        inHouse.objective = o.objective;
        inHouse.primalInfeasibility = o.primalInfeasibility;
        haveInHouse = true;
      }
    r.answers = app::checkAnswers(mine, haveInHouse ? &inHouse : nullptr);
    if (r.answers.failing > 0)
      std::printf("WARNING: %s: %d of %d answers fail the check (%d primal infeasible > %g, worst %.3g; "
                  "%d objective off the in-house simplex's by > %g relative, worst %.3g; worst at sample %d): "
                  "its times are those of wrong answers\n",
                  label(r).c_str(), r.answers.failing, r.answers.checked, r.answers.primalFailing,
                  app::kAnswerPrimalTolerance, r.answers.worstPrimal, r.answers.objectiveFailing,
                  app::kAnswerObjectiveTolerance, r.answers.worstObjectiveGap, r.answers.worstSample);
  }
}

}  // namespace bench
