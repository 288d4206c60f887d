// Outer coupling of the multigrid to the thermal / non-Newtonian factors and the asperity pressure
// (see outer_coupling.hpp).
#include "tribodyn/ehl/outer_coupling.hpp"

#include <algorithm>
#include <cmath>

#include "tribodyn/ehl/mixed.hpp"
#include "tribodyn/ehl/multigrid.hpp"
#include "tribodyn/errors.hpp"

namespace tribodyn::ehl {
namespace {
// The energy equation's iteration within one outer update (see OuterCoupling::update).
constexpr double kEnergyToleranceK = 0.01;       ///< largest temperature change of the last sweep [K]
constexpr double kEnergyRelativeTolerance = 0.01;  ///< ... or this fraction of the first sweep's change
constexpr int kMaxEnergySweeps = 30;
constexpr double kMinEnergyRelaxation = 1.0 / 8.0;  ///< floor of the temperature relaxation of a non-contracting sweep
}  // namespace

OuterCoupling::OuterCoupling(const PointContactInput& in, const SolverOptions& opt)
    : generalized_(in.thermal || in.non_newtonian),
      mixed_(in.mixed),
      th_{in.thermal, in.non_newtonian, in.points_across_film, in.solid_1, in.solid_2, opt.threads} {
    require(opt.threads >= 1 && opt.threads <= 64, "SolverOptions.threads: expected 1..64");
    if (mixed_) {
        require(opt.multigrid, "SolverOptions.multigrid: the mixed-lubrication solver needs multigrid = true");
        require(in.roughness.sigma_m > 0 && in.roughness.roughness_parameter > 0 && in.roughness.sigma_over_beta > 0,
                "PointContactInput.roughness: sigma_m, roughness_parameter and sigma_over_beta must be > 0");
    }
    if (active()) {
        require(opt.multigrid, "SolverOptions.multigrid: the thermal / non-Newtonian solver needs multigrid = true");
        require(in.points_across_film >= 3 && in.points_across_film <= 65 && in.points_across_film % 2 == 1,
                "PointContactInput.points_across_film: expected an odd number in 3..65 (Simpson's rule across the film)");
        require(in.solid_1.conductivity_W_mK > 0 && in.solid_2.conductivity_W_mK > 0 && in.solid_1.density_kg_m3 > 0 &&
                    in.solid_2.density_kg_m3 > 0 && in.solid_1.heat_capacity_J_kgK > 0 && in.solid_2.heat_capacity_J_kgK > 0,
                "PointContactInput.solid_1/solid_2: conductivity, density and heat capacity must be > 0");
    }
}

double OuterCoupling::update(std::vector<Level>& levels, const Scales& sc, const PointContactInput& in, double total_load) {
    Level& F = levels.back();
    if (generalized_) {
        update_generalized_factors(F, sc, in.fluid, in.speed_1_m_s, in.speed_2_m_s, th_, st_, relaxation_);
        if (in.thermal) {
            // The energy equation is converged for the current pressure and film (at most 30 sweeps): stopping
            // after a fixed few left the outer iteration to judge convergence on a lagging temperature. To 0.01 K,
            // or to 1 % of the first sweep's change when that is larger (how far the new P and H move the
            // temperature, which the next outer iteration moves again): measured on the thermal Ree-Eyring
            // 129^2 case (benchmarks/ehl/bench_ehl_thermal_eyring.cpp) 14 instead of 24 sweeps, film +2.4e-5,
            // temperature rise +3e-5 relative, the same outer iterations.
            double tolerance_K = kEnergyToleranceK, last_dT = INFINITY, relax_T = 1.0;
            for (int sweep = 0; sweep < kMaxEnergySweeps; ++sweep) {
                // The full (unrelaxed) change of the sweep: what the stop and the contraction test look at.
                const double dT = update_temperature(F, sc, in.fluid, in.speed_1_m_s, in.speed_2_m_s, th_, st_, relax_T) / relax_T;
                if (sweep == 0) tolerance_K = std::max(kEnergyToleranceK, kEnergyRelativeTolerance * dT);
                // A sweep that does not contract the change halves the temperature relaxation (the film columns
                // then move by that share of their change). Measured: 20 m/s, SRR 1.5, 129 x 113, second outer
                // iteration: changes of 320-420 K sweep after sweep, alternating between two hot spots (x = -0.14 a
                // and 0.70 a), then 1.8e4 K.
                if (dT > 0.8 * last_dT) relax_T = std::max(0.5 * relax_T, kMinEnergyRelaxation);
                last_dT = dT;
                if (dT < tolerance_K) break;
            }
            update_generalized_factors(F, sc, in.fluid, in.speed_1_m_s, in.speed_2_m_s, th_, st_, relaxation_);
        }
        for (std::size_t l = levels.size() - 1; l > 0; --l) {
            inject(levels[l], levels[l - 1], levels[l].eps_factor, levels[l - 1].eps_factor);
            inject(levels[l], levels[l - 1], levels[l].rho_factor, levels[l - 1].rho_factor);
            inject(levels[l], levels[l - 1], levels[l].eps_factor_slope, levels[l - 1].eps_factor_slope);
            inject(levels[l], levels[l - 1], levels[l].factor_P, levels[l - 1].factor_P);
        }
    }
    if (!mixed_) {
        F.load_rhs = total_load;
        return 0.0;
    }
    // Asperities carry part of the load (held fixed during the cycles, relaxed by 1/2). A warm start's first
    // update takes the Greenwood-Tripp pressure of its film in full: that film is near the converged one, and
    // the relaxed start from the neighbour's asperity pressure contracted by only ~0.6 per outer iteration
    // after the films had settled (the double-helical ring-planet root, load +2 %: 9 outer iterations, the
    // films settled in 2).
    const double relax = warm_ && iterations_ == 0 ? 1.0 : 0.5;
    const double change = update_asperity_pressure(F, sc, in.roughness, in.reduced_modulus_Pa, relax);
    double pa_sum = 0.0, pa_max = 0.0;
    for (double v : F.Pa) {
        pa_sum += v;
        pa_max = std::max(pa_max, v);
    }
    F.load_rhs = total_load - pa_sum * F.h * F.h;
    if (!(F.load_rhs > 0.0))
        throw SolverError("EHL mixed lubrication: the asperities carry the whole load (lambda far below 1); "
                          "the full-film solver cannot continue");
    for (std::size_t l = levels.size() - 1; l > 0; --l) inject(levels[l], levels[l - 1], levels[l].Pa, levels[l - 1].Pa);
    return pa_max > 0.0 ? change / pa_max : 0.0;
}

void OuterCoupling::start(double central, double minimum, const SolverOptions& cycle_options, bool warm) {
    omega_floor_ = cycle_options.omega_gauss_seidel / 8.0;
    warm_ = warm;
    prev_c_ = central;
    prev_m_ = minimum;
    last_dc_ = last_dm_ = 0.0;
    iterations_ = 0;
}

bool OuterCoupling::converged(double central, double minimum, double pa_change, double tolerance, SolverOptions& cycle_options) {
    const double dc = central - prev_c_, dm = minimum - prev_m_;
    ++iterations_;
    // Algebraic error from the change and its contraction (0.5 until two changes are known).
    auto error = [](double d, double d_last) {
        const double rho = d_last != 0.0 ? std::clamp(std::abs(d / d_last), 0.2, 0.9) : 0.5;
        return std::abs(d) * rho / (1.0 - rho);
    };
    auto period_two = [tolerance](double d, double d_last, double film) {
        return d * d_last < 0.0 && std::abs(d) > 0.5 * std::abs(d_last) && std::abs(d) > tolerance * std::abs(film);
    };
    // Thermal Ree-Eyring iterates with the energy equation from the first outer iteration. It used to start
    // isothermal (the energy equation then gave NaN temperatures on the Newtonian exit spike at 10 m/s,
    // before its shear heat was linearized, thermal.cpp) and switched on the energy equation once the films were
    // within 10 x the tolerance; at 20 m/s, SRR >= 1 the damped isothermal Eyring iteration met that test on
    // a transient state (P = 2.07 at x = -0.75 a after 9 outer iterations, 65 x 57, where its converged
    // maximum is 1.25) and the energy solve started from there diverged.
    const double tol = tolerance;
    bool done = error(dc, iterations_ > 1 ? last_dc_ : 0.0) < tol * std::abs(central) &&
                error(dm, iterations_ > 1 ? last_dm_ : 0.0) < tol * std::abs(minimum) &&
                pa_change <= tol;
    // A period-2 cycle that the damping at its floors does not remove is the multigrid's own limit cycle
    // (measured: isothermal SRR 1.5 at 2 m/s and thermal SRR 1 at 2 m/s repeat two states to 6 digits,
    // hc +-0.23 % and +-0.13 %, with w = 1/16 and omega = 0.075). Accepted when the two states differ by
    // less than 5 x the tolerance and the drift over two iterations is below the tolerance: the two states
    // then bound the algebraic error (about 0.2 %, below the 129^2 discretisation error of ~2 %).
    const bool floors = cycle_options.omega_gauss_seidel <= 1.001 * omega_floor_ && relaxation_ <= 1.0 / 16.0;
    if (!done && floors && iterations_ > 2 && dc * last_dc_ < 0.0 && dm * last_dm_ < 0.0 &&
        std::abs(dc) < 5.0 * tol * std::abs(central) && std::abs(dm) < 5.0 * tol * std::abs(minimum) &&
        std::abs(central - prev2_c_) < tol * std::abs(central) && std::abs(minimum - prev2_m_) < tol * std::abs(minimum) &&
        pa_change <= tol)
        done = true;
    // Measured (isothermal Ree-Eyring, SRR 1, 2 m/s, 129^2): the FAS cycles on frozen factors ran into a
    // limit cycle (hc +-15 %, load error +-1.5 %) at the default relaxation factors and converged
    // monotonically with them halved; so the cycles are damped first, the factor iteration second.
    if (iterations_ > 1 && (period_two(dc, last_dc_, central) || period_two(dm, last_dm_, minimum))) {
        if (cycle_options.omega_gauss_seidel > 1.001 * omega_floor_) {
            halve_relaxation_factors(cycle_options);  // both schemes (the x-line factors too)
        } else {
            relaxation_ = std::max(0.5 * relaxation_, 1.0 / 16.0);
        }
    }
    prev2_c_ = prev_c_;
    prev2_m_ = prev_m_;
    prev_c_ = central;
    prev_m_ = minimum;
    last_dc_ = dc;
    last_dm_ = dm;
    return done;
}

void OuterCoupling::fill_result(Level& F, const Scales& sc, const PointContactInput& in, PointContactResult& res) {
    const double ph = sc.hertz_pressure_Pa, dA = F.h * F.h * sc.length_m * sc.length_m;
    if (generalized_) {
        update_generalized_factors(F, sc, in.fluid, in.speed_1_m_s, in.speed_2_m_s, th_, st_);
        res.friction_force_N = res.heat_generated_W = 0.0;
        for (std::size_t k = 0; k < F.size(); ++k) {
            res.friction_force_N += st_.traction_Pa[k] * dA;
            res.heat_generated_W += st_.dissipation_W_m2[k] * dA;
        }
        res.friction_force_N = std::abs(res.friction_force_N);  // magnitude; it opposes the faster surface
        res.traction_Pa = st_.traction_Pa;
        if (in.thermal) {
            res.temperature_mid_K = st_.mid_K;
            res.temperature_surface_1_K = st_.surface_1_K;
            res.temperature_surface_2_K = st_.surface_2_K;
            res.max_temperature_rise_K = 0.0;
            for (double t : st_.T) res.max_temperature_rise_K = std::max(res.max_temperature_rise_K, t - in.fluid.temperature_K);
            const ThermalBalance b = thermal_energy_balance(F, sc, in.fluid, in.speed_1_m_s, in.speed_2_m_s, th_, st_);
            res.heat_compression_W = b.compression_W;
            res.heat_to_solid_1_W = b.to_solid_1_W;
            res.heat_to_solid_2_W = b.to_solid_2_W;
            res.heat_convected_W = b.convected_W;
            res.heat_sideways_W = b.sideways_W;
        }
    }
    if (mixed_) {
        tribology::Lubricant lub;
        lub.eyring_stress_Pa = in.fluid.eyring_stress_Pa;
        lub.pressure_shear_coefficient = in.asperity_shear_coefficient;
        asperity_totals(F, sc, in.roughness, lub, in.reduced_modulus_Pa, res.asperity_load_N, res.asperity_friction_N);
        res.asperity_load_share = res.asperity_load_N / in.load_N;
        res.asperity_pressure_Pa.resize(F.size());
        for (std::size_t k = 0; k < F.size(); ++k) res.asperity_pressure_Pa[k] = F.Pa[k] * ph;
        res.friction_force_N += res.asperity_friction_N;
        res.load_integral_N += res.asperity_load_N;  // fluid + asperity load
    }
    res.friction_coefficient = res.friction_force_N / in.load_N;
}

}  // namespace tribodyn::ehl
