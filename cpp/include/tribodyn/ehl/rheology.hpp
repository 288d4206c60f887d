#pragma once
// Lubricant rheology for the EHL solver: Roelands pressure-temperature viscosity, Dowson-Higginson
// density with thermal expansion, Ree-Eyring shear stress. SI units.
namespace tribodyn::ehl {

enum class ViscosityModel { Roelands, Barus };

/// Fluid description of the EHL solver (richer than tribology::Lubricant).
struct Fluid {
    ViscosityModel viscosity_model = ViscosityModel::Roelands;  ///< Barus: eta = eta0 exp(alpha p - beta (T - T0))
    double viscosity_Pa_s = 0.04;             ///< eta0 at p = 0, T = T0
    double pressure_viscosity_per_Pa = 2e-8;  ///< alpha: Roelands z is chosen so that d ln eta/dp = alpha at p = 0
    double roelands_p0_Pa = 1.96e8;           ///< Roelands reference pressure
    double roelands_S0 = 1.1;                 ///< Roelands temperature-viscosity index
    double temperature_K = 313.15;            ///< T0, inlet (bulk) temperature
    double density_kg_m3 = 870.0;             ///< rho0 at p = 0, T = T0
    bool compressible = true;                 ///< Dowson-Higginson density (else constant)
    double thermal_expansion_per_K = 6.5e-4;  ///< D in rho = rho_DH(p) (1 - D (T - T0))
    double temperature_viscosity_per_K = 0.03;  ///< beta of the Barus model (Roelands uses S0)
    double eyring_stress_Pa = 5e6;            ///< tau0 of the Ree-Eyring model
    double conductivity_W_mK = 0.13;
    double heat_capacity_J_kgK = 2000.0;

    /// Roelands pressure index z = alpha p0 / (ln eta0 + 9.67).
    double roelands_z() const;
};

/// Throws InputError naming the field when a property is out of range.
void validate(const Fluid& fluid);

/// Roelands: eta = eta0 exp{(ln eta0 + 9.67)[-1 + (1 + p/p0)^z ((T - 138)/(T0 - 138))^-S0]}.
/// Returns eta/eta0 (p clipped at 0 below).
double viscosity_ratio(const Fluid& fluid, double pressure_Pa, double temperature_K);
/// viscosity_ratio at one pressure for the n temperatures T[0..n) (the points across a film), into out[0..n).
void viscosity_ratios(const Fluid& fluid, double pressure_Pa, const double* temperature_K, int n, double* out);

/// Dowson-Higginson: rho/rho0 = (5.9e8 + 1.34 p)/(5.9e8 + p) (1 - D (T - T0)), or 1 if incompressible.
double density_ratio(const Fluid& fluid, double pressure_Pa, double temperature_K);

/// Isothermal rheology at T0 with the constants of the models precomputed (fast path of the solver).
/// Equal to viscosity_ratio / density_ratio at T = T0.
class IsothermalRheology {
public:
    explicit IsothermalRheology(const Fluid& fluid);
    double viscosity_ratio(double pressure_Pa) const;
    double density_ratio(double pressure_Pa) const {
        return compressible_ ? (5.9e8 + 1.34 * pressure_Pa) / (5.9e8 + pressure_Pa) : 1.0;
    }

private:
    bool barus_, compressible_;
    double alpha_, lnA_, z_, inv_p0_;
};

/// Ree-Eyring shear stress tau = tau0 asinh(eta gamma_dot / tau0) [Pa].
double eyring_shear_stress(double viscosity_Pa_s, double shear_rate_per_s, double eyring_stress_Pa);

}  // namespace tribodyn::ehl
