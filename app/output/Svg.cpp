#include "app/output/Svg.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <ostream>
#include <stdexcept>

namespace app {

namespace {

constexpr double kMarginLeft = 90.0, kMarginRight = 20.0, kMarginTop = 34.0, kMarginBottom = 44.0;
constexpr double kFigureTitleHeight = 30.0, kTitleLineHeight = 18.0;

}  // namespace

std::string escapeXml(const std::string& s) {
  std::string r;
  for (char c : s) {
    switch (c) {
      case '&': r += "&amp;"; break;
      case '<': r += "&lt;"; break;
      case '>': r += "&gt;"; break;
      case '"': r += "&quot;"; break;
      default: r += c;
    }
  }
  return r;
}

namespace {

std::string tickLabel(double v, double step) {
  if (std::fabs(v) < 1e-9 * std::fabs(step)) v = 0.0;
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", v);
  return buf;
}

struct Range {
  double lo = std::numeric_limits<double>::infinity();
  double hi = -std::numeric_limits<double>::infinity();
  void add(double v) {
    if (!std::isfinite(v)) return;
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  bool valid() const { return lo <= hi; }
};

// The largest axis end drawn. Spans, padding and pixel offsets are differences of two ends
// (hi − lo, 0.05·span, v − lo): with ends beyond ±1e300 they overflowed to inf and the SVG got
// "-nan" coordinates (`lpctl plot` of a CSV with x1 = 1e308 and xd1 = -1e308, both finite and
// accepted). Values beyond it are drawn on the panel's edge.
constexpr double kMaxAxisEnd = 1e300;

// Clamps a range's ends to ±kMaxAxisEnd, then widens a degenerate range so that ticks and scales
// are defined.
void widen(Range* r) {
  if (r->valid()) {
    r->lo = std::min(std::max(r->lo, -kMaxAxisEnd), kMaxAxisEnd);
    r->hi = std::min(std::max(r->hi, -kMaxAxisEnd), kMaxAxisEnd);
  }
  if (!r->valid()) {
    r->lo = 0.0;
    r->hi = 1.0;
  } else if (r->hi - r->lo <= 1e-300 || r->hi - r->lo <= 1e-12 * std::max(std::fabs(r->lo), std::fabs(r->hi))) {
    const double pad = r->lo == 0.0 ? 1.0 : 0.05 * std::fabs(r->lo);
    r->lo -= pad;
    r->hi += pad;
  }
}

// Keeps at most two points (min and max of y, in their order) per pixel column when x is sorted
// and the series is long; otherwise every point.
void thin(const SvgSeries& s, double x0, double xScale, std::vector<std::pair<double, double>>* out) {
  out->clear();
  const std::size_t n = s.x.size();
  const bool sorted = std::is_sorted(s.x.begin(), s.x.end());
  if (!sorted || n < 4000) {
    for (std::size_t i = 0; i < n; ++i) out->emplace_back(s.x[i], s.y[i]);
    return;
  }
  std::size_t i = 0;
  while (i < n) {
    const long column = std::lround((s.x[i] - x0) * xScale);
    std::size_t j = i, iMin = i, iMax = i;
    while (j < n && std::lround((s.x[j] - x0) * xScale) == column) {
      if (std::isfinite(s.y[j])) {
        if (!std::isfinite(s.y[iMin]) || s.y[j] < s.y[iMin]) iMin = j;
        if (!std::isfinite(s.y[iMax]) || s.y[j] > s.y[iMax]) iMax = j;
      }
      ++j;
    }
    const std::size_t a = std::min(iMin, iMax), b = std::max(iMin, iMax);
    out->emplace_back(s.x[a], s.y[a]);
    if (b != a) out->emplace_back(s.x[b], s.y[b]);
    i = j;
  }
}

// Five-stop blue-green-yellow scale (viridis-like) at t in [0, 1].
std::string heatColor(double t) {
  static const double stops[5][3] = {{68, 1, 84}, {59, 82, 139}, {33, 145, 140}, {94, 201, 98}, {253, 231, 37}};
  t = std::min(1.0, std::max(0.0, t)) * 4.0;
  const int i = std::min(3, static_cast<int>(t));
  const double f = t - i;
  char buf[16];
  std::snprintf(buf, sizeof buf, "#%02x%02x%02x",
                static_cast<int>(std::lround(stops[i][0] + f * (stops[i + 1][0] - stops[i][0]))),
                static_cast<int>(std::lround(stops[i][1] + f * (stops[i + 1][1] - stops[i][1]))),
                static_cast<int>(std::lround(stops[i][2] + f * (stops[i + 1][2] - stops[i][2]))));
  return buf;
}

void writeHeatMap(std::ostream& o, const SvgPanel& p, double top, double width) {
  const SvgHeatMap& m = p.heatMap;
  const std::size_t nx = m.xLabels.size(), ny = m.yLabels.size();
  if (nx == 0 || ny == 0 || m.values.size() != nx * ny)
    throw std::invalid_argument("SVG heat map '" + p.title + "' has " + std::to_string(m.values.size()) +
                                " values for " + std::to_string(nx) + " x " + std::to_string(ny) + " cells");
  const auto scaled = [&](double v) {
    if (m.logScale) return v > 0.0 ? std::log10(v) : std::numeric_limits<double>::quiet_NaN();
    return v;
  };
  Range r;
  for (double v : m.values) r.add(scaled(v));
  widen(&r);
  const double barWidth = 90.0;
  const double left = kMarginLeft, right = width - kMarginRight - barWidth;
  const double plotTop = top + kMarginTop, plotBottom = top + p.height - kMarginBottom;
  const double cw = (right - left) / nx, ch = (plotBottom - plotTop) / ny;
  char buf[240];
  o << "<g>\n";
  std::snprintf(buf, sizeof buf, "<text x=\"%.1f\" y=\"%.1f\" font-size=\"14\" font-weight=\"bold\">",
                left, top + 20.0);
  o << buf << escapeXml(p.title) << "</text>\n";
  for (std::size_t iy = 0; iy < ny; ++iy)
    for (std::size_t ix = 0; ix < nx; ++ix) {
      const double v = scaled(m.values[iy * nx + ix]);
      const std::string color = std::isfinite(v) ? heatColor((v - r.lo) / (r.hi - r.lo)) : "#bbbbbb";
      // Row 0 at the bottom, like a y axis.
      std::snprintf(buf, sizeof buf,
                    "<rect x=\"%.2f\" y=\"%.2f\" width=\"%.2f\" height=\"%.2f\" fill=\"%s\"><title>%g</title></rect>\n",
                    left + ix * cw, plotBottom - (iy + 1) * ch, cw, ch, color.c_str(), m.values[iy * nx + ix]);
      o << buf;
    }
  const std::size_t xEvery = std::max<std::size_t>(1, nx / 12), yEvery = std::max<std::size_t>(1, ny / 12);
  for (std::size_t ix = 0; ix < nx; ix += xEvery) {
    std::snprintf(buf, sizeof buf, "<text x=\"%.1f\" y=\"%.1f\" font-size=\"11\" text-anchor=\"middle\">",
                  left + (ix + 0.5) * cw, plotBottom + 15.0);
    o << buf << escapeXml(m.xLabels[ix]) << "</text>\n";
  }
  for (std::size_t iy = 0; iy < ny; iy += yEvery) {
    std::snprintf(buf, sizeof buf, "<text x=\"%.1f\" y=\"%.1f\" font-size=\"11\" text-anchor=\"end\">",
                  left - 5.0, plotBottom - (iy + 0.5) * ch + 4.0);
    o << buf << escapeXml(m.yLabels[iy]) << "</text>\n";
  }
  std::snprintf(buf, sizeof buf, "<text x=\"%.1f\" y=\"%.1f\" font-size=\"12\" text-anchor=\"middle\">",
                (left + right) / 2, plotBottom + 33.0);
  o << buf << escapeXml(p.xLabel) << "</text>\n";
  std::snprintf(buf, sizeof buf,
                "<text transform=\"translate(%.1f,%.1f) rotate(-90)\" font-size=\"12\" text-anchor=\"middle\">",
                18.0, (plotTop + plotBottom) / 2);
  o << buf << escapeXml(p.yLabel) << "</text>\n";
  // Colour bar: 20 steps from low (bottom) to high (top), labelled at both ends.
  const double bx = right + 20.0, bw = 16.0, bh = plotBottom - plotTop;
  for (int k = 0; k < 20; ++k) {
    std::snprintf(buf, sizeof buf, "<rect x=\"%.1f\" y=\"%.2f\" width=\"%.1f\" height=\"%.2f\" fill=\"%s\"/>\n",
                  bx, plotBottom - (k + 1) * bh / 20, bw, bh / 20 + 0.5, heatColor((k + 0.5) / 20).c_str());
    o << buf;
  }
  const auto endLabel = [&](double v) {
    char t[32];
    std::snprintf(t, sizeof t, "%.3g", m.logScale ? std::pow(10.0, v) : v);
    return std::string(t);
  };
  std::snprintf(buf, sizeof buf, "<text x=\"%.1f\" y=\"%.1f\" font-size=\"11\">", bx + bw + 3, plotTop + 10);
  o << buf << endLabel(r.hi) << "</text>\n";
  std::snprintf(buf, sizeof buf, "<text x=\"%.1f\" y=\"%.1f\" font-size=\"11\">", bx + bw + 3, plotBottom);
  o << buf << endLabel(r.lo) << "</text>\n";
  std::snprintf(buf, sizeof buf,
                "<text transform=\"translate(%.1f,%.1f) rotate(-90)\" font-size=\"11\" text-anchor=\"middle\">",
                bx + bw + 45, (plotTop + plotBottom) / 2);
  o << buf << escapeXml(m.valueLabel + (m.logScale ? " (log scale)" : "")) << "</text>\n";
  o << "</g>\n";
}

// A log axis' grid: tick(k, label) at each decade k (log10 units) and minor(v) at 2..9 x 10^k.
template <class Tick, class Minor>
void decadeGrid(const std::vector<int>& decades, const Tick& tick, const Minor& minor) {
  for (std::size_t d = 0; d < decades.size(); ++d) {
    tick(decades[d], decadeLabel(decades[d]));
    if (d + 1 == decades.size()) break;
    for (int m = 2; m <= 9; ++m) minor(decades[d] + std::log10(static_cast<double>(m)));
  }
}

void writePanel(std::ostream& o, const SvgPanel& p, double top, double width) {
  if (!p.heatMap.values.empty()) {
    writeHeatMap(o, p, top, width);
    return;
  }
  for (const auto& s : p.series)
    if (s.x.size() != s.y.size())
      throw std::invalid_argument("SVG series '" + s.label + "' has " + std::to_string(s.x.size()) +
                                  " x values but " + std::to_string(s.y.size()) + " y values");
  // A log axis is drawn as a linear one in log10(y): the series are transformed (y <= 0 becomes
  // NaN, which breaks the polyline) and the range is snapped to whole decades.
  // logX likewise for x.
  const auto log10OrNaN = [](double v) { return v > 0.0 ? std::log10(v) : std::numeric_limits<double>::quiet_NaN(); };
  std::vector<SvgSeries> logSeries;
  if (p.logY || p.logX) {
    logSeries = p.series;
    for (auto& s : logSeries) {
      if (p.logY)
        for (double& y : s.y) y = log10OrNaN(y);
      if (p.logX)
        for (double& x : s.x) x = log10OrNaN(x);
    }
  }
  const std::vector<SvgSeries>& series = p.logY || p.logX ? logSeries : p.series;
  Range rx, ry;
  for (const auto& s : series)
    for (std::size_t i = 0; i < s.x.size(); ++i)
      if (std::isfinite(s.x[i]) && std::isfinite(s.y[i])) {
        rx.add(s.x[i]);
        ry.add(s.y[i]);
      }
  std::vector<int> xDecades;
  if (p.logX) {
    xDecades = rx.valid() ? decadeExponents(std::pow(10.0, rx.lo), std::pow(10.0, rx.hi)) : decadeExponents(1.0, 10.0);
    rx.lo = xDecades.front();
    rx.hi = xDecades.back();
  }
  widen(&rx);
  // Bound lines near the data widen the y range to show themselves (Svg.h, SvgLevel).
  std::vector<const SvgLevel*> shownLevels;
  if (!p.logY) {
    const Range data = ry;
    const double span = data.valid() ? std::max(data.hi - data.lo, 1e-12 * std::fabs(data.hi)) : 0.0;
    for (const SvgLevel& l : p.levels) {
      if (!std::isfinite(l.value)) continue;
      if (data.valid() && (l.value < data.lo - span || l.value > data.hi + span)) continue;
      shownLevels.push_back(&l);
      ry.add(l.value);
    }
  }
  std::vector<int> decades;
  if (p.logY) {
    decades = ry.valid() ? decadeExponents(std::pow(10.0, ry.lo), std::pow(10.0, ry.hi))
                         : decadeExponents(1.0, 10.0);
    ry.lo = decades.front();
    ry.hi = decades.back();
  } else {
    widen(&ry);
  }
  const double left = kMarginLeft, right = width - kMarginRight;
  const double plotTop = top + kMarginTop, plotBottom = top + p.height - kMarginBottom;
  double w = right - left, h = plotBottom - plotTop;
  if (p.equalAspect) {
    const double padX = 0.05 * (rx.hi - rx.lo), padY = 0.05 * (ry.hi - ry.lo);
    rx.lo -= padX;
    rx.hi += padX;
    ry.lo -= padY;
    ry.hi += padY;
    // Same metres per pixel on both axes: grow the range that would be drawn at a larger scale.
    const double sx = w / (rx.hi - rx.lo), sy = h / (ry.hi - ry.lo);
    if (sx > sy) {
      const double extra = (w / sy - (rx.hi - rx.lo)) / 2;
      rx.lo -= extra;
      rx.hi += extra;
    } else {
      const double extra = (h / sx - (ry.hi - ry.lo)) / 2;
      ry.lo -= extra;
      ry.hi += extra;
    }
  } else if (!p.logY) {  // a log axis ends at whole decades
    const double pad = 0.04 * (ry.hi - ry.lo);
    ry.lo -= pad;
    ry.hi += pad;
  }
  const double xScale = w / (rx.hi - rx.lo), yScale = h / (ry.hi - ry.lo);
  // The ranges hold every finite value but those beyond ±kMaxAxisEnd (widen), which end on the
  // panel's edge instead of crossing the figure.
  auto X = [&](double v) { return left + (std::min(std::max(v, rx.lo), rx.hi) - rx.lo) * xScale; };
  auto Y = [&](double v) { return plotBottom - (std::min(std::max(v, ry.lo), ry.hi) - ry.lo) * yScale; };
  char buf[160];

  o << "<g>\n";
  std::snprintf(buf, sizeof buf, "<text x=\"%.1f\" y=\"%.1f\" font-size=\"14\" font-weight=\"bold\">",
                left, top + 20.0);
  o << buf << escapeXml(p.title) << "</text>\n";
  std::snprintf(buf, sizeof buf,
                "<rect x=\"%.1f\" y=\"%.1f\" width=\"%.1f\" height=\"%.1f\" fill=\"none\" stroke=\"#444\"/>\n",
                left, plotTop, w, h);
  o << buf;
  const std::vector<double> xt = niceTicks(rx.lo, rx.hi, 8), yt = niceTicks(ry.lo, ry.hi, 5);
  const double xStep = xt.size() > 1 ? xt[1] - xt[0] : 1.0, yStep = yt.size() > 1 ? yt[1] - yt[0] : 1.0;
  auto xTick = [&](double v, const std::string& label) {
    std::snprintf(buf, sizeof buf,
                  "<line x1=\"%.1f\" y1=\"%.1f\" x2=\"%.1f\" y2=\"%.1f\" stroke=\"#ddd\"/>"
                  "<text x=\"%.1f\" y=\"%.1f\" font-size=\"11\" text-anchor=\"middle\">",
                  X(v), plotTop, X(v), plotBottom, X(v), plotBottom + 15.0);
    o << buf << label << "</text>\n";
  };
  auto minorLine = [&](double x1, double y1, double x2, double y2) {
    std::snprintf(buf, sizeof buf, "<line x1=\"%.1f\" y1=\"%.1f\" x2=\"%.1f\" y2=\"%.1f\" stroke=\"#f0f0f0\"/>\n",
                  x1, y1, x2, y2);
    o << buf;
  };
  if (p.logX) {
    decadeGrid(xDecades, xTick, [&](double v) { minorLine(X(v), plotTop, X(v), plotBottom); });
  } else {
    for (double v : xt) {
      if (v < rx.lo || v > rx.hi) continue;
      xTick(v, tickLabel(v, xStep));
    }
  }
  auto yTick = [&](double v, const std::string& label) {
    std::snprintf(buf, sizeof buf,
                  "<line x1=\"%.1f\" y1=\"%.1f\" x2=\"%.1f\" y2=\"%.1f\" stroke=\"#ddd\"/>"
                  "<text x=\"%.1f\" y=\"%.1f\" font-size=\"11\" text-anchor=\"end\">",
                  left, Y(v), right, Y(v), left - 5.0, Y(v) + 4.0);
    o << buf << label << "</text>\n";
  };
  if (p.logY) {
    decadeGrid(decades, yTick, [&](double v) { minorLine(left, Y(v), right, Y(v)); });
  } else {
    for (double v : yt) {
      if (v < ry.lo || v > ry.hi) continue;
      yTick(v, tickLabel(v, yStep));
    }
  }
  std::snprintf(buf, sizeof buf, "<text x=\"%.1f\" y=\"%.1f\" font-size=\"12\" text-anchor=\"middle\">",
                left + w / 2, plotBottom + 33.0);
  o << buf << escapeXml(p.xLabel) << "</text>\n";
  std::snprintf(buf, sizeof buf,
                "<text transform=\"translate(%.1f,%.1f) rotate(-90)\" font-size=\"12\" text-anchor=\"middle\">",
                18.0, plotTop + h / 2);
  o << buf << escapeXml(p.yLabel) << "</text>\n";

  std::vector<std::pair<double, double>> pts;
  for (const auto& s : series) {
    thin(s, rx.lo, xScale, &pts);
    bool open = false;
    for (const auto& [x, y] : pts) {
      if (!std::isfinite(x) || !std::isfinite(y)) {
        if (open) o << "\"/>\n";
        open = false;
        continue;
      }
      if (!open) {
        o << "<polyline fill=\"none\" stroke=\"" << s.color << "\" stroke-width=\"1.3\""
          << (s.dashed ? " stroke-dasharray=\"6,4\"" : "") << " points=\"";
        open = true;
      }
      std::snprintf(buf, sizeof buf, "%.2f,%.2f ", X(x), Y(y));
      o << buf;
    }
    if (open) o << "\"/>\n";
  }
  for (const SvgLevel* l : shownLevels) {
    std::snprintf(buf, sizeof buf,
                  "<line x1=\"%.1f\" y1=\"%.2f\" x2=\"%.1f\" y2=\"%.2f\" stroke=\"%s\" stroke-width=\"1\""
                  " stroke-dasharray=\"2,3\"/>\n",
                  left, Y(l->value), right, Y(l->value), l->color.c_str());
    o << buf;
  }
  // Legend, top right inside the plot area, as wide as its longest label (~6.2 px a character).
  std::size_t longest = 0;
  for (const SvgLevel& l : p.levels) longest = std::max(longest, l.label.size() + 15);
  for (const auto& s : p.series) longest = std::max(longest, s.label.size());
  const double legendLeft = right - std::max(150.0, std::min(w * 0.6, 35.0 + 6.2 * longest));
  double ly = plotTop + 14.0;
  for (const SvgLevel& l : p.levels) {
    if (!std::isfinite(l.value) || l.label.empty()) continue;  // unlabelled: the line only
    const bool shown = std::find(shownLevels.begin(), shownLevels.end(), &l) != shownLevels.end();
    std::snprintf(buf, sizeof buf,
                  "<line x1=\"%.1f\" y1=\"%.1f\" x2=\"%.1f\" y2=\"%.1f\" stroke=\"%s\" stroke-width=\"1\""
                  " stroke-dasharray=\"2,3\"/><text x=\"%.1f\" y=\"%.1f\" font-size=\"11\">",
                  legendLeft, ly - 4.0, legendLeft + 25.0, ly - 4.0, l.color.c_str(), legendLeft + 30.0, ly);
    o << buf << escapeXml(l.label + (shown ? "" : " (off the axis)")) << "</text>\n";
    ly += 15.0;
  }
  for (const auto& s : p.series) {
    std::snprintf(buf, sizeof buf,
                  "<line x1=\"%.1f\" y1=\"%.1f\" x2=\"%.1f\" y2=\"%.1f\" stroke=\"%s\" stroke-width=\"2\"%s/>"
                  "<text x=\"%.1f\" y=\"%.1f\" font-size=\"11\">",
                  legendLeft, ly - 4.0, legendLeft + 25.0, ly - 4.0, s.color.c_str(),
                  s.dashed ? " stroke-dasharray=\"6,4\"" : "", legendLeft + 30.0, ly);
    o << buf << escapeXml(s.label) << "</text>\n";
    ly += 15.0;
  }
  o << "</g>\n";
}

}  // namespace

SvgPanel linePanel(const std::string& title, const std::string& xLabel, const std::string& yLabel) {
  SvgPanel p;
  p.title = title;
  p.xLabel = xLabel;
  p.yLabel = yLabel;
  return p;
}

std::vector<double> niceTicks(double lo, double hi, int target) {
  std::vector<double> ticks;
  if (!std::isfinite(lo) || !std::isfinite(hi) || target < 1) return ticks;
  if (lo > hi) std::swap(lo, hi);
  if (hi - lo <= 0.0) {
    const double pad = lo == 0.0 ? 1.0 : 0.05 * std::fabs(lo);
    lo -= pad;
    hi += pad;
  }
  const double raw = (hi - lo) / target;
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  const double f = raw / mag;
  const double step = (f <= 1.0 ? 1.0 : f <= 2.0 ? 2.0 : f <= 5.0 ? 5.0 : 10.0) * mag;
  const double first = std::ceil(lo / step - 1e-9);
  for (double k = first; k * step <= hi + 1e-9 * step && ticks.size() < 100; k += 1.0)
    ticks.push_back(k * step);
  return ticks;
}

std::vector<int> decadeExponents(double lo, double hi) {
  std::vector<int> k;
  if (!std::isfinite(lo) || !std::isfinite(hi) || !(lo > 0.0) || !(hi > 0.0)) return k;
  if (lo > hi) std::swap(lo, hi);
  // The small slack keeps an exact decade (log10(1000) may come out as 2.9999999999999996) from
  // adding an empty decade.
  const int first = static_cast<int>(std::floor(std::log10(lo) + 1e-12));
  int last = static_cast<int>(std::ceil(std::log10(hi) - 1e-12));
  if (last <= first) last = first + 1;
  for (int e = first; e <= last; ++e) k.push_back(e);
  return k;
}

std::string decadeLabel(int k) {
  char buf[32];
  if (k >= 0 && k <= 5) std::snprintf(buf, sizeof buf, "%.0f", std::pow(10.0, k));
  else if (k < 0 && k >= -3) std::snprintf(buf, sizeof buf, "%.*f", -k, std::pow(10.0, k));
  else std::snprintf(buf, sizeof buf, "1e%d", k);
  return buf;
}

void writeSvg(std::ostream& out, const std::string& title, const std::vector<SvgPanel>& panels,
              double width) {
  std::vector<std::string> titleLines;
  for (std::size_t start = 0;;) {
    const std::size_t nl = title.find('\n', start);
    titleLines.push_back(title.substr(start, nl == std::string::npos ? std::string::npos : nl - start));
    if (nl == std::string::npos) break;
    start = nl + 1;
  }
  const double titleHeight = kFigureTitleHeight + kTitleLineHeight * (titleLines.size() - 1);
  double height = titleHeight;
  for (const auto& p : panels) height += p.height;
  char buf[200];
  std::snprintf(buf, sizeof buf,
                "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"%.0f\" height=\"%.0f\" "
                "viewBox=\"0 0 %.0f %.0f\" font-family=\"sans-serif\">\n",
                width, height, width, height);
  out << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n" << buf;
  out << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  for (std::size_t i = 0; i < titleLines.size(); ++i) {
    std::snprintf(buf, sizeof buf, "<text x=\"%.1f\" y=\"%.0f\" font-size=\"%d\" text-anchor=\"middle\">",
                  width / 2, 20.0 + kTitleLineHeight * i, i == 0 ? 16 : 13);
    out << buf << escapeXml(titleLines[i]) << "</text>\n";
  }
  double top = titleHeight;
  for (const auto& p : panels) {
    writePanel(out, p, top, width);
    top += p.height;
  }
  out << "</svg>\n";
}

}  // namespace app
