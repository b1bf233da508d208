#include "app/output/Csv.h"

#include <charconv>
#include <ostream>
#include <stdexcept>
#include <string>

#include "app/output/CsvColumns.h"

namespace app {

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

// Appends ",v" for each row of column k of m.
void appendColumn(std::string* out, const Eigen::MatrixXd& m, int k) {
  for (Eigen::Index i = 0; i < m.rows(); ++i) {
    *out += ',';
    appendNumber(out, m(i, k));
  }
}

}  // namespace

void writeCsv(std::ostream& out, const Recorder& rec) {
  std::string buf;
  const std::vector<std::string> cols = csv::columns(rec);
  for (std::size_t i = 0; i < cols.size(); ++i) {
    if (i) buf += ',';
    buf += cols[i];
  }
  buf += '\n';
  constexpr std::size_t kFlushBytes = 1 << 20;
  for (int k = 0; k < rec.numSamples(); ++k) {
    appendNumber(&buf, rec.time()[k]);
    appendColumn(&buf, rec.state(), k);
    appendColumn(&buf, rec.reference(), k);
    appendColumn(&buf, rec.input(), k);
    appendColumn(&buf, rec.extras(), k);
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

}  // namespace app
