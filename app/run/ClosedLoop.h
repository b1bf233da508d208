// app::runClosedLoop — the sample loop of every simulation scenario and its in-memory record.
//
// Loop (k = 0..K, K = numSamples − 1, t_k = k·dt):
//   read x(k), t_k; evaluate x_d(k), x_d(k+1); plant model at x(k); controller -> u(k);
//   record (t, x, x_d, u, the LP's statistics, the extra columns); if k < K: plant.step(u(k)).
// The last sample's u(K) is the input the controller would apply next; it is recorded (so every
// row has an input) but never applied. A run starts at ClosedLoopParts::x0 if given, else at
// x_d(0) + x0Offset (on the reference without an offset).
//
// A failed LP (status other than optimal) does not stop the run: the sample index, time and
// status go to `log` (the first 20, then a count), the input is held at the previous sample's u
// (zero at k = 0), the status is recorded, and the caller turns failedLps > 0 into exit code 3.
// Inside the loop nothing allocates and nothing is written (the record is preallocated).
#pragma once

#include <iosfwd>
#include <memory>
#include <vector>

#include "app/control/Controller.h"
#include "app/run/Recorder.h"
#include "app/run/SampleColumns.h"
#include "dynamics/Plant.h"
#include "trajectories/Reference.h"

namespace app {

// Wall-clock split of a run (steady clock), s.
struct RunTiming {
  double setup = 0.0;       // checking the options, building plant, reference, controller
  double loop = 0.0;        // whole sample loop
  double plantStep = 0.0;   // plant.step (Simbody integration)
  double model = 0.0;       // plant.model (A, B, g at x(k))
  double reference = 0.0;   // x_d(k), x_d(k+1)
  double controller = 0.0;  // controller.control (LP update + solve, or LQR)
  double recording = 0.0;   // Recorder::record and the extra columns
};

struct RunResult {
  std::unique_ptr<Recorder> record;
  RunTiming timing;          // setup is the caller's (left 0 here)
  int failedLps = 0;         // samples whose LP did not end optimal
  dynamics::IntegratorStats integrator;  // Simbody integrator work over the run
};

// What one loop runs on; the caller keeps ownership.
struct ClosedLoopParts {
  dynamics::Plant* plant = nullptr;
  const trajectories::Reference* reference = nullptr;
  Controller* controller = nullptr;
  std::vector<SampleColumns*> columns;  // extra CSV columns, in order
  bool recordsLp = false;               // record the LP statistics (LP controllers)
  std::vector<double> x0, x0Offset;     // the start (n entries each, or empty; see above)
};

// Runs numSamples (≥ 1) samples of dt seconds. Throws what the plant, reference or controller
// throw (e.g. an integrator failure), after which the record is lost.
RunResult runClosedLoop(const ClosedLoopParts& parts, double dt, int numSamples, std::ostream& log);

}  // namespace app
