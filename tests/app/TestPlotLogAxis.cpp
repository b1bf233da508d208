// `lpctl plot`: the LP-time panel uses a logarithmic y axis with labelled decades (per-sample
// solve times span 1 µs .. 1 ms), checked on the SVG itself: the decade labels, their equal
// spacing, and that every drawn point of a series made of exact decades sits on a decade line.
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <limits>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "TestCliSupport.h"
#include "app/output/Plot.h"
#include "app/output/Svg.h"

namespace fs = std::filesystem;

namespace {

TEST(PlotLogAxis, DecadeExponentsCoverThePositiveRange) {
  EXPECT_EQ(app::decadeExponents(1.3, 870.0), (std::vector<int>{0, 1, 2, 3}));
  EXPECT_EQ(app::decadeExponents(1.0, 1000.0), (std::vector<int>{0, 1, 2, 3}));  // exact decades
  EXPECT_EQ(app::decadeExponents(0.002, 0.05), (std::vector<int>{-3, -2, -1}));
  EXPECT_EQ(app::decadeExponents(5.0, 5.0), (std::vector<int>{0, 1}));  // at least one decade
  EXPECT_EQ(app::decadeExponents(870.0, 1.3), (std::vector<int>{0, 1, 2, 3}));
  EXPECT_TRUE(app::decadeExponents(0.0, 10.0).empty());
  EXPECT_TRUE(app::decadeExponents(-1.0, 10.0).empty());
  EXPECT_TRUE(app::decadeExponents(1.0, std::numeric_limits<double>::infinity()).empty());
  EXPECT_EQ(app::decadeLabel(0), "1");
  EXPECT_EQ(app::decadeLabel(3), "1000");
  EXPECT_EQ(app::decadeLabel(-2), "0.01");
  EXPECT_EQ(app::decadeLabel(7), "1e7");
  EXPECT_EQ(app::decadeLabel(-6), "1e-6");
}

// The <g> group of the panel whose title is `title`.
std::string panelGroup(const std::string& svg, const std::string& title) {
  const std::size_t at = svg.find(">" + title + "<");
  if (at == std::string::npos) return {};
  const std::size_t begin = svg.rfind("<g>", at);
  const std::size_t end = svg.find("</g>", at);
  return svg.substr(begin, end - begin);
}

struct YTick {
  std::string label;
  double y;  // of the grid line
};

// Labelled y ticks of a panel (grid line followed by its right-aligned label).
std::vector<YTick> yTicks(const std::string& group) {
  static const std::regex tick(
      "<line x1=\"[-0-9.]+\" y1=\"([-0-9.]+)\" x2=\"[-0-9.]+\" y2=\"[-0-9.]+\" stroke=\"#ddd\"/>"
      "<text x=\"[-0-9.]+\" y=\"[-0-9.]+\" font-size=\"11\" text-anchor=\"end\">([^<]*)</text>");
  std::vector<YTick> out;
  for (std::sregex_iterator it(group.begin(), group.end(), tick), end; it != end; ++it)
    out.push_back({(*it)[2].str(), std::stod((*it)[1].str())});
  return out;
}

// y coordinates of every point of the panel's polylines. (Found with find(), not std::regex:
// libstdc++'s regex recurses once per character of a match, and a 1000-point attribute
// overflows the stack under AddressSanitizer.)
std::vector<double> polylineYs(const std::string& group) {
  std::vector<double> ys;
  const std::string key = "points=\"";
  for (std::size_t at = group.find(key); at != std::string::npos; at = group.find(key, at)) {
    at += key.size();
    const std::size_t close = group.find('"', at);
    std::istringstream in(group.substr(at, close - at));
    std::string xy;
    while (in >> xy) ys.push_back(std::stod(xy.substr(xy.find(',') + 1)));
  }
  return ys;
}

TEST(PlotLogAxis, LpTimePanelHasLabelledDecadesAndLogScaledPoints) {
  const fs::path dir = lpctl_test::freshTempPath("plot-log");
  fs::create_directories(dir);
  // 1000 samples whose LP times are exact decades 1, 10, 100, 1000 µs (plus one non-positive
  // value, which a log axis cannot show).
  std::ostringstream csv;
  csv << "t,x1,xd1,u1,lp_status,lp_iterations,lp_time_us\n";
  for (int k = 0; k < 1000; ++k) {
    const double us = k == 500 ? 0.0 : std::pow(10.0, k % 4);
    csv << k * 1e-3 << ',' << std::sin(k * 1e-3) << ',' << std::sin(k * 1e-3) << ','
        << 0.1 * (k % 7) << ",optimal," << (k % 4) << ',' << us << '\n';
  }
  lpctl_test::writeFile(dir / "run.csv", csv.str());
  app::plotCsvToSvg((dir / "run.csv").string(), (dir / "run.svg").string());
  const std::string svg = lpctl_test::readFile(dir / "run.svg");
  const std::string lp = panelGroup(svg, "LP solve time per sample");
  ASSERT_FALSE(lp.empty()) << "no LP panel";
  EXPECT_NE(lp.find(">LP solve time (us)<"), std::string::npos) << "y label with units";

  const std::vector<YTick> ticks = yTicks(lp);
  ASSERT_EQ(ticks.size(), 4u);
  const std::vector<std::string> labels = {"1", "10", "100", "1000"};
  for (std::size_t i = 0; i < ticks.size(); ++i) EXPECT_EQ(ticks[i].label, labels[i]);
  // Decades equally spaced, larger values higher up (smaller SVG y).
  const double step = ticks[0].y - ticks[1].y;
  EXPECT_GT(step, 20.0);
  for (std::size_t i = 1; i < ticks.size(); ++i)
    EXPECT_NEAR(ticks[i - 1].y - ticks[i].y, step, 0.15) << i;

  // Every drawn point is one of the decades, so it lies on a decade line (a linear axis would put
  // 1, 10 and 100 near the bottom, far from equal spacing); the 0 µs sample is not drawn.
  const std::vector<double> ys = polylineYs(lp);
  EXPECT_EQ(ys.size(), 999u);
  std::set<int> decadesHit;
  for (double y : ys) {
    int nearest = 0;
    for (int d = 1; d < 4; ++d)
      if (std::fabs(y - ticks[d].y) < std::fabs(y - ticks[nearest].y)) nearest = d;
    EXPECT_NEAR(y, ticks[nearest].y, 0.1) << "point off the decade lines";
    decadesHit.insert(nearest);
  }
  EXPECT_EQ(decadesHit.size(), 4u);

  // The other panels keep their linear axes (no decade ticks there).
  const std::vector<YTick> inputTicks = yTicks(panelGroup(svg, "Input u"));
  ASSERT_GE(inputTicks.size(), 3u);
  const double inputStep = inputTicks[0].y - inputTicks[1].y;
  EXPECT_NEAR(inputTicks[1].y - inputTicks[2].y, inputStep, 0.15);
  EXPECT_EQ(inputTicks[0].label, "0");
  fs::remove_all(dir);
}

}  // namespace
