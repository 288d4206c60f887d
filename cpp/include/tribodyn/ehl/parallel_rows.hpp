#pragma once
// Rows of a grid on a few threads (issue 13: two threads inside one solve). Row j always runs on thread
// (j - begin) % threads and rows share nothing but read-only data, so the result does not depend on the
// thread count or the timing (bit-identical). The first exception (of the lowest row) is rethrown.
#include <algorithm>
#include <exception>
#include <thread>
#include <vector>

namespace tribodyn::ehl {

/// Calls row(j, t) for j in [begin, end) on `threads` threads (t: the thread's index, for per-thread scratch).
template <class Row>
void for_each_row(int begin, int end, int threads, const Row& row) {
    const int n = end - begin;
    threads = std::clamp(threads, 1, std::max(n, 1));
    if (threads == 1) {
        for (int j = begin; j < end; ++j) row(j, 0);
        return;
    }
    std::vector<std::exception_ptr> errors(static_cast<std::size_t>(n));
    auto work = [&](int t) {
        for (int j = begin + t; j < end; j += threads) try {
                row(j, t);
            } catch (...) {
                errors[static_cast<std::size_t>(j - begin)] = std::current_exception();
                return;
            }
    };
    std::vector<std::thread> pool;
    for (int t = 1; t < threads; ++t) pool.emplace_back(work, t);
    work(0);
    for (auto& th : pool) th.join();
    for (const auto& e : errors)
        if (e) std::rethrow_exception(e);
}

}  // namespace tribodyn::ehl
