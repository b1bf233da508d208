#include "trajectories/TaskPath.h"

#include <cctype>
#include <cmath>
#include <cstdlib>
#include <sstream>
#include <stdexcept>
#include <utility>
#include <vector>

#include "trajectories/TimeSeriesCsv.h"

namespace trajectories {

namespace {

constexpr double kTwoPi = 6.283185307179586476925286766559;
// Below this |x − (x·n) n| (= sin of the angle between x and the plane's normal) the x axis is
// taken as normal to the plane and y is projected instead: the projection of x would then be
// dominated by rounding (relative error ~1e-16 / 1e-6 = 1e-10 at the threshold).
constexpr double kNormalAlongAxis = 1e-6;

[[noreturn]] void fail(const std::string& name, const std::string& what) {
  throw std::invalid_argument(name + ": " + what);
}

std::string number(double v) {
  std::ostringstream s;
  s.precision(17);
  s << v;
  return s.str();
}

// Splits "a,b,c" and reads each field with strtod over the whole field.
std::vector<double> parseNumbers(const std::string& name, const std::string& fields,
                                 const std::string& expected) {
  std::vector<double> values;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = fields.find(',', start);
    const std::string field =
        fields.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    char* end = nullptr;
    const double v = field.empty() ? 0.0 : std::strtod(field.c_str(), &end);
    if (field.empty() || end != field.c_str() + field.size()) {
      fail(name, "field " + std::to_string(values.size() + 1) + " \"" + field +
                     "\" is not a number, expected " + expected);
    }
    if (!std::isfinite(v)) {
      fail(name, "field " + std::to_string(values.size() + 1) + " \"" + field +
                     "\" is not finite, expected " + expected);
    }
    values.push_back(v);
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return values;
}

bool endsWithCsv(const std::string& s) {
  if (s.size() < 4) return false;
  std::string tail = s.substr(s.size() - 4);
  for (char& c : tail) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return tail == ".csv";
}

}  // namespace

std::unique_ptr<TaskPath> parseTaskPath(const std::string& spec) {
  const std::string name = "--path " + spec;
  if (endsWithCsv(spec)) return std::make_unique<SampledPath>(SampledPath::fromFile(spec));
  const std::size_t colon = spec.find(':');
  const std::string kind = spec.substr(0, colon);
  const std::string rest = colon == std::string::npos ? "" : spec.substr(colon + 1);
  if (kind == "circle" && colon != std::string::npos) {
    const std::string expected = "circle:CX,CY,CZ,R[,NX,NY,NZ[,PERIOD]] (m, m, m, m, normal, s)";
    const std::vector<double> v = parseNumbers(name, rest, expected);
    if (v.size() != 4 && v.size() != 7 && v.size() != 8) {
      fail(name, std::to_string(v.size()) + " numbers, expected 4, 7 or 8: " + expected);
    }
    const Eigen::Vector3d normal = v.size() >= 7 ? Eigen::Vector3d(v[4], v[5], v[6])
                                                 : Eigen::Vector3d(0.0, 0.0, 1.0);
    const double period = v.size() == 8 ? v[7] : kTwoPi;
    return std::make_unique<CirclePath>(Eigen::Vector3d(v[0], v[1], v[2]), v[3], normal, period,
                                        name);
  }
  if (kind == "line" && colon != std::string::npos) {
    const std::string expected = "line:X0,Y0,Z0,X1,Y1,Z1,T (m ×6, s)";
    const std::vector<double> v = parseNumbers(name, rest, expected);
    if (v.size() != 7) fail(name, std::to_string(v.size()) + " numbers, expected 7: " + expected);
    return std::make_unique<LinePath>(Eigen::Vector3d(v[0], v[1], v[2]),
                                      Eigen::Vector3d(v[3], v[4], v[5]), v[6], name);
  }
  fail(name, "unknown path, expected circle:CX,CY,CZ,R[,NX,NY,NZ[,PERIOD]], "
             "line:X0,Y0,Z0,X1,Y1,Z1,T or a FILE.csv with the header t,x,y,z");
}

CirclePath::CirclePath(const Eigen::Vector3d& center, double radius, const Eigen::Vector3d& normal,
                       double period, const std::string& name)
    : center_(center), radius_(radius), period_(period), name_(name) {
  if (!center.allFinite() || !normal.allFinite()) fail(name, "centre and normal must be finite");
  if (!(std::isfinite(radius) && radius > 0.0)) {
    fail(name, "radius must be > 0 m, got " + number(radius));
  }
  if (!(std::isfinite(period) && period > 0.0)) {
    fail(name, "period must be > 0 s, got " + number(period));
  }
  const double nn = normal.norm();
  if (!(nn > 0.0) || !std::isfinite(nn)) fail(name, "the normal must not be zero");
  normal_ = normal / nn;
  e_ = Eigen::Vector3d::UnitX() - normal_.x() * normal_;
  if (e_.norm() < kNormalAlongAxis) e_ = Eigen::Vector3d::UnitY() - normal_.y() * normal_;
  e_.normalize();
  f_ = normal_.cross(e_);
  omega_ = kTwoPi / period;
}

void CirclePath::evaluate(double t, Eigen::Vector3d* p, Eigen::Vector3d* v,
                          Eigen::Vector3d* a) const {
  const double psi = omega_ * t, c = std::cos(psi), s = std::sin(psi);
  if (p) *p = center_ + radius_ * (c * e_ + s * f_);
  if (v) *v = radius_ * omega_ * (-s * e_ + c * f_);
  if (a) *a = -radius_ * omega_ * omega_ * (c * e_ + s * f_);
}

LinePath::LinePath(const Eigen::Vector3d& from, const Eigen::Vector3d& to, double duration,
                   const std::string& name)
    : from_(from), delta_(to - from), duration_(duration), name_(name) {
  if (!from.allFinite() || !to.allFinite() || !delta_.allFinite()) {
    fail(name, "the end points must be finite");
  }
  if (!(std::isfinite(duration) && duration > 0.0)) {
    fail(name, "duration T must be > 0 s, got " + number(duration));
  }
}

void LinePath::evaluate(double t, Eigen::Vector3d* p, Eigen::Vector3d* v,
                        Eigen::Vector3d* a) const {
  // Held at the ends (τ clamped): s(0) = 0, s(1) = 1, s' = s'' = 0 at both.
  const double tau = std::min(std::max(t / duration_, 0.0), 1.0);
  const bool moving = t > 0.0 && t < duration_;
  const double t2 = tau * tau, t3 = t2 * tau;
  const double s = t3 * (10.0 + tau * (-15.0 + 6.0 * tau));
  const double ds = moving ? 30.0 * t2 * (1.0 - tau) * (1.0 - tau) : 0.0;
  const double dds = moving ? 60.0 * tau * (1.0 - tau) * (1.0 - 2.0 * tau) : 0.0;
  if (p) *p = from_ + s * delta_;  // s = 1 exactly for τ = 1
  if (v) *v = (ds / duration_) * delta_;
  if (a) *a = (dds / (duration_ * duration_)) * delta_;
}

SampledPath SampledPath::fromFile(const std::string& path) {
  const std::vector<std::vector<std::string>> header{{"t", "x", "y", "z"}};
  const TimeSeriesTable table = readTimeSeriesCsv(path, header);
  const int N = static_cast<int>(table.times.size());
  std::optional<CubicSpline> spline;
  if (N >= 2) spline.emplace(table.times, table.values);
  return SampledPath(path, table.times.front(), table.times.back(),
                     table.values.row(0).transpose(), table.values.row(N - 1).transpose(),
                     std::move(spline));
}

SampledPath SampledPath::fromStream(std::istream& in, const std::string& sourceName) {
  const TimeSeriesTable table = parseTimeSeriesCsv(in, sourceName, {{"t", "x", "y", "z"}});
  const int N = static_cast<int>(table.times.size());
  std::optional<CubicSpline> spline;
  if (N >= 2) spline.emplace(table.times, table.values);
  return SampledPath(sourceName, table.times.front(), table.times.back(),
                     table.values.row(0).transpose(), table.values.row(N - 1).transpose(),
                     std::move(spline));
}

SampledPath::SampledPath(std::string name, double t0, double t1, Eigen::Vector3d first,
                         Eigen::Vector3d last, std::optional<CubicSpline> spline)
    : name_(std::move(name)),
      t0_(t0),
      t1_(t1),
      first_(std::move(first)),
      last_(std::move(last)),
      spline_(std::move(spline)) {}

void SampledPath::evaluate(double t, Eigen::Vector3d* p, Eigen::Vector3d* v,
                           Eigen::Vector3d* a) const {
  if (!spline_ || t < t0_ || t > t1_) {
    if (p) *p = t < t0_ || !spline_ ? first_ : last_;
    if (v) v->setZero();
    if (a) a->setZero();
    return;
  }
  // Eigen::Ref binds the fixed-size outputs without copies or allocation.
  if (p) spline_->evaluate(t, 0, *p);
  if (v) spline_->evaluate(t, 1, *v);
  if (a) spline_->evaluate(t, 2, *a);
}

}  // namespace trajectories
