#pragma once
// Progress of a run on stderr with the elapsed time and an ETA: one line rewritten in place on a terminal,
// else (a log, CI) a line every `step_percent` per cent; nothing when quiet. set() is not thread-safe:
// the study runners call their progress callbacks under a lock.
#include <chrono>
#include <string>

namespace tribodyn::app {

class Progress {
public:
    Progress(std::string what, std::string unit, double total, bool quiet, double step_percent = 5.0);
    /// Absolute progress in the unit of total (points done, seconds simulated); throws Interrupted after
    /// Ctrl-C or SIGTERM (interrupts.hpp).
    void set(double done);

private:
    std::string what_, unit_;
    double total_, step_, next_line_;
    bool quiet_, terminal_;
    std::chrono::steady_clock::time_point start_;
};

}  // namespace tribodyn::app
