// libFuzzer target: the CSV reader of `lpctl plot` (app::readTrajectoryCsv) and the SVG it draws
// (app::plotCsvToSvg: axes, log axis, panels from whatever numbers were read).
// Contract under test: any file either plots or is rejected with std::invalid_argument naming
// the file; anything else (another exception, a crash, a sanitizer report, a leak, a hang) is a
// finding. The input goes through a file of this process in the temporary folder.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

#include "app/output/Plot.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::filesystem::path dir = [] {
    const std::filesystem::path d =
        std::filesystem::temp_directory_path() / ("lpctl-fuzz-plot-" + std::to_string(getpid()));
    std::filesystem::create_directories(d);
    return d;
  }();
  const std::string csv = (dir / "run.csv").string();
  {
    std::ofstream f(csv, std::ios::binary | std::ios::trunc);
    f.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  }
  try {
    app::plotCsvToSvg(csv, (dir / "run.svg").string());
  } catch (const std::invalid_argument&) {
    // rejected CSV: the expected answer to bad input
  }
  return 0;
}
