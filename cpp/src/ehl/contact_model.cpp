// The numerical EHL point contact behind the ContactModel interface, with its warm-start store (see
// contact_model.hpp).
#include "tribodyn/ehl/contact_model.hpp"

#include <algorithm>
#include <cmath>

#include "tribodyn/ehl/grid.hpp"
#include "tribodyn/errors.hpp"

namespace tribodyn::ehl {

void AxisGapProfile::validate() const {
    require(s_m.size() >= 2 && gap_m.size() == s_m.size(),
            "AxisGapProfile: expected s_m (>= 2 nodes) and gap_m of the same length, got " + std::to_string(s_m.size()) +
                " and " + std::to_string(gap_m.size()));
    for (std::size_t i = 0; i < s_m.size(); ++i) {
        require(std::isfinite(s_m[i]) && std::isfinite(gap_m[i]), "AxisGapProfile.s_m / gap_m: expected finite values [m]");
        require(i == 0 || s_m[i] > s_m[i - 1], "AxisGapProfile.s_m: expected increasing values [m]");
    }
}

double AxisGapProfile::at(double s) const {
    if (s <= s_m.front()) return gap_m.front();
    if (s >= s_m.back()) return gap_m.back();
    const std::size_t i = static_cast<std::size_t>(std::upper_bound(s_m.begin(), s_m.end(), s) - s_m.begin());
    const double t = (s - s_m[i - 1]) / (s_m[i] - s_m[i - 1]);
    return (1 - t) * gap_m[i - 1] + t * gap_m[i];
}

namespace {
/// The ridge gap(x cos(theta) - y sin(theta)) on a rectangle covering the solver's domain of `in` and one Hertz
/// half-width (and one coarse spacing in y) beyond (zero outside the SurfaceProfile's rectangle does not reach the grids).
SurfaceProfile ridge_profile(const PointContactInput& in, const GridOptions& grid, const AxisGapProfile& gap) {
    const Scales sc = make_scales(in);
    double x_min, x_max, y_half;
    domain_extent(sc, grid, x_min, x_max, y_half);
    const double l = sc.length_m;
    // the grids cover [x_min, x_max] and y up to y_half + one coarse spacing (<= (x_max - x_min) / coarse_intervals_x)
    const double y_margin = 1 + (x_max - x_min) / std::max(grid.coarse_intervals_x, 1);
    const double x0 = (x_min - 1) * l, x1 = (x_max + 1) * l, y1 = (y_half + y_margin) * l;
    const double step = std::max(l / 32, std::max(x1 - x0, 2 * y1) / 2048);
    const auto nodes = [step](double a, double b) {
        const std::size_t n = static_cast<std::size_t>(std::ceil((b - a) / step)) + 1;
        std::vector<double> v(n);
        for (std::size_t i = 0; i < n; ++i) v[i] = a + (b - a) * static_cast<double>(i) / static_cast<double>(n - 1);
        return v;
    };
    SurfaceProfile p;
    p.x_m = nodes(x0, x1);
    p.y_m = nodes(-y1, y1);
    const double c = std::cos(in.entrainment_angle_rad), s = std::sin(in.entrainment_angle_rad);
    p.gap_m.reserve(p.x_m.size() * p.y_m.size());
    for (double y : p.y_m)
        for (double x : p.x_m) p.gap_m.push_back(gap.at(x * c - y * s));
    return p;
}
}  // namespace

namespace {
void validate_warm_start(const WarmStartOptions& w) {
    require(w.max_load_change > 0 && w.max_radius_change > 0 && w.max_speed_change > 0 && w.max_sliding_change > 0 &&
                w.max_angle_change_rad > 0,
            "WarmStartOptions.max_*_change: expected limits > 0");
    require(w.capacity >= 1, "WarmStartOptions.capacity: expected >= 1");
}
}  // namespace

NumericalPointContact::NumericalPointContact(PointContactInput base, GridOptions grid, SolverOptions options,
                                             WarmStartOptions warm_start)
    : base_(std::move(base)), grid_(grid), options_(options), warm_(warm_start) {
    validate(base_.fluid);
    require(base_.reduced_modulus_Pa > 0, "PointContactInput.reduced_modulus_Pa: expected E' > 0 [Pa]");
    validate_warm_start(warm_);
}

void NumericalPointContact::set_warm_start_options(const WarmStartOptions& options) {
    validate_warm_start(options);
    std::lock_guard<std::mutex> lock(mutex_);
    warm_ = options;
    if (!warm_.enabled) entries_.clear();
}

NumericalPointContact::NumericalPointContact(const NumericalPointContact& o)
    : base_(o.base_), grid_(o.grid_), options_(o.options_), warm_(o.warm_) {
    std::lock_guard<std::mutex> lock(o.mutex_);
    entries_ = o.entries_;
    clock_ = o.clock_;
    stats_ = o.stats_;
}

PointContactInput NumericalPointContact::input_for(const tribology::ContactConditions& c, const AxisGapProfile& gap) const {
    require(std::isfinite(c.radius_y_m), "ContactConditions.radius_y_m: the numerical EHL solver is a point-contact "
                                         "model and needs a finite Ry [m]");
    require(c.entrainment_speed_m_s > 0 && std::isfinite(c.entrainment_speed_m_s),
            "ContactConditions.entrainment_speed_m_s: the numerical EHL solver needs entrainment u_m > 0 [m/s]");
    require(std::isfinite(c.sliding_speed_m_s), "ContactConditions.sliding_speed_m_s: expected a finite speed [m/s]");
    PointContactInput in = base_;
    in.load_N = c.load_N;
    in.radius_x_m = c.radius_x_m;
    in.radius_y_m = c.radius_y_m;
    in.entrainment_angle_rad = c.entrainment_angle_rad;
    in.speed_1_m_s = c.entrainment_speed_m_s + 0.5 * c.sliding_speed_m_s;
    in.speed_2_m_s = c.entrainment_speed_m_s - 0.5 * c.sliding_speed_m_s;
    if (!gap.empty()) {
        gap.validate();
        require(base_.profile.empty(), "AxisGapProfile: the contact model's input has a surface profile of its own; "
                                       "expected one of the two");
        in.profile = ridge_profile(in, grid_, gap);
    }
    return in;
}

double NumericalPointContact::distance(const tribology::ContactConditions& c, const tribology::ContactConditions& e) const {
    auto log_change = [](double a, double b) { return a > 0 && b > 0 ? std::abs(std::log(a / b)) : INFINITY; };
    return std::max({log_change(c.load_N, e.load_N) / warm_.max_load_change,
                     log_change(c.radius_x_m, e.radius_x_m) / warm_.max_radius_change,
                     log_change(c.radius_y_m, e.radius_y_m) / warm_.max_radius_change,
                     log_change(c.entrainment_speed_m_s, e.entrainment_speed_m_s) / warm_.max_speed_change,
                     std::abs(c.sliding_speed_m_s - e.sliding_speed_m_s) / c.entrainment_speed_m_s / warm_.max_sliding_change,
                     std::abs(c.entrainment_angle_rad - e.entrainment_angle_rad) / warm_.max_angle_change_rad});
}

namespace {
/// The same tooth contact at another load: radii, speeds and entrainment angle equal (to rounding).
bool same_contact(const tribology::ContactConditions& a, const tribology::ContactConditions& b) {
    const auto equal = [](double x, double y) { return std::abs(x - y) <= 1e-12 * std::max(std::abs(x), std::abs(y)); };
    return equal(a.radius_x_m, b.radius_x_m) && equal(a.radius_y_m, b.radius_y_m) &&
           equal(a.entrainment_speed_m_s, b.entrainment_speed_m_s) && equal(a.sliding_speed_m_s, b.sliding_speed_m_s) &&
           equal(a.entrainment_angle_rad, b.entrainment_angle_rad);
}
}  // namespace

PointContactResult NumericalPointContact::solve(const tribology::ContactConditions& c, const AxisGapProfile& gap) const {
    const PointContactInput in = input_for(c, gap);
    std::shared_ptr<const PointContactState> start;
    bool enabled = false;
    {
        std::lock_guard<std::mutex> lock(mutex_);
        enabled = warm_.enabled;
        if (enabled) {
            double best = 1.0;
            for (Entry& e : entries_) {
                const double d = distance(c, e.conditions);
                if (d <= best) {
                    best = d;
                    start = e.state;
                }
            }
        }
        ++(start ? stats_.warm : stats_.cold);
    }
    auto state = enabled ? std::make_shared<PointContactState>() : nullptr;
    PointContactResult r;
    bool solved = false;
    if (start) {
        try {
            r = solve_point_contact(in, grid_, options_, start.get(), state.get());
            solved = true;
        } catch (const SolverError&) {
            // A warm solve that fails (e.g. a state too far from the new conditions after all) is repeated cold;
            // a cold failure is the contact's own and propagates.
            std::lock_guard<std::mutex> lock(mutex_);
            ++stats_.fallbacks;
            ++stats_.cold;
        }
    }
    if (!solved) r = solve_point_contact(in, grid_, options_, nullptr, state.get());
    {
        std::lock_guard<std::mutex> lock(mutex_);
        int finest = 0, cycles = 0;
        for (const auto& h : r.stats.history) finest = std::max(finest, h.level);
        for (const auto& h : r.stats.history) cycles += h.level == finest;
        (r.warm_started ? stats_.warm_cycles : stats_.cold_cycles) += static_cast<std::size_t>(cycles);
        (r.warm_started ? stats_.warm_outer_iterations : stats_.cold_outer_iterations) +=
            static_cast<std::size_t>(r.thermal_iterations);
        (r.warm_started ? stats_.warm_seconds : stats_.cold_seconds) += r.solve_seconds;
        if (!state) return r;
        // The new state replaces the one it started from when that was the same contact moved on (the same radii,
        // speeds and angle: only the load changed, as between coupled iterations); a neighbouring contact it
        // started from (path continuation) is kept for its own next solve. Then the oldest beyond the capacity
        // is dropped.
        if (start)
            entries_.erase(std::remove_if(entries_.begin(), entries_.end(),
                                          [&](const Entry& e) { return e.state == start && same_contact(c, e.conditions); }),
                           entries_.end());
        entries_.push_back(Entry{c, std::move(state), ++clock_});
        while (entries_.size() > warm_.capacity)
            entries_.erase(std::min_element(entries_.begin(), entries_.end(),
                                            [](const Entry& a, const Entry& b) { return a.stored_at < b.stored_at; }));
    }
    return r;
}

tribology::ContactResponse NumericalPointContact::evaluate(const tribology::ContactConditions& c) const {
    return evaluate(c, AxisGapProfile{});
}

tribology::ContactResponse NumericalPointContact::evaluate(const tribology::ContactConditions& c,
                                                           const AxisGapProfile& gap) const {
    const PointContactResult r = solve(c, gap);
    tribology::ContactResponse out;
    out.central_film_m = r.central_film_m;
    out.minimum_film_m = r.minimum_film_m;
    if (base_.mixed) out.lambda = r.central_film_m / base_.roughness.sigma_m;
    out.max_pressure_Pa = r.max_pressure_Pa;
    out.friction_N = r.friction_force_N;
    out.friction_coefficient = r.friction_coefficient;
    out.asperity_load_share = r.asperity_load_share;
    out.power_loss_W = r.friction_force_N * std::abs(c.sliding_speed_m_s);
    if (base_.thermal) out.max_temperature_rise_K = r.max_temperature_rise_K;
    return out;
}

void NumericalPointContact::set_warm_start(bool enabled) {
    std::lock_guard<std::mutex> lock(mutex_);
    warm_.enabled = enabled;
    if (!enabled) entries_.clear();
}

void NumericalPointContact::clear_warm_start() {
    std::lock_guard<std::mutex> lock(mutex_);
    entries_.clear();
    stats_ = WarmStartStatistics{};
}

WarmStartStatistics NumericalPointContact::warm_start_statistics() const {
    std::lock_guard<std::mutex> lock(mutex_);
    WarmStartStatistics s = stats_;
    s.stored = entries_.size();
    return s;
}

std::string NumericalPointContact::name() const {
    std::string s = "numerical EHL (multigrid";
    s += base_.thermal ? ", thermal" : ", isothermal";
    s += base_.non_newtonian ? ", Ree-Eyring" : ", Newtonian";
    if (base_.mixed) s += ", mixed";
    return s + ")";
}

}  // namespace tribodyn::ehl
