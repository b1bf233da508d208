// The progress bar (issue 13): what its line says, when it is drawn, and that nothing writes a
// carriage return unless standard error is a terminal (in-process with ostringstreams, through a
// pipe, and on a pseudo-terminal, where it must appear unless --quiet).
#include <gtest/gtest.h>

#include <poll.h>
#include <pty.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstring>
#include <sstream>
#include <string>
#include <vector>

#include "app/output/ProgressBar.h"
#include "tests/app/TestCliSupport.h"

namespace {

using app::ProgressBar;
using lpctl_test::freshTempPath;
using lpctl_test::lpctlBinary;

std::string line(long done, long total, double elapsed, int columns = 100, const std::string& unit = "samples") {
  char buf[256];
  const std::size_t n = ProgressBar::formatLine(buf, sizeof buf, "chain-long", done, total, unit, elapsed, columns);
  EXPECT_EQ(n, std::strlen(buf));
  return buf;
}

bool hasCarriageReturn(const std::string& s) { return s.find('\r') != std::string::npos; }

TEST(ProgressBar, TheLineSaysDoneOfTotalTheRateAndTheTimeLeft) {
  // 27000 of 60000 samples in 3 s: 9000 samples/s, 33000 left = 3.7 s.
  const std::string s = line(27000, 60000, 3.0);
  EXPECT_EQ(s, "chain-long [#########...........]  27000/60000 samples  45%  9 k/s  3.7 s left");
  EXPECT_NE(line(10, 5410, 1.0).find("10/s  9 min 00 s left"), std::string::npos) << line(10, 5410, 1.0);
  EXPECT_NE(line(0, 0, 2.0, 100, "points").find("0 points"), std::string::npos);  // total unknown
}

TEST(ProgressBar, TheLineFitsTheTerminalDroppingTheBarFirst) {
  const std::string narrow = line(27000, 60000, 3.0, 60);
  EXPECT_LE(narrow.size(), 59u);
  EXPECT_EQ(narrow.find('['), std::string::npos) << narrow;
  EXPECT_NE(narrow.find("27000/60000"), std::string::npos) << narrow;
  EXPECT_LE(line(27000, 60000, 3.0, 20).size(), 19u);
}

TEST(ProgressBar, NothingIsDrawnBeforeTheDelayThenAtMostEveryRedrawPeriod) {
  std::ostringstream out;
  ProgressBar bar(out, true, "mass", 1000, "samples", {1.0, 0.2}, 80);
  bar.setDoneAt(100, 0.5);
  EXPECT_EQ(out.str(), "");  // shorter than the delay: silent
  bar.setDoneAt(200, 1.0);
  EXPECT_EQ(out.str(), "\rmass [####................]  200/1000 samples  20%  200/s  4.0 s left");
  const std::string first = out.str();
  bar.setDoneAt(300, 1.1);  // within the redraw period
  EXPECT_EQ(out.str(), first);
  bar.setDoneAt(400, 1.25);
  EXPECT_NE(out.str().find("400/1000"), std::string::npos);
  bar.finish();
  const std::string all = out.str();
  const std::size_t drawn = all.rfind('\r', all.size() - 2);
  EXPECT_EQ(all.substr(drawn + 1, all.size() - drawn - 2), std::string(all.size() - drawn - 2, ' '))
      << "finish() blanks the line";
  EXPECT_EQ(all.back(), '\r');
  bar.setDoneAt(500, 5.0);  // finished: nothing more
  EXPECT_EQ(out.str(), all);
}

TEST(ProgressBar, LinesOfOtherOutputEraseTheBarAndItComesBackBelow) {
  std::ostringstream out;
  ProgressBar bar(out, true, "sweep mass", 10, "points", {1.0, 0.2}, 60);
  bar.setDoneAt(5, 2.0);
  const std::size_t barLength = out.str().size() - 1;
  bar.lines() << "point 3 (umax=2): exit code 3\n";
  const std::string afterNote = out.str();
  EXPECT_EQ(afterNote.substr(barLength + 1), "\r" + std::string(barLength, ' ') + "\rpoint 3 (umax=2): exit code 3\n");
  bar.setDoneAt(6, 2.05);  // redrawn at once, not after the redraw period
  EXPECT_NE(out.str().substr(afterNote.size()).find("6/10 points"), std::string::npos);
}

TEST(ProgressBar, ADisabledBarWritesNothingAndItsLinesGoStraightThrough) {
  std::ostringstream out;
  {
    ProgressBar bar(out, false, "mass", 10, "samples", {0.0, 0.0}, 80);
    for (long k = 1; k <= 10; ++k) bar.setDoneAt(k, static_cast<double>(k));
    bar.add(5);
    bar.note("a message");
  }
  EXPECT_EQ(out.str(), "a message\n");
}

TEST(ProgressBar, LpctlDrawsOnlyOnStandardErrorAsATerminal) {
  std::ostringstream err;
  EXPECT_FALSE(ProgressBar::wanted(err, false));  // not standard error
  EXPECT_FALSE(ProgressBar::wanted(std::cerr, true));  // --quiet
  EXPECT_EQ(ProgressBar::wanted(std::cerr, false), isatty(STDERR_FILENO) == 1);
}

// ---- end to end: runs longer than the bar's one-second delay (paced, so their length is known)

TEST(ProgressBar, NoCarriageReturnFromRunsAndStudiesInProcess) {
  const auto dir = freshTempPath("progress-inprocess");
  const std::vector<std::vector<std::string>> commands{
      {"mass", "--realtime", "--duration", "1.2", "--out", dir.string()},
      {"sweep", "mass", "--vary", "umax=2,4.5,10", "--duration", "0.5", "--out", (dir / "sweep").string()},
      {"runtime-study", "--orders", "20", "--samples", "50", "--solvers", "simplex", "--out", dir.string()}};
  for (const auto& args : commands) {
    const lpctl_test::CliRun r = lpctl_test::runLpctl(args);
    EXPECT_TRUE(r.code == 0 || r.code == 3) << args[0] << ": " << r.err;
    EXPECT_FALSE(hasCarriageReturn(r.out)) << args[0];
    EXPECT_FALSE(hasCarriageReturn(r.err)) << args[0] << ": " << r.err;
  }
  std::filesystem::remove_all(dir);
}

// Runs the real lpctl with stdin closed, stdout and stderr both to `fd` (a pipe or a terminal);
// returns what was read from `readFd` until the child ended, and its exit code.
struct ChildRun {
  std::string output;
  int code = -1;
};

ChildRun readUntilExit(pid_t pid, int readFd) {
  ChildRun r;
  char buf[4096];
  while (true) {
    const ssize_t n = ::read(readFd, buf, sizeof buf);
    if (n > 0) r.output.append(buf, static_cast<std::size_t>(n));
    else if (n < 0 && errno == EINTR) continue;
    else break;  // EOF (pipe) or EIO (terminal whose other side closed)
  }
  r.code = lpctl_test::waitForExit(pid);
  return r;
}

std::vector<char*> argvOf(const std::string& binary, const std::vector<std::string>& args) {
  std::vector<char*> argv{const_cast<char*>(binary.c_str())};
  for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  return argv;
}

ChildRun runThroughPipe(const std::vector<std::string>& args) {
  int fds[2];
  if (::pipe(fds) != 0) return {};
  const std::string binary = lpctlBinary();
  std::vector<char*> argv = argvOf(binary, args);
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::dup2(fds[1], STDOUT_FILENO);
    ::dup2(fds[1], STDERR_FILENO);
    ::close(fds[0]);
    ::close(fds[1]);
    ::execv(binary.c_str(), argv.data());
    ::_exit(127);
  }
  ::close(fds[1]);
  ChildRun r = readUntilExit(pid, fds[0]);
  ::close(fds[0]);
  return r;
}

ChildRun runOnTerminal(const std::vector<std::string>& args) {
  const std::string binary = lpctlBinary();
  std::vector<char*> argv = argvOf(binary, args);
  int master = -1;
  winsize size{};
  size.ws_col = 100;
  size.ws_row = 30;
  const pid_t pid = ::forkpty(&master, nullptr, nullptr, &size);
  if (pid == 0) {
    ::execv(binary.c_str(), argv.data());
    ::_exit(127);
  }
  if (pid < 0) return {};
  ChildRun r = readUntilExit(pid, master);
  ::close(master);
  return r;
}

TEST(ProgressBar, NoCarriageReturnThroughAPipe) {
  const auto dir = freshTempPath("progress-pipe");
  const ChildRun r = runThroughPipe({"mass", "--realtime", "--duration", "1.3", "--out", dir.string()});
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("wrote "), std::string::npos) << r.output;
  EXPECT_FALSE(hasCarriageReturn(r.output)) << r.output;
  std::filesystem::remove_all(dir);
}

TEST(ProgressBar, DrawnOnATerminalUnlessQuiet) {
  const auto dir = freshTempPath("progress-tty");
  const ChildRun shown = runOnTerminal({"mass", "--realtime", "--duration", "1.4", "--out", dir.string()});
  ASSERT_EQ(shown.code, 0) << shown.output;
  EXPECT_NE(shown.output.find("\rmass [#"), std::string::npos) << shown.output;
  EXPECT_NE(shown.output.find("/1401 samples"), std::string::npos) << shown.output;
  const ChildRun quiet =
      runOnTerminal({"mass", "--realtime", "--duration", "1.4", "--quiet", "--out", dir.string()});
  ASSERT_EQ(quiet.code, 0) << quiet.output;
  // The terminal turns each "\n" into "\r\n" (onlcr): no other carriage return may remain.
  std::string rest = quiet.output;
  for (std::size_t p; (p = rest.find("\r\n")) != std::string::npos;) rest.erase(p, 1);
  EXPECT_FALSE(hasCarriageReturn(rest)) << quiet.output;
  EXPECT_EQ(quiet.output.find("samples  "), std::string::npos) << quiet.output;
  std::filesystem::remove_all(dir);
}

}  // namespace
