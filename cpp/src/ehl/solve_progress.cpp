// Fraction done of an EHL solve from its cycle records (a progress-bar estimate).
#include "tribodyn/ehl/solve_progress.hpp"

#include <algorithm>
#include <cmath>

namespace tribodyn::ehl {

double ProgressEstimate::isothermal_fraction(const SolveProgress& p) {
    const int finest = p.levels - 1;
    const double cost = std::pow(4.0, p.level - finest);
    // The coarsest grid's settling blocks are 10 sweeps, about three cycles' worth of sweeps there.
    done_ += p.level == 0 && finest > 0 ? 3.0 * cost : cost;
    double remaining = 0.0;
    if (p.level < finest) {
        for (int l = p.level + 1; l < finest; ++l) remaining += 2.0 * std::pow(4.0, l - finest);
        remaining += 8.0;
    } else {
        const double rho = p.level == last_level_ && last_residual_ > 0
                               ? std::clamp(p.residual / last_residual_, 0.1, 0.95)
                               : 0.5;
        double cycles = 1.0;
        if (p.residual > p.target && p.target > 0)
            cycles = std::ceil(std::log(p.target / p.residual) / std::log(rho));
        remaining = std::clamp(cycles, 1.0, std::max(1.0, double(max_cycles_ - p.cycle)));
    }
    last_level_ = p.level;
    last_residual_ = p.residual;
    return done_ / (done_ + remaining);
}

SolveProgress ProgressEstimate::update(SolveProgress p) {
    double f = 0.0;
    if (p.outer_iteration == 0) {
        f = isothermal_fraction(p);
        if (outer_) f *= 0.15;
    } else {
        const double iterations = p.outer_iteration - 1 + std::min(p.cycle, 3) / 3.0;
        f = 0.15 + 0.85 * (1.0 - std::exp(-iterations / 6.0));
    }
    fraction_ = std::max(fraction_, std::min(f, 0.99));
    p.fraction = fraction_;
    return p;
}

}  // namespace tribodyn::ehl
