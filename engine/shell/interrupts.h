#pragma once
// The renderers' answer to SIGINT, SIGTERM and SIGHUP, as rpict's: the
// render stops, what it finished stays written (and -r/-ro can go on from
// it), the ambient file is synced, "program: signal - Interrupt" is
// reported and the exit status is 3. A second signal ends the process at
// once. The handler and its flag live in each program's main(); these
// helpers only install it and name the signals.
#include <string>

namespace engine {

// rpict's exit status after a fatal signal.
inline constexpr int kExitSignal = 3;

// Installs `handler` for SIGINT, SIGTERM and SIGHUP, except where the
// signal is ignored (nohup), which stays so, as rpict's sigdie leaves it.
void installInterruptHandler(void (*handler)(int));

// rpict's words for the signal: "Interrupt", "Terminate", "Hangup", else
// "signal N".
std::string interruptName(int signal_number);

}  // namespace engine
