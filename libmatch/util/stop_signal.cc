#include "libmatch/util/stop_signal.h"

namespace libmatch {
namespace {

volatile std::sig_atomic_t g_stop = 0;
volatile std::sig_atomic_t g_signal = 0;

void OnSignal(int sig) {
  g_stop = 1;
  g_signal = sig;
}

}  // namespace

const volatile std::sig_atomic_t* StopOnSignals() {
  struct sigaction action {};
  action.sa_handler = OnSignal;
  sigemptyset(&action.sa_mask);
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
  return &g_stop;
}

int StopSignal() { return g_signal; }

}  // namespace libmatch
