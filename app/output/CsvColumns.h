// The CSV columns of a run — every column name lpctl writes or reads, defined here once (the
// writer app/output/Csv.h, the plot reader app/output/Plot.h, the summary and the scenarios'
// extra columns all use these). The header is a public interface (README "CSV columns"):
//
//   t, x1..xn, xd1..xdn, u1..ur, <extra columns of the scenario, in order>,
//   lp_status, lp_iterations, lp_time_us        (LP controllers only)
//
// Extra columns so far: the arm's end effector (ee_x, ee_y, ee_x_ref, ee_y_ref; m), a robot's
// (ee_x, ee_y, ee_z and with a path ee_x_ref, ee_y_ref, ee_z_ref; m), arm-wall's
// wall_y (m), --on-infeasible soft's lp_soft_fallback, issue 11's d1..dr, y1..yp, xhat1..xhatn,
// dhat1..dhatr (below).
// A new column: name it here, produce it with an app::SampleColumns (app/run/SampleColumns.h)
// that the scenario's descriptor (or an option group) hands to the loop.
#pragma once

#include <array>
#include <string>
#include <vector>

namespace app {

class Recorder;

namespace csv {

inline constexpr const char* kTime = "t";               // s
std::string state(int i);      // "x1" for i = 1: measured state x_i(k)
std::string reference(int i);  // "xd1": reference x_d,i(k)
std::string input(int i);      // "u1": input u_i(k)

// The arm's end-effector position from the plant and its reference on the circle, m.
inline constexpr const char* kEndEffectorX = "ee_x";
inline constexpr const char* kEndEffectorY = "ee_y";
inline constexpr const char* kEndEffectorXRef = "ee_x_ref";
inline constexpr const char* kEndEffectorYRef = "ee_y_ref";
inline constexpr std::array<const char*, 4> kEndEffector{kEndEffectorX, kEndEffectorY,
                                                         kEndEffectorXRef, kEndEffectorYRef};

// Robots (issue 19): the tip link's origin in ground (ee_x, ee_y above, ee_z) and, with a
// task-space path, its point on the path (ee_x_ref, ee_y_ref above, ee_z_ref), m.
inline constexpr const char* kEndEffectorZ = "ee_z";
inline constexpr const char* kEndEffectorZRef = "ee_z_ref";

// arm-wall: the wall's height y (m); the end effector must stay at ee_y <= wall_y.
inline constexpr const char* kWallY = "wall_y";

// --on-infeasible soft: 1 at a sample whose input came from the soft-bounded LP (the hard LP had
// no optimum), else 0 (app/control/SoftFallbackController.h).
inline constexpr const char* kLpSoftFallback = "lp_soft_fallback";

// Issue 11 (app/scenarios/EstimationOptions.h), each only when its part is on: the true input
// disturbance over the sample (input units), the measurement y(k), the state estimate x̂(k|k)
// (state units), the disturbance estimate d̂(k|k) (input units).
std::string disturbance(int i);          // "d1"
std::string measurement(int i);          // "y1"
std::string stateEstimate(int i);        // "xhat1"
std::string disturbanceEstimate(int i);  // "dhat1"

// LP controllers: the sample's solve as a word (lp::toString), its iterations, its time (µs).
inline constexpr const char* kLpStatus = "lp_status";
inline constexpr const char* kLpIterations = "lp_iterations";
inline constexpr const char* kLpTimeMicros = "lp_time_us";

// The header of a record's CSV, in order.
std::vector<std::string> columns(const Recorder& record);

}  // namespace csv
}  // namespace app
