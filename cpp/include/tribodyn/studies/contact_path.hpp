#pragma once
// A contact model evaluated at the sampled positions of a tooth pair's path of contact (or any list of
// contact conditions): the step of the coupled iteration that turns the dynamics' loads and speeds into
// films and friction. The positions are independent and run on a few threads.
#include <cstddef>
#include <functional>
#include <vector>

#include "tribodyn/tribology/contact_model.hpp"

namespace tribodyn::studies {

/// One response per condition, in order, on up to `threads` threads (0: all cores). An InputError /
/// SolverError is rethrown with the failing position's index and conditions prefixed (the lowest failing
/// index, whatever the thread count). progress(done, total) runs under a lock after each position.
std::vector<tribology::ContactResponse> evaluate_along_path(
    const tribology::ContactModel& model, const std::vector<tribology::ContactConditions>& conditions,
    unsigned threads, const std::function<void(std::size_t, std::size_t)>& progress = {});

/// The same with a per-position evaluation: evaluate(i) is the response at conditions[i] (e.g. a model with a gap
/// profile of its own at each position); the conditions name a failing position.
std::vector<tribology::ContactResponse> evaluate_along_path(
    const std::vector<tribology::ContactConditions>& conditions, unsigned threads,
    const std::function<tribology::ContactResponse(std::size_t)>& evaluate,
    const std::function<void(std::size_t, std::size_t)>& progress = {});

}  // namespace tribodyn::studies
