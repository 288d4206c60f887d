// Contact model along a path of contact (see contact_path.hpp).
#include "tribodyn/studies/contact_path.hpp"

#include <algorithm>
#include <sstream>
#include <thread>

#include "tribodyn/errors.hpp"
#include "tribodyn/studies/parallel_points.hpp"

namespace tribodyn::studies {
namespace {

std::string where(std::size_t i, const tribology::ContactConditions& c) {
    std::ostringstream os;
    os << "contact position " << i << " (load " << c.load_N << " N, Rx " << c.radius_x_m << " m, Ry " << c.radius_y_m
       << " m, u_m " << c.entrainment_speed_m_s << " m/s, u1 - u2 " << c.sliding_speed_m_s << " m/s): ";
    return os.str();
}

}  // namespace

std::vector<tribology::ContactResponse> evaluate_along_path(const tribology::ContactModel& model,
                                                            const std::vector<tribology::ContactConditions>& conditions,
                                                            unsigned threads,
                                                            const std::function<void(std::size_t, std::size_t)>& progress) {
    return evaluate_along_path(conditions, threads, [&](std::size_t i) { return model.evaluate(conditions[i]); }, progress);
}

std::vector<tribology::ContactResponse> evaluate_along_path(
    const std::vector<tribology::ContactConditions>& conditions, unsigned threads,
    const std::function<tribology::ContactResponse(std::size_t)>& evaluate,
    const std::function<void(std::size_t, std::size_t)>& progress) {
    if (threads == 0) threads = std::max(1u, std::thread::hardware_concurrency());
    std::vector<tribology::ContactResponse> out(conditions.size());
    std::function<void(std::size_t, std::size_t)> report;
    const std::size_t total = conditions.size();
    if (progress) report = [&](std::size_t, std::size_t done) { progress(done, total); };
    for_each_point(
        conditions.size(), threads,
        [&](std::size_t i) {
            try {
                out[i] = evaluate(i);
            } catch (const InputError& e) {
                throw InputError(where(i, conditions[i]) + e.what());
            } catch (const SolverError& e) {
                throw SolverError(where(i, conditions[i]) + e.what());
            }
        },
        report);
    return out;
}

}  // namespace tribodyn::studies
