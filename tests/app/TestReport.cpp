// `lpctl report --quick` (issue 13): the page exists, every file it references exists in its
// folder (no network resource), and it renders in a real browser (Debian chromium, headless) to a
// screenshot that is not blank. The browser part is skipped, with its reason, only where
// chromium is not installed (scripts/setup.sh installs it).
#include <cstdlib>
#include <filesystem>
#include <regex>
#include <string>

#include <cairo.h>
#include <gtest/gtest.h>

#include "FigureFiles.h"
#include "TestCliSupport.h"

namespace fs = std::filesystem;

namespace {

const fs::path& reportDir() {
  static const fs::path dir = [] {
    const fs::path d = lpctl_test::freshTempPath("report");
    const lpctl_test::CliRun r = lpctl_test::runLpctl({"report", "--quick", "--out", d.string()});
    EXPECT_EQ(r.code, 0) << r.err;
    EXPECT_EQ(r.err.find('\r'), std::string::npos) << "no carriage returns when stderr is not a terminal";
    return d;
  }();
  return dir;
}

std::string chromium() {
  for (const char* dir : {"/usr/bin", "/usr/local/bin"}) {
    const fs::path p = fs::path(dir) / "chromium";
    if (fs::exists(p)) return p.string();
  }
  return "";
}

}  // namespace

TEST(Report, EveryFileThePageReferencesExists) {
  const fs::path index = reportDir() / "index.html";
  ASSERT_TRUE(fs::exists(index));
  const std::string html = lpctl_test::readFile(index);
  const std::regex ref("(src|href)=\"([^\"]*)\"");
  int images = 0, files = 0;
  for (auto it = std::sregex_iterator(html.begin(), html.end(), ref); it != std::sregex_iterator(); ++it) {
    const std::string target = (*it)[2];
    EXPECT_EQ(target.find("://"), std::string::npos) << "a network resource: " << target;
    if (target.rfind("#", 0) == 0) {  // an anchor of the page itself
      EXPECT_NE(html.find("id=\"" + target.substr(1) + "\""), std::string::npos) << target;
      continue;
    }
    ++files;
    EXPECT_TRUE(fs::exists(reportDir() / target)) << target;
    if ((*it)[1] == "src") {
      ++images;
      EXPECT_TRUE(lpctl_test::pngSize(reportDir() / target).valid) << target;
    }
  }
  // compare figures of mass-lqr, chain, arm, mass-ref; three horizon runs; two robot runs
  // (ur5-circle, cartpole-balance); the runtime study.
  EXPECT_EQ(images, 4 + 3 + 2 + 1);
  EXPECT_GT(files, images);
  for (const char* s : {"The report states", "Measured here", "lpctl compare --run 'mass --name mass-umax10 --duration 0.3'",
                        "lpctl runtime-study --orders 20,50", "u_max 4.5 N", "Quick mode"})
    EXPECT_NE(html.find(s), std::string::npos) << s;
  // The runtime figure's SVG has its series.
  const lpctl_test::XmlCount svg = lpctl_test::countXmlElements(lpctl_test::readFile(reportDir() / "runtime/runtime_study.svg"));
  EXPECT_EQ(svg.error, "");
  EXPECT_EQ(svg.elements.at("polyline"), 8);
}

TEST(Report, PageRendersInHeadlessChromium) {
  const std::string browser = chromium();
  if (browser.empty()) GTEST_SKIP() << "chromium is not installed (scripts/setup.sh installs it): page not rendered";
  const fs::path shot = reportDir() / "screenshot.png";
  const std::string command = browser + " --headless=new --no-sandbox --disable-gpu --hide-scrollbars "
                              "--window-size=1000,1400 --screenshot=" + shot.string() + " file://" +
                              fs::absolute(reportDir() / "index.html").string() + " >/dev/null 2>&1";
  ASSERT_EQ(std::system(command.c_str()), 0) << command;
  ASSERT_TRUE(lpctl_test::pngSize(shot).valid);
  cairo_surface_t* s = cairo_image_surface_create_from_png(shot.c_str());
  ASSERT_EQ(cairo_surface_status(s), CAIRO_STATUS_SUCCESS);
  const int w = cairo_image_surface_get_width(s), h = cairo_image_surface_get_height(s);
  const int stride = cairo_image_surface_get_stride(s);
  const unsigned char* data = cairo_image_surface_get_data(s);
  long dark = 0, colored = 0;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const unsigned char* p = data + y * stride + 4 * x;  // B, G, R, A
      if (p[0] < 128 && p[1] < 128 && p[2] < 128) ++dark;
      if (std::abs(int(p[0]) - int(p[2])) > 60) ++colored;
    }
  cairo_surface_destroy(s);
  EXPECT_EQ(w, 1000);
  // Text (dark) and the figures' coloured lines: a blank or error page has neither.
  EXPECT_GT(dark, long(w) * h / 200) << "dark pixels";
  EXPECT_GT(colored, 100) << "coloured pixels (the figures)";
}
