#include "interrupts.hpp"

#include <csignal>
#include <string>

namespace tribodyn::app {

namespace {
volatile std::sig_atomic_t received = 0;

extern "C" void on_signal(int signal) {
    if (received != 0) {  // the second one: the default action, now
        std::signal(signal, SIG_DFL);
        std::raise(signal);
        return;
    }
    received = signal;
}
}  // namespace

Interrupted::Interrupted(int s)
    : std::runtime_error(s == SIGTERM ? "terminated (SIGTERM)" : "interrupted (SIGINT)"), signal(s) {}

void catch_interrupts() {
    std::signal(SIGINT, on_signal);
    std::signal(SIGTERM, on_signal);
}

void stop_if_interrupted() {
    if (received != 0) throw Interrupted(int(received));
}

}  // namespace tribodyn::app
