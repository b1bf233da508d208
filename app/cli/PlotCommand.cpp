// `lpctl plot FILE.csv [--out FILE.svg] [--png]`: the SVG (and PNG) of a run's CSV (app/output/Plot.h).
#include <ostream>
#include <stdexcept>
#include <string>
#include <vector>

#include "app/cli/Command.h"
#include "app/cli/ExitCodes.h"
#include "app/output/OutputFiles.h"
#include "app/output/Plot.h"

namespace app {

std::vector<OptionSpec> plotOptions() {
  OptionSpec file{"file", OptionKind::kText, "", "", "a run's CSV; also the first positional argument"};
  file.valueName = "FILE.csv";
  OptionSpec out{"out", OptionKind::kText, "", "", "the SVG to write"};
  out.valueName = "FILE.svg";
  out.note = "the default is FILE with .svg in place of .csv";
  OptionSpec png{"png", OptionKind::kFlag, "", "", "also write the PNG of the SVG (librsvg), FILE.svg with .png"};
  return {file, out, png};
}

int runPlot(const OptionMap& given, std::ostream& out, std::ostream&) {
  const OptionValues v = parseOptions(plotOptions(), given, "plot");
  if (!v.has("file")) throw std::invalid_argument("missing FILE.csv (usage: lpctl plot FILE.csv [--out FILE.svg])");
  const std::string& csv = v.text("file");
  std::string svg = v.has("out") ? v.text("out") : std::string();
  if (svg.empty()) svg = figurePathOf(csv, ".svg");
  // Before: `lpctl plot run.csv --out run.csv` (or a CSV named run.svg, whose default SVG is
  // itself) replaced the run's CSV with its figure.
  const std::string png = figurePathOf(svg, ".png");
  for (const std::string& figure : v.flag("png") ? std::vector<std::string>{svg, png} : std::vector<std::string>{svg})
    if (isSameFile(figure, csv))
      throw std::invalid_argument("--out '" + svg + "': would write " + figure + " over the CSV being plotted; "
                                  "expected another FILE.svg");
  if (v.flag("png")) {
    plotRun(csv, svg, png);
    out << "wrote " << svg << " and " << png << "\n";
    return kExitOk;
  }
  plotCsvToSvg(csv, svg);
  out << "wrote " << svg << "\n";
  return kExitOk;
}

}  // namespace app
