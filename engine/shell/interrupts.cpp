#include "engine/shell/interrupts.h"

#include <csignal>

namespace engine {

void installInterruptHandler(void (*handler)(int)) {
  for (const int s : {SIGINT, SIGTERM, SIGHUP}) {
    struct sigaction old {};
    if (sigaction(s, nullptr, &old) == 0 && old.sa_handler == SIG_IGN) continue;
    struct sigaction act {};
    act.sa_handler = handler;
    sigemptyset(&act.sa_mask);
    act.sa_flags = SA_RESTART;  // writes in progress finish
    sigaction(s, &act, nullptr);
  }
}

std::string interruptName(int signal_number) {
  switch (signal_number) {
    case SIGINT:
      return "Interrupt";
    case SIGTERM:
      return "Terminate";
    case SIGHUP:
      return "Hangup";
    default:
      return "signal " + std::to_string(signal_number);
  }
}

}  // namespace engine
