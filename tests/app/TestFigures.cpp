// Figures (issue 13): `--plot` on a simulation scenario writes DIR/NAME.svg and DIR/NAME.png
// beside the CSV (the PNG rendered from that SVG by librsvg), with the input bounds, the state
// bounds near the data, the arm-wall's wall, a title naming the scenario and its parameters, and
// for many states the worst-tracked states; `lpctl compare` overlays runs and tabulates them;
// `runtime-study --plot` draws time per sample against N on log axes. Every SVG is read by an XML
// parser and has one <polyline> per series (none of these runs has a non-finite point).
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "FigureFiles.h"
#include "TestCliSupport.h"
#include "app/cli/ExitCodes.h"

namespace fs = std::filesystem;

namespace {

// The SVG at `p` parses; returns its element counts.
lpctl_test::XmlCount parsedSvg(const fs::path& p) {
  const lpctl_test::XmlCount c = lpctl_test::countXmlElements(lpctl_test::readFile(p));
  EXPECT_EQ(c.error, "") << p;
  EXPECT_EQ(c.elements.count("svg"), 1u) << p;
  return c;
}

// The PNG at `p` is a PNG of the SVG's size (width and height attributes, px).
void expectPngOfSvg(const fs::path& png, const lpctl_test::XmlCount& svg) {
  const lpctl_test::PngSize s = lpctl_test::pngSize(png);
  ASSERT_TRUE(s.valid) << png;
  EXPECT_EQ(std::to_string(s.width), svg.svgAttributes.at("width")) << png;
  EXPECT_EQ(std::to_string(s.height), svg.svgAttributes.at("height")) << png;
  EXPECT_GT(fs::file_size(png), 5000u) << png << " (a blank image compresses to almost nothing)";
}

}  // namespace

TEST(Figures, PlotOnAScenarioWritesTheSvgAndItsPngBesideTheCsv) {
  const fs::path dir = lpctl_test::freshTempPath("fig-mass");
  const lpctl_test::CliRun r =
      lpctl_test::runLpctl({"mass", "--umax", "4.5", "--duration", "1", "--out", dir.string(), "--plot"});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("mass.svg and " + (dir / "mass.png").string()), std::string::npos) << r.out;
  const lpctl_test::XmlCount svg = parsedSvg(dir / "mass.svg");
  // Series: xd1 and x1, x1 - xd1, u1, lp_time_us (two states: no worst-states panel).
  EXPECT_EQ(svg.elements.at("polyline"), 5);
  expectPngOfSvg(dir / "mass.png", svg);
  const std::string text = lpctl_test::readFile(dir / "mass.svg");
  for (const char* s : {"u &lt;= 4.5 N", "u &gt;= -4.5 N", "x1 &gt;= -6 m", "x1 &lt;= 6 m", ">mass (mass.csv)<",
                        "u_max 4.5 N, weights 1,1, horizon 1, solver simplex, compact, reference at k"})
    EXPECT_NE(text.find(s), std::string::npos) << s;
  // Without --plot: no figure.
  const fs::path plain = lpctl_test::freshTempPath("fig-plain");
  ASSERT_EQ(lpctl_test::runLpctl({"mass", "--duration", "0.1", "--out", plain.string()}).code, 0);
  EXPECT_FALSE(fs::exists(plain / "mass.svg"));
  EXPECT_FALSE(fs::exists(plain / "mass.png"));
  fs::remove_all(dir);
  fs::remove_all(plain);
}

TEST(Figures, ArmWallDrawsTheWallAndTheChainItsWorstTrackedStates) {
  const fs::path dir = lpctl_test::freshTempPath("fig-arm");
  ASSERT_EQ(lpctl_test::runLpctl({"arm-wall", "--duration", "1", "--out", dir.string(), "--plot"}).code, 0);
  const std::string arm = lpctl_test::readFile(dir / "arm-wall.svg");
  EXPECT_NE(arm.find("wall y = 0.3 m"), std::string::npos);
  EXPECT_NE(arm.find("horizon 50 x 0.005 s zoh"), std::string::npos);
  EXPECT_NE(arm.find("reference at k+1"), std::string::npos);
  // Loose joint bounds (+-100 rad) stay off the axis, named in the legend.
  EXPECT_NE(arm.find("x1 &lt;= 100 rad (off the axis)"), std::string::npos);
  // xd1, x1; x1 - xd1; four worst states; u1, u2; circle, path; |p - p_ref|; lp_time_us.
  const lpctl_test::XmlCount svg = parsedSvg(dir / "arm-wall.svg");
  EXPECT_EQ(svg.elements.at("polyline"), 2 + 1 + 4 + 2 + 2 + 1 + 1);
  expectPngOfSvg(dir / "arm-wall.png", svg);

  ASSERT_EQ(lpctl_test::runLpctl({"chain", "--order", "8", "--duration", "0.5", "--out", dir.string(), "--plot"}).code, 0);
  const std::string chain = lpctl_test::readFile(dir / "chain.svg");
  EXPECT_NE(chain.find("worst-tracked states"), std::string::npos);
  EXPECT_NE(chain.find("weights all 1 (8)"), std::string::npos);
  fs::remove_all(dir);
}

TEST(Figures, CompareOverlaysRunsAndTabulatesThem) {
  const fs::path dir = lpctl_test::freshTempPath("fig-compare");
  const lpctl_test::CliRun r = lpctl_test::runLpctl(
      {"compare", "--run", "mass --duration 0.5", "--run", "mass-lqr --duration 0.5", "--run",
       "mass --duration 0.5 --umax 4.5 --name lp45", "--out", dir.string()});
  ASSERT_EQ(r.code, 0) << r.err;
  for (const char* f : {"run1-mass.csv", "run2-mass-lqr.csv", "lp45.csv", "compare.csv", "compare.md"})
    EXPECT_TRUE(fs::exists(dir / f)) << f;
  const auto rows = lpctl_test::readCsv(dir / "compare.csv");
  ASSERT_EQ(rows.size(), 4u);
  EXPECT_EQ(rows[0][0], "run");
  EXPECT_EQ(rows[1][0], "mass --duration 0.5");
  EXPECT_EQ(rows[2][1], "mass-lqr");
  EXPECT_EQ(rows[2][15], "");  // the LQR has no LP: no non-optimal count, no solve times
  EXPECT_EQ(rows[1][15], "0");
  const std::string md = lpctl_test::readFile(dir / "compare.md");
  EXPECT_NE(md.find("| run | scenario | max \\|x1 - xd1\\|"), std::string::npos) << md;
  EXPECT_NE(md.find(" us |"), std::string::npos) << "solve times carry their unit: " << md;
  // The figure: 1 + 3 x1 series, 3 errors, 3 inputs, 2 LP-time series.
  const lpctl_test::XmlCount svg = parsedSvg(dir / "compare.svg");
  EXPECT_EQ(svg.elements.at("polyline"), 4 + 3 + 3 + 2);
  expectPngOfSvg(dir / "compare.png", svg);

  // From the files just written, into another folder.
  const fs::path again = dir / "again";
  const lpctl_test::CliRun f = lpctl_test::runLpctl(
      {"compare", (dir / "run1-mass.csv").string(), (dir / "lp45.csv").string(), "--out", again.string()});
  ASSERT_EQ(f.code, 0) << f.err;
  EXPECT_EQ(lpctl_test::readCsv(again / "compare.csv")[2][0], "lp45");
  // One run is not a comparison; a bad --run is named before anything runs.
  const fs::path none = dir / "none";
  EXPECT_EQ(lpctl_test::runLpctl({"compare", (dir / "lp45.csv").string(), "--out", none.string()}).code,
            app::kExitBadInput);
  const lpctl_test::CliRun bad = lpctl_test::runLpctl(
      {"compare", "--run", "mass --duration 0.1", "--run", "mass --umax x", "--out", none.string()});
  EXPECT_EQ(bad.code, app::kExitBadInput);
  EXPECT_NE(bad.err.find("--run 'mass --umax x': --umax"), std::string::npos) << bad.err;
  EXPECT_FALSE(fs::exists(none));
  fs::remove_all(dir);
}

TEST(Figures, RuntimeStudyPlotHasOneSeriesPerSolverAndStartInEachPanel) {
  const fs::path dir = lpctl_test::freshTempPath("fig-study");
  const lpctl_test::CliRun r = lpctl_test::runLpctl({"runtime-study", "--orders", "5,20,80", "--samples", "5",
                                                     "--solvers", "simplex,glpk", "--out", dir.string(), "--plot"});
  ASSERT_EQ(r.code, 0) << r.err;
  const lpctl_test::XmlCount svg = parsedSvg(dir / "runtime_study.svg");
  EXPECT_EQ(svg.elements.at("polyline"), 2 * 2 * 2);  // (median, max) x (simplex, glpk) x (warm, cold)
  expectPngOfSvg(dir / "runtime_study.png", svg);
  const std::string text = lpctl_test::readFile(dir / "runtime_study.svg");
  EXPECT_NE(text.find("glpk cold"), std::string::npos);
  EXPECT_NE(text.find("LP size N (columns)"), std::string::npos);
  fs::remove_all(dir);
}
