// app::Interruption — SIGINT / SIGTERM turned into a request to stop a run cleanly (README "Exit
// codes"): while an Interruption is alive, both signals only record their number, which the
// closed loop reads after every sample (app/run/ClosedLoop.h). The loop then stops after the
// sample it is in, the files are written complete up to that sample ("interrupted": true in the
// JSON) and lpctl exits with 128 + the signal (130 for SIGINT, 143 for SIGTERM). A signal that
// arrives while the files are being written does not interrupt the write (the run is complete by
// then), so no temporary is ever left behind. The handlers use SA_RESTART, and the previous
// handlers are restored when the Interruption ends. One Interruption at a time per process.
#pragma once

#include <csignal>

namespace app {

class Interruption {
 public:
  Interruption();   // installs the handlers; no signal recorded yet
  ~Interruption();  // restores the previous handlers
  Interruption(const Interruption&) = delete;
  Interruption& operator=(const Interruption&) = delete;

  // The flag the loop polls: 0, or the number of the first signal received.
  static const volatile std::sig_atomic_t* flag();
  // The first signal received (SIGINT or SIGTERM), or 0.
  static int signal() { return *flag(); }

 private:
  struct sigaction previousInt_, previousTerm_;
};

// "SIGINT", "SIGTERM", or "a signal".
const char* signalName(int signal);

}  // namespace app
