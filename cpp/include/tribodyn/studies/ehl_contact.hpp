#pragma once
// The [ehl] contact study: one steady elliptical point contact (a ball on a disc, a gear tooth pair at one
// mesh position, ...) solved by the multigrid EHL solver (ehl/point_contact.hpp), optionally swept along
// one axis: the load, the mean speed or the slide-to-roll ratio. The points are independent solves.
#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include "tribodyn/ehl/point_contact.hpp"
#include "tribodyn/io/case_reader.hpp"
#include "tribodyn/studies/result_arrays.hpp"

namespace tribodyn::studies {

/// Operating point of one solve: surface speeds along the entrainment.
struct EhlOperatingPoint {
    double load_N = 0.0;
    double speed_1_m_s = 0.0, speed_2_m_s = 0.0;
    double mean_speed_m_s() const { return 0.5 * (speed_1_m_s + speed_2_m_s); }
    /// SRR = (u1 - u2) / u_m (signed; Gupta's thermal factor uses its magnitude).
    double slide_roll_ratio() const { return (speed_1_m_s - speed_2_m_s) / mean_speed_m_s(); }
};

struct EhlContactCase {
    std::string title, source_name, text;
    ehl::PointContactInput contact;       ///< everything but the load and speeds (set per point)
    ehl::GridOptions grid;
    ehl::SolverOptions solver;
    std::string sweep_variable = "none";  ///< none, load, mean_speed or slide_roll_ratio
    std::vector<EhlOperatingPoint> points;
};

/// The schema of [ehl] contact case files (single source for validation and docs/cases.md).
const std::vector<io::KeySpec>& ehl_contact_schema();
EhlContactCase read_ehl_contact_case(io::CaseReader& reader);
EhlContactCase parse_ehl_contact_case(const std::string& text, const std::string& source_name);
EhlContactCase load_ehl_contact_case(const std::string& path);

/// The solver input of point i (InputError if i is out of range).
ehl::PointContactInput ehl_contact_input(const EhlContactCase& c, std::size_t i);

/// Solves point i. InputError / SolverError name the case file and the point (index and operating values).
/// on_cycle: the solver's cycle hook (ehl::SolverOptions::on_cycle; empty: none).
ehl::PointContactResult run_ehl_contact_point(const EhlContactCase& c, std::size_t i,
                                              const ehl::CycleHook& on_cycle = {});

/// Every point on up to `threads` threads. progress(done, total) is called under a lock after each point and
/// during the solves, each time done has grown by 1 % of the points, with done = points finished + the estimated fractions of the running
/// ones (SolveProgress::fraction). The first failing point's error (lowest index) is rethrown after all threads
/// have stopped.
std::vector<ehl::PointContactResult> run_ehl_contact_case(
    const EhlContactCase& c, unsigned threads, const std::function<void(double, std::size_t)>& progress = {});

/// The results layout shared by both front ends (docs/results.md): dimensions point, y, x.
ResultSet ehl_contact_results(const EhlContactCase& c, const std::vector<ehl::PointContactResult>& results,
                              const std::string& producer);

}  // namespace tribodyn::studies
