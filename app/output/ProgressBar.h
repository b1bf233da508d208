// app::ProgressBar — progress of long work on standard error: one line, redrawn in place,
//
//   chain-long [#########...........]  27001/60001 samples  45%  9.6 k/s  3.4 s left
//
// (label, bar, done/total and unit, rate in units per second, time left at that rate; the bar
// is left out when the line would not fit the terminal). It is drawn only when enabled
// (lpctl: ProgressBar::wanted(err, quiet): err is std::cerr, standard error is a terminal and
// --quiet was not given), not before `delaySeconds` (work shorter than about a second shows
// nothing) and at most every `redrawSeconds`; finish() (and the destructor) erases it. A disabled
// bar writes nothing at all, so nothing writes a carriage return unless standard error is a
// terminal. Any line of other output while the bar may be shown goes through lines() (or note()),
// which erases the bar first; the next update draws it again below.
//
// setDone()/add() may be called from several threads and, after the first draw, neither allocates
// (the line is formatted into a fixed buffer): a closed loop calls it every sample.
//
// Use (any long work; `lpctl report` too):
//   ProgressBar bar(err, ProgressBar::wanted(err, quiet), "sweep chain", points, "points");
//   for (...) { ...; bar.add(); }   // messages: bar.lines() << "point 3 failed\n";
#pragma once

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <iosfwd>
#include <memory>
#include <mutex>
#include <ostream>
#include <string>

namespace app {

// When a bar is drawn, s.
struct ProgressTiming {
  double delaySeconds = 1.0;   // nothing is drawn before
  double redrawSeconds = 0.2;  // at most one redraw per
};

class ProgressBar {
 public:

  // `label` names the work ("mass", "sweep chain"), `unit` its items ("samples", "points");
  // total may be set later (setTotal) and 0 means not known yet (no bar, no time left).
  // `columns`: the line's width; 0 = the terminal's (standard error's), 80 if unknown.
  ProgressBar(std::ostream& out, bool enabled, std::string label, long total, std::string unit,
              ProgressTiming timing = {}, int columns = 0);
  ~ProgressBar();
  ProgressBar(const ProgressBar&) = delete;
  ProgressBar& operator=(const ProgressBar&) = delete;

  // Whether lpctl draws progress on `err`: err is std::cerr, isatty(STDERR_FILENO), not quiet.
  static bool wanted(const std::ostream& err, bool quiet);

  bool enabled() const { return enabled_; }
  void setTotal(long total);
  void setDone(long done);  // done so far (a smaller value than before is ignored)
  void add(long n = 1);     // done += n
  // setDone with the elapsed time given (tests; the others read the steady clock).
  void setDoneAt(long done, double elapsedSeconds);
  // Erases the bar; later updates draw nothing (idempotent).
  void finish();
  // A stream whose text appears above the bar (the bar is erased first); when disabled it is
  // `out` itself, unchanged.
  std::ostream& lines();
  void note(const std::string& line);  // lines() << line << '\n'

  // The line for `done` of `total` after `elapsedSeconds`, at most `columns` characters, written
  // into buf (NUL-terminated); returns its length. Pure, no allocation.
  static std::size_t formatLine(char* buf, std::size_t size, const std::string& label, long done,
                                long total, const std::string& unit, double elapsedSeconds,
                                int columns);

 private:
  class AboveBar;  // the streambuf of lines()
  void update(long done, double elapsedSeconds, bool force);
  void eraseLocked();
  void writeAbove(const char* text, std::streamsize n);
  double elapsedSeconds() const;

  std::ostream& out_;
  const bool enabled_;
  const std::string label_, unit_;
  const ProgressTiming timing_;
  int columns_;
  std::atomic<long> total_{0}, done_{0};
  std::int64_t startNs_ = 0;
  std::atomic<double> nextDraw_{0.0};  // elapsed seconds of the next allowed redraw
  std::mutex mutex_;                   // drawing, drawnLength_, finished_
  std::size_t drawnLength_ = 0;        // characters of the bar on screen (0: none)
  bool finished_ = false;
  char line_[512];
  std::unique_ptr<AboveBar> aboveBuf_;
  std::unique_ptr<std::ostream> above_;
};

}  // namespace app
