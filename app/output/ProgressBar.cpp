#include "app/output/ProgressBar.h"

#include <sys/ioctl.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <streambuf>

namespace app {

namespace {

constexpr int kDefaultColumns = 80;
constexpr int kBarWidth = 20;

std::int64_t steadyNs() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
             std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

int terminalColumns() {
  winsize w{};
  if (ioctl(STDERR_FILENO, TIOCGWINSZ, &w) == 0 && w.ws_col > 0) return w.ws_col;
  return kDefaultColumns;
}

// "9.6 k", "950", "1.2 M" (3 significant digits).
void formatRate(char* buf, std::size_t size, double rate) {
  if (rate >= 1e6)
    std::snprintf(buf, size, "%.3g M", rate / 1e6);
  else if (rate >= 1e3)
    std::snprintf(buf, size, "%.3g k", rate / 1e3);
  else
    std::snprintf(buf, size, "%.3g", rate);
}

// "3.4 s", "42 s", "3 min 05 s", "2 h 07 min".
void formatDuration(char* buf, std::size_t size, double s) {
  if (s < 10.0)
    std::snprintf(buf, size, "%.1f s", s);
  else if (s < 60.0)
    std::snprintf(buf, size, "%.0f s", s);
  else if (s < 3600.0)
    std::snprintf(buf, size, "%d min %02d s", static_cast<int>(s / 60.0), static_cast<int>(std::fmod(s, 60.0)));
  else
    std::snprintf(buf, size, "%d h %02d min", static_cast<int>(s / 3600.0),
                  static_cast<int>(std::fmod(s, 3600.0) / 60.0));
}

}  // namespace

// The streambuf of lines(): unbuffered, every write goes through writeAbove.
class ProgressBar::AboveBar : public std::streambuf {
 public:
  explicit AboveBar(ProgressBar& bar) : bar_(bar) {}

 protected:
  int_type overflow(int_type c) override {
    if (traits_type::eq_int_type(c, traits_type::eof())) return traits_type::not_eof(c);
    const char ch = traits_type::to_char_type(c);
    bar_.writeAbove(&ch, 1);
    return c;
  }
  std::streamsize xsputn(const char* s, std::streamsize n) override {
    bar_.writeAbove(s, n);
    return n;
  }

 private:
  ProgressBar& bar_;
};

ProgressBar::ProgressBar(std::ostream& out, bool enabled, std::string label, long total, std::string unit,
                         ProgressTiming timing, int columns)
    : out_(out), enabled_(enabled), label_(std::move(label)), unit_(std::move(unit)), timing_(timing),
      columns_(columns > 0 ? columns : (enabled ? terminalColumns() : kDefaultColumns)),
      total_(std::max(total, 0L)), startNs_(steadyNs()), nextDraw_(timing.delaySeconds) {
  columns_ = std::clamp(columns_, 10, static_cast<int>(sizeof line_) - 1);
  if (enabled_) {
    aboveBuf_ = std::make_unique<AboveBar>(*this);
    above_ = std::make_unique<std::ostream>(aboveBuf_.get());
  }
}

ProgressBar::~ProgressBar() { finish(); }

bool ProgressBar::wanted(const std::ostream& err, bool quiet) {
  return !quiet && &err == &std::cerr && isatty(STDERR_FILENO) == 1;
}

void ProgressBar::setTotal(long total) { total_.store(std::max(total, 0L), std::memory_order_relaxed); }

double ProgressBar::elapsedSeconds() const { return static_cast<double>(steadyNs() - startNs_) * 1e-9; }

void ProgressBar::setDone(long done) {
  long seen = done_.load(std::memory_order_relaxed);
  while (done > seen && !done_.compare_exchange_weak(seen, done, std::memory_order_relaxed)) {
  }
  if (!enabled_) return;
  const double t = elapsedSeconds();
  if (t >= nextDraw_.load(std::memory_order_relaxed)) update(done_.load(std::memory_order_relaxed), t, false);
}

void ProgressBar::add(long n) {
  const long done = done_.fetch_add(n, std::memory_order_relaxed) + n;
  if (!enabled_) return;
  const double t = elapsedSeconds();
  if (t >= nextDraw_.load(std::memory_order_relaxed)) update(done, t, false);
}

void ProgressBar::setDoneAt(long done, double elapsedSeconds) {
  long seen = done_.load(std::memory_order_relaxed);
  while (done > seen && !done_.compare_exchange_weak(seen, done, std::memory_order_relaxed)) {
  }
  if (enabled_ && elapsedSeconds >= nextDraw_.load(std::memory_order_relaxed))
    update(done_.load(std::memory_order_relaxed), elapsedSeconds, false);
}

void ProgressBar::update(long done, double elapsedSeconds, bool force) {
  std::unique_lock<std::mutex> lock(mutex_, std::try_to_lock);
  if (!lock.owns_lock() || finished_) return;  // another thread draws right now
  if (elapsedSeconds < timing_.delaySeconds) return;  // also after writeAbove's early redraw
  if (!force && elapsedSeconds < nextDraw_.load(std::memory_order_relaxed)) return;
  nextDraw_.store(elapsedSeconds + timing_.redrawSeconds, std::memory_order_relaxed);
  const std::size_t n = formatLine(line_ + 1, sizeof line_ - 1, label_, done,
                                   total_.load(std::memory_order_relaxed), unit_, elapsedSeconds, columns_);
  line_[0] = '\r';
  out_.write(line_, static_cast<std::streamsize>(n + 1));
  // Blank what a longer earlier line left.
  for (std::size_t i = n; i < drawnLength_; ++i) out_.put(' ');
  if (drawnLength_ > n) out_.put('\r').write(line_ + 1, static_cast<std::streamsize>(n));
  drawnLength_ = n;
  out_.flush();
}

void ProgressBar::eraseLocked() {
  if (drawnLength_ == 0) return;
  out_.put('\r');
  for (std::size_t i = 0; i < drawnLength_; ++i) out_.put(' ');
  out_.put('\r');
  drawnLength_ = 0;
}

void ProgressBar::finish() {
  if (!enabled_) return;
  std::lock_guard<std::mutex> lock(mutex_);
  eraseLocked();
  out_.flush();
  finished_ = true;
}

void ProgressBar::writeAbove(const char* text, std::streamsize n) {
  std::lock_guard<std::mutex> lock(mutex_);
  eraseLocked();
  out_.write(text, n);
  out_.flush();
  if (!finished_) nextDraw_.store(0.0, std::memory_order_relaxed);  // draw again at the next update
}

std::ostream& ProgressBar::lines() { return enabled_ ? *above_ : out_; }

void ProgressBar::note(const std::string& line) { lines() << line << '\n'; }

std::size_t ProgressBar::formatLine(char* buf, std::size_t size, const std::string& label, long done,
                                    long total, const std::string& unit, double elapsedSeconds,
                                    int columns) {
  if (size == 0) return 0;
  const std::size_t width = std::min(size - 1, static_cast<std::size_t>(std::max(columns - 1, 1)));
  // The figures first: they matter more than the bar when the line is short.
  char rate[32] = "", left[32] = "", figures[192];
  const double perSecond = elapsedSeconds > 0.0 ? static_cast<double>(done) / elapsedSeconds : 0.0;
  if (elapsedSeconds > 0.0) formatRate(rate, sizeof rate, perSecond);
  if (total > 0 && perSecond > 0.0)
    formatDuration(left, sizeof left, static_cast<double>(std::max(total - done, 0L)) / perSecond);
  if (total > 0) {
    const int percent = static_cast<int>(100.0 * static_cast<double>(std::min(done, total)) / static_cast<double>(total));
    std::snprintf(figures, sizeof figures, "%ld/%ld %s  %d%%%s%s%s", done, total, unit.c_str(), percent,
                  rate[0] ? "  " : "", rate, rate[0] ? "/s" : "");
  } else {
    std::snprintf(figures, sizeof figures, "%ld %s%s%s%s", done, unit.c_str(), rate[0] ? "  " : "", rate,
                  rate[0] ? "/s" : "");
  }
  std::size_t len = 0;
  auto append = [&](const char* s, std::size_t n) {
    n = std::min(n, width - len);
    std::copy(s, s + n, buf + len);
    len += n;
  };
  append(label.data(), label.size());
  if (total > 0) {
    const std::size_t tail = std::strlen(figures) + (left[0] ? std::strlen(left) + 7 : 0);
    if (len + 3 + kBarWidth + 2 + tail <= width) {
      char bar[kBarWidth + 4];
      const int filled = static_cast<int>(kBarWidth * static_cast<double>(std::min(done, total)) / static_cast<double>(total));
      bar[0] = ' ';
      bar[1] = '[';
      for (int i = 0; i < kBarWidth; ++i) bar[2 + i] = i < filled ? '#' : '.';
      bar[kBarWidth + 2] = ']';
      append(bar, kBarWidth + 3);
    }
  }
  append("  ", 2);
  append(figures, std::strlen(figures));
  if (left[0]) {
    append("  ", 2);
    append(left, std::strlen(left));
    append(" left", 5);
  }
  buf[len] = '\0';
  return len;
}

}  // namespace app
