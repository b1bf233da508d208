// The consumer programs' checks: each prints one line (what, got, want, ok/FAILED) and counts its
// failures; finish() prints the verdict and gives the exit code.
#pragma once

#include <cstdio>

namespace consumer {

inline int failures = 0;

inline void check(bool ok, const char* what, double got, double want) {
  std::printf("%-52s got %.17g, want %.17g: %s\n", what, got, want, ok ? "ok" : "FAILED");
  if (!ok) ++failures;
}

inline int finish(const char* program) {
  std::printf("%s: %s\n", program, failures == 0 ? "all checks passed" : "FAILED");
  return failures == 0 ? 0 : 1;
}

}  // namespace consumer
