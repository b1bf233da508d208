// The disturbance, measurement and estimation option group (issue 11) of every simulation
// scenario. Defaults leave a run exactly as before (no disturbance, the full state measured
// exactly, no estimator, no extra CSV column).
//
//   --disturbance SPEC     input disturbance applied by Simbody, unknown to the controller:
//                          none | const:V | step:T:V | sin:A:OMEGA | random:STD, each number one
//                          value or one per input (dynamics/InputDisturbance.h)         none
//   --measure M            full | positions (x1 for the mass and chain, q for the arm)  full
//   --noise-std S          Gaussian measurement noise per measured channel: 0 or in
//                          [1e-50, 1e50] (its square is the default --kalman-r)          0
//   --seed N               seed of the noise and of random:STD, integer >= 0            1
//   --estimator E          none | kalman (app/control/KalmanFilter.h); default none when
//                          the full state is measured without noise and no disturbance is
//                          estimated, else kalman
//   --estimate-disturbance augment the filter with a constant input disturbance that the
//                          controller compensates (offset-free)
//   --kalman-q Q           filter process noise on every state, per sample (state units²)  1e-10
//   --kalman-qd QD         filter random-walk variance of d̂ per sample (input units²)     1e-3
//   --kalman-r R           filter measurement variance (state units²): default --noise-std²,
//                          1e-12 when that is 0
//
// Each filter variance (--kalman-q, --kalman-qd, --kalman-r) lies in [1e-100, 1e100].
//
// CSV columns (app/output/CsvColumns.h), only when their part is on: d1..dr (a disturbance is
// set), y1..yp (measured), xhat1..xhatn (an estimator runs), dhat1..dhatr (--estimate-disturbance).
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "app/cli/Options.h"
#include "app/control/KalmanFilter.h"
#include "app/output/RunJson.h"
#include "app/run/Measurement.h"
#include "app/run/SampleColumns.h"
#include "app/scenarios/ScenarioDescriptor.h"
#include "dynamics/InputDisturbance.h"

namespace app {

struct EstimationSettings {
  dynamics::InputDisturbance disturbance;  // none unless --disturbance
  bool positions = false;   // --measure positions
  int numMeasured = 0;      // p
  double noiseStd = 0.0;    // σ, state units
  std::uint64_t seed = 1;
  bool kalman = false;      // --estimator kalman (given or by default)
  bool estimateDisturbance = false;
  double processNoise = 1e-10, disturbanceNoise = 1e-3, measurementNoise = 1e-12;
  bool measurementNoiseGiven = false;  // --kalman-r given (else --noise-std squared or 1e-12)
  // Something measures: positions, noise or a filter (else the controller sees x exactly).
  bool measures() const { return positions || noiseStd > 0.0 || kalman; }
};

std::vector<OptionSpec> estimationOptions();

// The group's settings for a plant of `shape`. Throws std::invalid_argument naming the option: a
// bad --disturbance SPEC (as dynamics::parseInputDisturbance says), an unknown --measure or
// --estimator word, --estimator none with --measure positions or with --estimate-disturbance,
// a --noise-std in (0, 1e-50).
EstimationSettings estimationSettings(const OptionValues& values, const PlantShape& shape);

// The filter for these settings, from the plant's model at x_d(0); null without --estimator kalman.
// Throws std::invalid_argument naming --kalman-q, --kalman-r (and where it came from: --noise-std
// or the default), --kalman-qd and --measure when the filter's Riccati equation has no accurate
// solution for them.
std::unique_ptr<KalmanFilter> makeEstimator(const EstimationSettings& s, const PlantShape& shape,
                                            const dynamics::Plant& plant,
                                            const trajectories::Reference& reference, double dt);

// The CSV columns d, y, xhat, dhat that these settings produce (null when there are none).
// `plant` and `estimator` must outlive the columns.
std::unique_ptr<SampleColumns> estimationColumns(const EstimationSettings& s, const dynamics::Plant& plant,
                                                 const KalmanFilter* estimator);

// JSON parameters: disturbance, measure, noise_std, seed, estimator (and, with a filter,
// estimate_disturbance, kalman_q, kalman_qd, kalman_r, kalman_gain "steady-state" | "time-varying").
void addEstimationParameters(const EstimationSettings& s, const PlantShape& shape, Json* p);

}  // namespace app
