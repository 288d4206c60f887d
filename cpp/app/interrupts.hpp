#pragma once
// Ctrl-C (SIGINT) and SIGTERM during a run: the handler only records the signal; the run stops at its next
// check (every progress report: about every 1 % of a hypoid transient, every finished point of a sweep, and
// before each planetary point starts) by throwing Interrupted, so nothing is half-written and tribodyn-run
// exits 130 / 143. A second signal before a check ends the process at once (the default action).
#include <stdexcept>

namespace tribodyn::app {

struct Interrupted : std::runtime_error {
    explicit Interrupted(int signal);
    int signal;
    int exit_code() const { return 128 + signal; }
};

/// Installs the handlers for SIGINT and SIGTERM.
void catch_interrupts();
/// Throws Interrupted if a signal arrived since catch_interrupts().
void stop_if_interrupted();

}  // namespace tribodyn::app
