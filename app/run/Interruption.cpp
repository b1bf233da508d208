#include "app/run/Interruption.h"

#include <stdexcept>

namespace app {

namespace {

volatile std::sig_atomic_t g_signal = 0;

extern "C" void recordSignal(int sig) {
  if (g_signal == 0) g_signal = sig;  // the first one counts
}

}  // namespace

Interruption::Interruption() {
  g_signal = 0;
  struct sigaction action {};
  action.sa_handler = recordSignal;
  sigemptyset(&action.sa_mask);
  action.sa_flags = SA_RESTART;
  if (sigaction(SIGINT, &action, &previousInt_) != 0 || sigaction(SIGTERM, &action, &previousTerm_) != 0)
    throw std::runtime_error("cannot install the SIGINT/SIGTERM handlers");
}

Interruption::~Interruption() {
  sigaction(SIGINT, &previousInt_, nullptr);
  sigaction(SIGTERM, &previousTerm_, nullptr);
}

const volatile std::sig_atomic_t* Interruption::flag() { return &g_signal; }

const char* signalName(int signal) {
  switch (signal) {
    case SIGINT: return "SIGINT";
    case SIGTERM: return "SIGTERM";
    default: return "a signal";
  }
}

}  // namespace app
