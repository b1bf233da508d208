// app sweep runs — a sweep folder and how its points run: in worker threads of one process
// (`lpctl sweep`) or one task at a time (`lpctl sweep-task`, a Slurm array task), with the same
// files either way, so `lpctl sweep-merge` gives the same sweep.csv:
//
//   DIR/sweep-grid.json          the grid (scenario, shared options, axes, keep_runs, chunk)
//   DIR/points/NNNNNN.json       one finished point's row (app/studies/SweepTable.h), atomic
//   DIR/runs/point-NNNNNN.csv|json  each point's own run files (--keep-runs only)
//   DIR/sweep.csv                all rows in grid order (written when every point is there)
//   DIR/logs/                    Slurm tasks' output (--emit slurm)
//
// Points run through app::runScenario, one Simbody system and one controller per run, so points
// share nothing and may run in parallel threads; a point's figures (not its timings) are the
// same however many run at once (tests: TestSweep, --jobs 1 against --jobs 2).
#pragma once

#include <cstddef>
#include <iosfwd>
#include <string>
#include <vector>

#include "app/studies/SweepGrid.h"
#include "app/studies/SweepTable.h"

namespace app {

// What a sweep folder holds besides the grid.
struct SweepFolder {
  SweepGrid grid;
  bool keepRuns = false;    // each point's CSV/JSON in DIR/runs/
  std::size_t chunk = 1;    // points per sweep-task INDEX (Slurm array task)
};

std::string sweepGridPath(const std::string& dir);    // DIR/sweep-grid.json
std::string sweepPointPath(const std::string& dir, std::size_t index);  // DIR/points/NNNNNN.json
std::string sweepCsvPath(const std::string& dir);     // DIR/sweep.csv

// Creates DIR, DIR/points (and DIR/runs with keepRuns) and writes DIR/sweep-grid.json. With
// `resume`, an existing grid file must describe the same sweep (else std::invalid_argument naming
// it); without, point files of an earlier sweep in DIR/points are removed first.
// std::invalid_argument naming --out when DIR cannot be made or written.
void prepareSweepFolder(const std::string& dir, const SweepFolder& folder, bool resume);
// Reads DIR/sweep-grid.json (std::invalid_argument naming it when absent or malformed).
SweepFolder readSweepFolder(const std::string& dir);

// Runs point `index` and writes its point file; returns the row. Never throws for a failing run
// (its exit code is in the row); std::runtime_error when the point file cannot be written.
SweepRow runSweepPoint(const std::string& dir, const SweepFolder& folder, std::size_t index);

struct SweepRunCounts {
  std::size_t ran = 0, skipped = 0, failed = 0;  // failed: exit code != 0 (of the points run)
  std::size_t skippedFailed = 0;                  // skipped points whose stored exit code != 0
};
// Runs `indices` (skipping those whose point file exists when `skipFinished`) in `jobs` threads.
// `log` (may be null) gets one line per failing point; `progress` (may be null) counts the
// points run (its total is set here), and while it is drawn the log lines go above it. Throws
// std::runtime_error (after the workers stopped) if a point file could not be written.
class ProgressBar;
SweepRunCounts runSweepPoints(const std::string& dir, const SweepFolder& folder,
                              const std::vector<std::size_t>& indices, unsigned jobs,
                              bool skipFinished, std::ostream* log, ProgressBar* progress = nullptr);

// The points of `folder` found in DIR/points (in grid order) and the indices that are missing.
struct SweepCollection {
  std::vector<SweepRow> rows;
  std::vector<std::size_t> missing;
};
SweepCollection collectSweepPoints(const std::string& dir, const SweepFolder& folder);

// "3, 7, 12" (at most `limit` entries, then ", ... (N in all)").
std::string indexList(const std::vector<std::size_t>& indices, std::size_t limit = 20);

}  // namespace app
