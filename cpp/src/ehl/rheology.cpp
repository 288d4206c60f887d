// Lubricant rheology: Roelands (1966), Dowson & Higginson (1966), Ree-Eyring (Johnson & Tevaarwerk 1977).
#include "tribodyn/ehl/rheology.hpp"

#include <cmath>
#include <sstream>

#include "tribodyn/ehl/checks.hpp"
#include "tribodyn/errors.hpp"

namespace tribodyn::ehl {
namespace {
void check(bool ok, const char* field, double value, const char* expected) {
    check_field(ok, "Fluid", field, value, expected);
}
}  // namespace

double Fluid::roelands_z() const { return pressure_viscosity_per_Pa * roelands_p0_Pa / (std::log(viscosity_Pa_s) + 9.67); }

void validate(const Fluid& f) {
    check(f.viscosity_Pa_s > 1e-6 && f.viscosity_Pa_s < 1e4, "viscosity_Pa_s", f.viscosity_Pa_s,
          "a viscosity in (1e-6, 1e4) Pa s (Roelands needs ln eta0 + 9.67 > 0)");
    check(f.pressure_viscosity_per_Pa >= 0 && f.pressure_viscosity_per_Pa < 1e-7, "pressure_viscosity_per_Pa",
          f.pressure_viscosity_per_Pa, "alpha in [0, 1e-7) 1/Pa");
    check(f.roelands_p0_Pa > 0, "roelands_p0_Pa", f.roelands_p0_Pa, "> 0");
    check(f.roelands_S0 >= 0 && f.roelands_S0 < 10, "roelands_S0", f.roelands_S0, "in [0, 10)");
    check(f.temperature_K > 150 && f.temperature_K < 800, "temperature_K", f.temperature_K, "in (150, 800) K");
    check(f.density_kg_m3 > 0, "density_kg_m3", f.density_kg_m3, "> 0");
    check(f.thermal_expansion_per_K >= 0 && f.thermal_expansion_per_K < 1e-2, "thermal_expansion_per_K",
          f.thermal_expansion_per_K, "in [0, 1e-2) 1/K");
    check(f.temperature_viscosity_per_K >= 0 && f.temperature_viscosity_per_K < 1, "temperature_viscosity_per_K",
          f.temperature_viscosity_per_K, "in [0, 1) 1/K");
    check(f.eyring_stress_Pa > 0, "eyring_stress_Pa", f.eyring_stress_Pa, "> 0");
    check(f.conductivity_W_mK > 0, "conductivity_W_mK", f.conductivity_W_mK, "> 0");
    check(f.heat_capacity_J_kgK > 0, "heat_capacity_J_kgK", f.heat_capacity_J_kgK, "> 0");
}

double viscosity_ratio(const Fluid& f, double p, double T) {
    double r;
    viscosity_ratios(f, p, &T, 1, &r);
    return r;
}

void viscosity_ratios(const Fluid& f, double p, const double* T, int n, double* out) {
    const double pp = p > 0.0 ? p : 0.0;
    if (f.viscosity_model == ViscosityModel::Barus) {
        for (int k = 0; k < n; ++k)
            out[k] = std::exp(f.pressure_viscosity_per_Pa * pp - f.temperature_viscosity_per_K * (T[k] - f.temperature_K));
        return;
    }
    // The pressure term is shared by the n temperatures (one pow instead of n, and the constants once).
    const double lnA = std::log(f.viscosity_Pa_s) + 9.67;
    const double pressure = std::pow(1.0 + pp / f.roelands_p0_Pa, f.roelands_z());
    for (int k = 0; k < n; ++k) {
        const double thermal = std::pow((T[k] - 138.0) / (f.temperature_K - 138.0), -f.roelands_S0);
        out[k] = std::exp(lnA * (-1.0 + pressure * thermal));
    }
}

double density_ratio(const Fluid& f, double p, double T) {
    if (!f.compressible) return 1.0;
    const double pp = p > 0.0 ? p : 0.0;
    return (5.9e8 + 1.34 * pp) / (5.9e8 + pp) * (1.0 - f.thermal_expansion_per_K * (T - f.temperature_K));
}

IsothermalRheology::IsothermalRheology(const Fluid& f)
    : barus_(f.viscosity_model == ViscosityModel::Barus),
      compressible_(f.compressible),
      alpha_(f.pressure_viscosity_per_Pa),
      lnA_(std::log(f.viscosity_Pa_s) + 9.67),
      z_(f.roelands_z()),
      inv_p0_(1.0 / f.roelands_p0_Pa) {}

double IsothermalRheology::viscosity_ratio(double p) const {
    if (p <= 0.0) return 1.0;
    if (barus_) return std::exp(alpha_ * p);
    return std::exp(lnA_ * (std::exp(z_ * std::log1p(p * inv_p0_)) - 1.0));
}

double eyring_shear_stress(double eta, double rate, double tau0) { return tau0 * std::asinh(eta * rate / tau0); }

}  // namespace tribodyn::ehl
