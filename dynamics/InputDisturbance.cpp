#include "dynamics/InputDisturbance.h"

#include <cmath>
#include <cstdlib>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "dynamics/CounterGaussian.h"

namespace dynamics {

namespace {

const char* kindName(DisturbanceKind k) {
  switch (k) {
    case DisturbanceKind::kNone: return "none";
    case DisturbanceKind::kConstant: return "const";
    case DisturbanceKind::kStep: return "step";
    case DisturbanceKind::kSine: return "sin";
    case DisturbanceKind::kRandom: return "random";
  }
  return "?";
}

// Throws unless v is a non-empty vector of finite numbers (>= 0 when nonNegative).
void requireParameter(const Eigen::VectorXd& v, Eigen::Index size, const char* kind,
                      const char* what, bool nonNegative = false) {
  std::ostringstream msg;
  if (v.size() < 1 || v.size() != size) {
    msg << kind << " disturbance: " << what << " must have one entry per input channel (" << size
        << " channels), got " << v.size();
    throw std::invalid_argument(msg.str());
  }
  for (Eigen::Index i = 0; i < v.size(); ++i) {
    if (!std::isfinite(v[i]) || (nonNegative && v[i] < 0)) {
      msg << kind << " disturbance: " << what << " of input " << i + 1 << " must be finite"
          << (nonNegative ? " and >= 0" : "") << ", got " << v[i];
      throw std::invalid_argument(msg.str());
    }
  }
}

std::string joined(const Eigen::VectorXd& v) {
  std::ostringstream s;
  s.precision(17);
  for (Eigen::Index i = 0; i < v.size(); ++i) s << (i ? "," : "") << v[i];
  return s.str();
}

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> parts;
  std::string::size_type start = 0;
  for (;;) {
    const auto end = s.find(sep, start);
    parts.push_back(s.substr(start, end - start));
    if (end == std::string::npos) return parts;
    start = end + 1;
  }
}

// A plain decimal number: digits, sign, point and exponent only (no hex, inf, nan, spaces).
bool parseDecimal(const std::string& s, double* out) {
  if (s.empty() || s.find_first_not_of("0123456789+-.eE") != std::string::npos) return false;
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (end != s.c_str() + s.size() || !std::isfinite(v)) return false;
  *out = v;
  return true;
}

}  // namespace

InputDisturbance InputDisturbance::make(DisturbanceKind kind, const Eigen::VectorXd& magnitude,
                                        const Eigen::VectorXd& second, std::uint64_t seed) {
  InputDisturbance d;
  d.kind_ = kind;
  d.magnitude_ = magnitude;
  d.second_ = second;
  d.seed_ = seed;
  return d;
}

InputDisturbance InputDisturbance::constant(const Eigen::VectorXd& value) {
  requireParameter(value, value.size(), "const", "V");
  return make(DisturbanceKind::kConstant, value, Eigen::VectorXd(), 1);
}

InputDisturbance InputDisturbance::step(const Eigen::VectorXd& time, const Eigen::VectorXd& value) {
  requireParameter(value, value.size(), "step", "V");
  requireParameter(time, value.size(), "step", "T (s)");
  return make(DisturbanceKind::kStep, value, time, 1);
}

InputDisturbance InputDisturbance::sine(const Eigen::VectorXd& amplitude,
                                        const Eigen::VectorXd& omega) {
  requireParameter(amplitude, amplitude.size(), "sin", "A");
  requireParameter(omega, amplitude.size(), "sin", "OMEGA (rad/s)");
  return make(DisturbanceKind::kSine, amplitude, omega, 1);
}

InputDisturbance InputDisturbance::random(const Eigen::VectorXd& stddev, std::uint64_t seed) {
  requireParameter(stddev, stddev.size(), "random", "STD", /*nonNegative=*/true);
  return make(DisturbanceKind::kRandom, stddev, Eigen::VectorXd(), seed);
}

bool InputDisturbance::isZero() const {
  return kind_ == DisturbanceKind::kNone || (magnitude_.array() == 0.0).all();
}

double InputDisturbance::heldValue(int i, std::int64_t sample, double t) const {
  switch (kind_) {
    case DisturbanceKind::kConstant: return magnitude_[i];
    case DisturbanceKind::kStep: return t >= second_[i] ? magnitude_[i] : 0.0;
    case DisturbanceKind::kRandom:
      return magnitude_[i] == 0.0
                 ? 0.0
                 : magnitude_[i] * counterGaussian(seed_, kDisturbanceStream, sample, i);
    case DisturbanceKind::kNone:
    case DisturbanceKind::kSine: return 0.0;
  }
  return 0.0;
}

double InputDisturbance::amplitude(int i) const {
  return kind_ == DisturbanceKind::kSine ? magnitude_[i] : 0.0;
}

double InputDisturbance::omega(int i) const {
  return kind_ == DisturbanceKind::kSine ? second_[i] : 0.0;
}

double InputDisturbance::valueAt(int i, std::int64_t sample, double t) const {
  return combine(heldValue(i, sample, t), amplitude(i), omega(i), t);
}

void InputDisturbance::valuesAt(std::int64_t sample, double t, int numInputs,
                                Eigen::VectorXd* d) const {
  if (d->size() != numInputs) d->resize(numInputs);
  for (int i = 0; i < numInputs; ++i) (*d)[i] = i < numChannels() ? valueAt(i, sample, t) : 0.0;
}

double InputDisturbance::nextEdge(double t0, double t1) const {
  double edge = t1;
  if (kind_ != DisturbanceKind::kStep) return edge;
  for (Eigen::Index i = 0; i < second_.size(); ++i) {
    if (second_[i] > t0 && second_[i] < edge) edge = second_[i];
  }
  return edge;
}

std::string InputDisturbance::toString() const {
  std::string s = kindName(kind_);
  switch (kind_) {
    case DisturbanceKind::kNone: break;
    case DisturbanceKind::kConstant:
    case DisturbanceKind::kRandom: s += ":" + joined(magnitude_); break;
    case DisturbanceKind::kStep: s += ":" + joined(second_) + ":" + joined(magnitude_); break;
    case DisturbanceKind::kSine: s += ":" + joined(magnitude_) + ":" + joined(second_); break;
  }
  return s;
}

InputDisturbance parseInputDisturbance(const std::string& spec, int numInputs, std::uint64_t seed,
                                       const std::string& input) {
  std::ostringstream forms;
  forms << "expected none, const:V, step:T:V, sin:A:OMEGA or random:STD, each number one value "
           "for every input or a comma list of "
        << numInputs << " (one per input)";
  const auto fail = [&](const std::string& what) {
    throw std::invalid_argument(input + " '" + spec + "': " + what + "; " + forms.str());
  };
  if (numInputs < 1) fail("the plant has no inputs");

  const std::vector<std::string> fields = split(spec, ':');
  const std::string& kind = fields[0];
  const std::size_t wanted = kind == "none"                      ? 0
                             : kind == "const" || kind == "random" ? 1
                             : kind == "step" || kind == "sin"     ? 2
                                                                   : std::string::npos;
  if (wanted == std::string::npos) fail("unknown kind '" + kind + "'");
  if (fields.size() - 1 != wanted) {
    fail(kind + " takes " + std::to_string(wanted) + " field" + (wanted == 1 ? "" : "s") +
         " after the kind, got " + std::to_string(fields.size() - 1));
  }
  static const char* const kFieldNames[][2] = {{"V", ""}, {"STD", ""}, {"T", "V"}, {"A", "OMEGA"}};
  const int names = kind == "const" ? 0 : kind == "random" ? 1 : kind == "step" ? 2 : 3;

  // Each field: one number broadcast to every input, or one per input.
  std::vector<Eigen::VectorXd> values;
  for (std::size_t f = 1; f < fields.size(); ++f) {
    const std::string name = kFieldNames[names][f - 1];
    const std::vector<std::string> items = split(fields[f], ',');
    if (items.size() != 1 && items.size() != static_cast<std::size_t>(numInputs)) {
      fail(name + " has " + std::to_string(items.size()) + " entries");
    }
    Eigen::VectorXd v(numInputs);
    for (std::size_t j = 0; j < items.size(); ++j) {
      double x = 0.0;
      if (!parseDecimal(items[j], &x)) {
        fail(name + " entry '" + items[j] + "' is not a finite decimal number");
      }
      if (name == "STD" && x < 0) fail("STD entry " + items[j] + " must be >= 0");
      if (items.size() == 1) {
        v.setConstant(x);
      } else {
        v[static_cast<Eigen::Index>(j)] = x;
      }
    }
    values.push_back(v);
  }
  if (kind == "none") return InputDisturbance();
  if (kind == "const") return InputDisturbance::constant(values[0]);
  if (kind == "random") return InputDisturbance::random(values[0], seed);
  if (kind == "step") return InputDisturbance::step(values[0], values[1]);
  return InputDisturbance::sine(values[0], values[1]);
}

}  // namespace dynamics
