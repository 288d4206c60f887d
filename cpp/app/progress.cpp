#include "progress.hpp"

#include "interrupts.hpp"

#include <unistd.h>

#include <cmath>
#include <cstdio>

namespace tribodyn::app {

namespace {
std::string duration(double s) {
    const long n = std::lround(s);
    char buf[32];
    if (n >= 60) std::snprintf(buf, sizeof buf, "%ld min %02ld s", n / 60, n % 60);
    else std::snprintf(buf, sizeof buf, "%ld s", n);
    return buf;
}
}  // namespace

Progress::Progress(std::string what, std::string unit, double total, bool quiet, double step_percent)
    : what_(std::move(what)), unit_(std::move(unit)), total_(total), step_(step_percent), next_line_(step_percent),
      quiet_(quiet), terminal_(::isatty(STDERR_FILENO) == 1), start_(std::chrono::steady_clock::now()) {}

void Progress::set(double done) {
    stop_if_interrupted();  // a report is a safe point to stop at (quiet or not)
    if (quiet_) return;
    const double percent = total_ > 0 ? 100.0 * done / total_ : 100.0;
    const bool finished = done >= total_;
    if (!terminal_) {
        if (percent < next_line_) return;
        while (next_line_ <= percent) next_line_ += step_;
    }
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    const bool whole = std::floor(total_) == total_;
    char amount[64];
    // Whole units (points) may be done in part (the running solves' fractions): done in 3 digits then.
    std::snprintf(amount, sizeof amount, whole ? (std::floor(done) == done ? "%.0f/%.0f" : "%.2f/%.0f") : "%.3g/%.3g",
                  done, total_);
    std::string line = what_ + ": " + std::to_string(std::lround(percent)) + " % (" + amount + " " + unit_ + "), " +
                       duration(elapsed) + " elapsed";
    if (!finished && done > 0) line += ", ETA " + duration(elapsed * (total_ - done) / done);
    if (terminal_) std::fprintf(stderr, "\r%s\033[K%s", line.c_str(), finished ? "\n" : "");
    else std::fprintf(stderr, "%s\n", line.c_str());
    std::fflush(stderr);
}

}  // namespace tribodyn::app
