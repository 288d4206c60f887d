// Each study's summary, the counterpart of python/tribodyn/summary.py function by function (same rows,
// same warnings, same thresholds): test_app_summary.py runs both front ends and compares the text.
#include "summary.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <stdexcept>

#include "summary_format.hpp"

namespace tribodyn::app {

namespace {
using studies::ArrayType;
using studies::ResultArray;
using studies::ResultSet;
using summary::num;

constexpr double kKmh = 1.0 / 3.6;   // m/s per km/h, as tribodyn.analysis.KMH
// summary.py: CLAMPED_WARNING_FRACTION, GRID_CHANGE_WARNING_FRACTION; analysis.py: the inefficiency speeds.
constexpr double kClampedWarningFraction = 0.05;
constexpr double kGridChangeWarningFraction = 0.01;
constexpr double kInefficiencySpeedsKmh[] = {20.0, 100.0};
// summary.py: the pressure integral may differ from the load by this share, the asperities carry this much.
constexpr double kLoadIntegralTolerance = 1e-3;
constexpr double kAsperityShareWarning = 0.5;

const ResultArray* find(const ResultSet& s, const std::string& name) {
    for (const auto& a : s.arrays())
        if (a.name == name) return &a;
    return nullptr;
}

const ResultArray& get(const ResultSet& s, const std::string& name) {
    if (const ResultArray* a = find(s, name)) return *a;
    throw std::logic_error("summary: the results have no " + name);
}

/// The values as doubles (integers and flags converted).
std::vector<double> values(const ResultArray& a) {
    if (a.type == ArrayType::Double) return a.values;
    return {a.integers.begin(), a.integers.end()};
}

const studies::ResultAttribute* attribute(const ResultSet& s, const std::string& name) {
    for (const auto& a : s.attributes())
        if (a.name == name) return &a;
    return nullptr;
}

std::string text_attribute(const ResultSet& s, const std::string& name, const std::string& otherwise = "") {
    const auto* a = attribute(s, name);
    return a && a->type == ArrayType::String ? a->text : otherwise;
}

double number_attribute(const ResultSet& s, const std::string& name) {
    const auto* a = attribute(s, name);
    if (!a) return NAN;
    return a->type == ArrayType::Double ? a->number : a->type == ArrayType::Int64 ? double(a->integer) : NAN;
}

struct Summary {
    std::string table;
    std::vector<std::string> notes;
};

// ---- planetary_hev (summary.planetary_summary over analysis.summary_table of every mesh) ----

/// analysis._fmt_ranges of the runs of flagged speeds (speeds in sweep order).
std::string ranges(const std::vector<double>& speeds, const std::vector<bool>& flags) {
    std::string out;
    for (std::size_t i = 0; i < flags.size(); ++i) {
        if (!flags[i] || (i > 0 && flags[i - 1])) continue;
        std::size_t j = i;
        while (j + 1 < flags.size() && flags[j + 1]) ++j;
        const std::string a = summary::format(speeds[i] / kKmh, ".0f"), b = summary::format(speeds[j] / kKmh, ".0f");
        out += (out.empty() ? "" : ", ") + (i == j ? a : a + "-" + b);
    }
    return out.empty() ? "none" : out;
}

Summary planetary(const ResultSet& s) {
    const auto& modes = get(s, "mode").strings;
    const auto& meshes = get(s, "mesh").strings;
    const std::vector<double> unsorted = values(get(s, "vehicle_speed"));
    const std::size_t nv = unsorted.size(), nk = meshes.size();
    std::vector<std::size_t> order(nv);   // ds.sortby("vehicle_speed")
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(), [&](auto a, auto b) { return unsorted[a] < unsorted[b]; });
    std::vector<double> speeds;
    for (auto i : order) speeds.push_back(unsorted[i]);
    // (mode, vehicle_speed[, mesh]) arrays along the sorted speeds of one mode (and mesh).
    auto along = [&](const char* name, std::size_t m, long k) -> std::vector<double> {
        const ResultArray* a = find(s, name);
        if (!a) return std::vector<double>(nv, NAN);
        const std::vector<double> v = values(*a);
        std::vector<double> out;
        for (auto i : order) out.push_back(k < 0 ? v[m * nv + i] : v[(m * nv + i) * nk + std::size_t(k)]);
        return out;
    };
    auto nearest = [&](double speed) {   // analysis.nearest_speed on the sorted speeds (-1: none)
        std::vector<double> distance;
        for (double v : speeds) distance.push_back(std::abs(v - speed));
        return summary::nanargmin(distance);
    };
    Summary out;
    std::vector<std::vector<std::string>> rows;
    for (std::size_t k = 0; k < nk; ++k) {
        const std::string& mesh = meshes[k];
        for (std::size_t m = 0; m < modes.size(); ++m) {
            const auto dmax = along("dte_max", m, long(k)), dmin = along("dte_min", m, long(k));
            std::vector<double> p2p;
            for (std::size_t i = 0; i < nv; ++i) p2p.push_back(dmax[i] - dmin[i]);
            const long worst = summary::nanargmax(p2p);
            const auto flag = [&](const char* name, double below) {
                std::vector<bool> f;
                const auto v = find(s, name) ? along(name, m, long(k)) : std::vector<double>{};
                for (std::size_t i = 0; i < nv; ++i) f.push_back(v.empty() ? dmin[i] < below : v[i] != 0.0);
                return f;
            };
            const std::string separation = ranges(speeds, flag("separation", 0.0));
            const std::string back = ranges(speeds, flag("double_sided_impact", -number_attribute(s, "backlash")));
            const auto film = along("film_min", m, long(k));
            const long thinnest = summary::nanargmin(film);
            const auto inefficiency = along("inefficiency", m, -1);
            std::string ineff;
            for (double kmh : kInefficiencySpeedsKmh) {
                const long i = nearest(kmh * kKmh);
                ineff += (ineff.empty() ? "" : " / ") + num(i < 0 ? NAN : inefficiency[std::size_t(i)], 100, ".2f");
            }
            rows.push_back({modes[m], mesh,
                            num(worst < 0 ? NAN : p2p[worst], 1e6, ".2f") + " (" +
                                num(worst < 0 ? NAN : speeds[worst], 3.6, ".0f") + ")",
                            separation, back,
                            num(thinnest < 0 ? NAN : film[thinnest], 1e6, ".3f") + " (" +
                                num(thinnest < 0 ? NAN : speeds[thinnest], 3.6, ".0f") + ")",
                            ineff});
            if (separation != "none")
                out.notes.push_back("tooth separation on " + mesh + " (" + modes[m] + ") at " + separation + " km/h");
            if (back != "none")
                out.notes.push_back("back-flank (double-sided) impacts on " + mesh + " (" + modes[m] + ") at " + back + " km/h");
        }
    }
    if (find(s, "viscous_clamped_fraction"))
        for (std::size_t m = 0; m < modes.size(); ++m) {
            const double share = summary::nanmean(along("viscous_clamped_fraction", m, -1));
            if (share > kClampedWarningFraction)
                out.notes.push_back("Evans-Johnson viscous friction clamped at zero in " + summary::format(share * 100, ".0f") +
                                    " % of the " + modes[m] +
                                    " samples (light loads, outside the regression's range: the largest uncertainty of "
                                    "the friction; docs/planetary_model.md)");
        }
    if (const ResultArray* a = find(s, "dte_max")) {
        std::size_t failed = 0;
        for (std::size_t p = 0; p < modes.size() * nv; ++p)
            failed += std::any_of(a->values.begin() + long(p * nk), a->values.begin() + long((p + 1) * nk),
                                  [](double x) { return std::isnan(x); });
        if (failed) out.notes.push_back(std::to_string(failed) + " point(s) have no results (NaN)");
    }
    out.table = summary::table({"mode", "mesh", "max DTE p-p µm (km/h)", "separation km/h", "back-flank km/h",
                                "min film µm (km/h)", "inefficiency 20/100 km/h %"},
                               rows);
    return out;
}

// ---- hypoid (summary.hypoid_summary) ----

Summary hypoid(const ResultSet& s) {
    const auto dte = values(get(s, "dte")), efficiency = values(get(s, "efficiency"));
    std::vector<std::vector<std::string>> rows{
        {"DTE peak-to-peak", num(summary::nanmax(dte) - summary::nanmin(dte), 1e6, ".2f") + " µm"},
        {"lowest film (pairs in contact)", num(summary::nanmin(values(get(s, "film_minimum"))), 1e6, ".3f") + " µm"},
        {"mesh efficiency (mean, lowest)", num(summary::nanmean(efficiency), 100, ".2f") + " %, " +
                                               num(summary::nanmin(efficiency), 100, ".2f") + " %"},
        {"friction power loss (mean)", num(summary::nanmean(values(get(s, "total_power_loss"))), 1, ".1f") + " W"}};
    const std::vector<std::string> dofs = find(s, "dof") ? get(s, "dof").strings : std::vector<std::string>{};
    const std::size_t nd = dofs.size(), d = std::size_t(std::find(dofs.begin(), dofs.end(), "gear_x") - dofs.begin());
    if (text_attribute(s, "model_type") != "torsional" && find(s, "bearing_force") && d < nd) {
        const auto force = values(get(s, "bearing_force"));   // (time, dof)
        std::vector<double> magnitude;
        for (std::size_t i = 0; i * nd < force.size(); ++i) magnitude.push_back(std::abs(force[i * nd + d]));
        rows.insert(rows.begin() + 1, {"gear bearing force x (max |F|)", num(summary::nanmax(magnitude), 1, ".0f") + " N"});
    }
    Summary out;
    if (number_attribute(s, "teeth_separated") != 0 && !std::isnan(number_attribute(s, "teeth_separated"))) {
        const auto time = values(get(s, "time"));
        std::vector<double> apart;
        for (std::size_t i = 0; i < dte.size(); ++i)
            if (dte[i] < 0) apart.push_back(time[i]);
        out.notes.push_back(apart.empty() ? "teeth separated (DTE < 0)"
                                          : "teeth separated (DTE < 0) between t = " +
                                                summary::format(*std::min_element(apart.begin(), apart.end()), ".3f") +
                                                " s and " +
                                                summary::format(*std::max_element(apart.begin(), apart.end()), ".3f") + " s");
    }
    if (number_attribute(s, "back_flank_contact") != 0 && !std::isnan(number_attribute(s, "back_flank_contact")))
        out.notes.push_back("back-flank contact (DTE < -backlash)");
    out.table = summary::table({"result", "value"}, rows);
    return out;
}

// ---- ehl_contact (summary.ehl_contact_summary) ----

Summary ehl_contact(const ResultSet& s) {
    std::map<std::string, std::vector<double>> v;
    for (const char* name : {"normal_load", "mean_speed", "slide_roll_ratio", "central_film", "minimum_film",
                             "hamrock_dowson_central_film", "max_pressure", "friction_coefficient", "load_integral",
                             "asperity_load_share", "grid_change_central"})
        if (const ResultArray* a = find(s, name)) v[name] = values(*a);
    const std::size_t n = s.size_of("point");
    auto at = [&](const char* name, std::size_t i) { return v.count(name) ? v[name][i] : NAN; };
    Summary out;
    std::vector<std::vector<std::string>> rows;
    for (std::size_t i = 0; i < n; ++i) {
        rows.push_back({std::to_string(i), num(at("normal_load", i), 1, ".4g"), num(at("mean_speed", i), 1, ".3g"),
                        num(at("slide_roll_ratio", i), 1, ".3g"), num(at("central_film", i), 1e9, ".1f"),
                        num(at("minimum_film", i), 1e9, ".1f"), num(at("hamrock_dowson_central_film", i), 1e9, ".1f"),
                        num(at("max_pressure", i), 1e-9, ".3f"), num(at("friction_coefficient", i), 1, ".4f")});
        const double load = at("normal_load", i), integral = at("load_integral", i);
        const std::string point = "point " + std::to_string(i) + ": ";
        if (load > 0 && std::abs(integral - load) > kLoadIntegralTolerance * load)
            out.notes.push_back(point + "pressure integral " + summary::format(integral, ".5g") + " N differs from the load " +
                                summary::format(load, ".5g") + " N by " +
                                summary::format(std::abs(integral - load) / load * 100, ".2f") + " %");
        if (at("asperity_load_share", i) > kAsperityShareWarning)
            out.notes.push_back(point + "asperities carry " + summary::format(at("asperity_load_share", i) * 100, ".0f") +
                                " % of the load");
        const double change = std::abs(at("grid_change_central", i));
        if (change > kGridChangeWarningFraction)
            out.notes.push_back(point + "the central film changed " + summary::format(change * 100, ".1f") +
                                " % from the next coarser grid (grid-convergence estimate)");
    }
    out.table = summary::table({"point", "load N", "u_m m/s", "SRR", "h_c nm", "h_min nm", "h_c HD nm", "p_max GPa", "μ"}, rows);
    return out;
}

// ---- double_helical_planetary (summary.double_helical_summary) ----

Summary double_helical(const ResultSet& s) {
    const char* types[] = {"sun_planet", "ring_planet"};
    const double speed0 = number_attribute(s, "nominal_input_speed_rad_s");
    const double torque0 = number_attribute(s, "nominal_input_torque_N_m");
    std::vector<std::vector<std::string>> rows;
    auto row = [&](const std::string& label, double speed, double torque, auto amplitude, double mu, long long iterations) {
        std::vector<std::string> r{label, num(speed, 1, ".5g"), num(torque, 1, ".5g")};
        for (const char* t : types) r.push_back(num(amplitude(t, "displacement_amplitude"), 1e6, ".3f"));
        for (const char* t : types) r.push_back(num(amplitude(t, "acceleration_amplitude"), 1, ".1f"));
        r.push_back(num(mu, 1, ".4f"));
        r.push_back(std::to_string(iterations));
        rows.push_back(r);
    };
    if (const ResultArray* history = find(s, "iteration_mean_friction"); history && !history->values.empty())
        row("nominal", speed0, torque0,
            [&](const char* t, const char* k) { return number_attribute(s, std::string("nominal_") + t + "_" + k); },
            history->values.back(), (long long)history->values.size());
    for (const std::string dim : {"speed", "torque"}) {
        const std::string prefix = dim + "_sweep_";
        const ResultArray* axis = find(s, dim);
        if (!axis || !find(s, prefix + "iterations")) continue;
        const auto mu = values(get(s, prefix + "mean_friction_coefficient"));
        const auto iterations = values(get(s, prefix + "iterations"));
        for (std::size_t i = 0; i < axis->values.size(); ++i) {
            const double x = axis->values[i];
            row(dim + " sweep " + std::to_string(i), dim == "speed" ? x : speed0, dim == "torque" ? x : torque0,
                [&](const char* t, const char* k) { return values(get(s, prefix + t + "_" + k))[i]; }, mu[i],
                (long long)iterations[i]);
        }
    }
    Summary out;
    out.table = summary::table({"point", "speed rad/s", "torque N m", "sun-planet DTE amp. µm", "ring-planet DTE amp. µm",
                                "sun-planet acc. m/s²", "ring-planet acc. m/s²", "mean μ", "iterations"},
                               rows);
    return out;
}
}  // namespace

std::string summary_report(const ResultSet& results) {
    const std::string study = text_attribute(results, "study", "planetary_hev");
    Summary s;
    if (study == "planetary_hev") s = planetary(results);
    else if (study == "hypoid") s = hypoid(results);
    else if (study == "ehl_contact") s = ehl_contact(results);
    else if (study == "double_helical_planetary") s = double_helical(results);
    else return "";
    const std::string title = text_attribute(results, "title");
    std::string out = "summary" + (title.empty() ? "" : ": " + title) + "\n" + s.table;
    for (const auto& n : s.notes) out += "\nwarning: " + n;
    return out;
}

}  // namespace tribodyn::app
