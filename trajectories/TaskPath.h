// trajectories::TaskPath — a path p(t) of a robot's tip in task space (m, ground frame) with its
// velocity ṗ(t) (m/s) and acceleration p̈(t) (m/s²), defined for every t (s), and the parser of
// `lpctl robot --path SPEC`:
//
//   circle:CX,CY,CZ,R[,NX,NY,NZ[,PERIOD]]
//       Centre C (m), radius R > 0 (m), plane normal N (default 0,0,1; normalised; must not be
//       zero), PERIOD > 0 s per turn (default 2π). Constant speed, counter-clockwise about N
//       (right-handed), starting at C + R·e, e the ground x axis projected onto the circle's plane
//       and normalised — or the y axis projected when x is (within 1e-6 rad) normal to the plane:
//         p(t) = C + R (cos ψ e + sin ψ f),  f = N × e,  ψ = 2π t / PERIOD.
//       Defined for all t (t < 0 runs the circle backwards in time).
//   line:X0,Y0,Z0,X1,Y1,Z1,T
//       From P0 to P1 (m), rest to rest in T > 0 s with the quintic time law
//       s(τ) = 10τ³ − 15τ⁴ + 6τ⁵, τ = t/T (zero velocity and acceleration at both ends):
//       p = P0 + (P1 − P0) s(τ). P0 held at rest before t = 0, P1 after t = T. P0 = P1 is allowed
//       (a point held).
//   FILE.csv (any spec ending in ".csv"; a file name that contains ':' is fine)
//       Header t,x,y,z, rows at strictly increasing times (TimeSeriesCsv.h). The C² not-a-knot
//       cubic spline through the points (CubicSpline.h); before the first row the first point
//       held at rest, after the last row the last point held at rest (ṗ jumps there unless the
//       file starts and ends at rest). One row: that point held.
// Numbers in a spec are read by std::strtod on exactly each comma-separated field and must be
// finite. Errors throw std::invalid_argument "--path SPEC: what was wrong, expected …" (file
// errors "FILE:LINE: …").
#pragma once

#include <memory>
#include <optional>
#include <string>

#include <Eigen/Dense>

#include "trajectories/CubicSpline.h"

namespace trajectories {

class TaskPath {
 public:
  virtual ~TaskPath() = default;
  // p(t), ṗ(t), p̈(t); any pointer may be null. Never allocates.
  virtual void evaluate(double t, Eigen::Vector3d* p, Eigen::Vector3d* v = nullptr,
                        Eigen::Vector3d* a = nullptr) const = 0;
  Eigen::Vector3d position(double t) const {
    Eigen::Vector3d p;
    evaluate(t, &p);
    return p;
  }
  // The spec it was parsed from (for messages and the JSON).
  virtual std::string describe() const = 0;
};

// Parses a --path SPEC (see above).
std::unique_ptr<TaskPath> parseTaskPath(const std::string& spec);

class CirclePath : public TaskPath {
 public:
  // Throws std::invalid_argument (naming `name`, e.g. the spec) for R ≤ 0, PERIOD ≤ 0, a zero
  // normal, or non-finite numbers.
  CirclePath(const Eigen::Vector3d& center, double radius, const Eigen::Vector3d& normal,
             double period, const std::string& name = "circle");
  void evaluate(double t, Eigen::Vector3d* p, Eigen::Vector3d* v,
                Eigen::Vector3d* a) const override;
  std::string describe() const override { return name_; }

  const Eigen::Vector3d& center() const { return center_; }
  double radius() const { return radius_; }
  const Eigen::Vector3d& normal() const { return normal_; }  // unit
  const Eigen::Vector3d& startDirection() const { return e_; }  // unit e: p(0) = C + R e
  double period() const { return period_; }

 private:
  Eigen::Vector3d center_, normal_, e_, f_;
  double radius_, period_, omega_;
  std::string name_;
};

class LinePath : public TaskPath {
 public:
  // duration T > 0 s; finite points. Throws std::invalid_argument naming `name` otherwise.
  LinePath(const Eigen::Vector3d& from, const Eigen::Vector3d& to, double duration,
           const std::string& name = "line");
  void evaluate(double t, Eigen::Vector3d* p, Eigen::Vector3d* v,
                Eigen::Vector3d* a) const override;
  std::string describe() const override { return name_; }

 private:
  Eigen::Vector3d from_, delta_;
  double duration_;
  std::string name_;
};

class SampledPath : public TaskPath {
 public:
  // Reads FILE (header t,x,y,z).
  static SampledPath fromFile(const std::string& path);
  static SampledPath fromStream(std::istream& in, const std::string& sourceName);
  void evaluate(double t, Eigen::Vector3d* p, Eigen::Vector3d* v,
                Eigen::Vector3d* a) const override;
  std::string describe() const override { return name_; }
  double startTime() const { return t0_; }
  double endTime() const { return t1_; }

 private:
  SampledPath(std::string name, double t0, double t1, Eigen::Vector3d first, Eigen::Vector3d last,
              std::optional<CubicSpline> spline);
  std::string name_;
  double t0_, t1_;
  Eigen::Vector3d first_, last_;
  std::optional<CubicSpline> spline_;  // absent for one row
};

}  // namespace trajectories
