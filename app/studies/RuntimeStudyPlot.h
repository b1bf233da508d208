// app::runtimeStudySvg — the runtime study's figure (`lpctl runtime-study --plot`, the report):
// time per sample against the LP size N (columns), log axes, one series per solver and start
// (warm solid, cold dashed; one colour per solver), in two panels: the median and the maximum
// over the samples (the report warns that the worst case decides real time). Several horizons or
// scenarios in one CSV get one series per (scenario, horizon, solver, start). Drawn with the SVG
// writer of `lpctl plot` and the sweep (app/output/Svg.h) from DIR/runtime_study.csv
// (app/studies/RuntimeStudy.h's columns).
#pragma once

#include <string>

namespace app {

// Throws std::invalid_argument naming the file when the CSV lacks the study's columns or a number.
std::string runtimeStudySvg(const std::string& csvPath);

}  // namespace app
