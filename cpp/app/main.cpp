// tribodyn-run: runs a case file without Python and writes the same NetCDF results as `tribodyn run`.
// The case's `study` key chooses the study: planetary_hev (a sweep of operating points), hypoid (one
// transient), ehl_contact (steady EHL point contacts, optionally swept) or double_helical_planetary (the
// data file's coupled nominal point and speed / torque sweeps with the analytical contact model). A run ends with the
// study's summary table and warnings on stdout (as `tribodyn run`; none with --quiet). Exit codes: 0 done, 2 bad
// input or usage (file:line: key ..., a line per problem of the case file), 3 solver failure (reason and where),
// 130 / 143 interrupted by Ctrl-C / SIGTERM (at the next progress report; no results file written), 1 anything else.
#include <cstdio>
#include <iostream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "interrupts.hpp"
#include "netcdf_file.hpp"
#include "progress.hpp"
#include "result_file.hpp"
#include "summary.hpp"
#include "tribodyn/ehl/fftw_plans.hpp"
#include "tribodyn/errors.hpp"
#include "tribodyn/io/case_reader.hpp"
#include "tribodyn/studies/double_helical_results.hpp"
#include "tribodyn/studies/ehl_contact.hpp"
#include "tribodyn/studies/hypoid.hpp"
#include "tribodyn/studies/hypoid_results.hpp"
#include "tribodyn/studies/parallel_points.hpp"
#include "tribodyn/studies/planetary_hev.hpp"
#include "tribodyn/studies/planetary_results.hpp"
#include "tribodyn/version.hpp"

namespace {

using namespace tribodyn;

struct Options {
    std::string case_path, out_path;
    unsigned threads = std::max(1u, std::thread::hardware_concurrency());
    bool quiet = false, validate_only = false, version = false;
};

// The front end in the results' `source` attribute ("tribodyn <version> (tribodyn-run, C++)").
const char* kProducer = "tribodyn-run, C++";

const char* kUsage =
    "usage: tribodyn-run CASE.toml -o RESULTS.nc [--threads N] [--quiet]   (--quiet: no progress, no summary)\n"
    "       tribodyn-run --validate CASE.toml\n"
    "       tribodyn-run --version      (with the compiler's and every library's version)\n";

/// Parses the command line; InputError on a bad argument (reported like any input error).
Options parse_arguments(int argc, char** argv, bool& help) {
    Options o;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        auto value = [&]() -> std::string {
            if (i + 1 >= argc) throw InputError("option " + a + " needs a value");
            return argv[++i];
        };
        if (a == "-o" || a == "--output") o.out_path = value();
        else if (a == "--threads") {
            const std::string v = value();
            if (v.empty() || v.find_first_not_of("0123456789") != std::string::npos || std::stoul(v) == 0)
                throw InputError("--threads '" + v + "': expected a positive integer");
            o.threads = unsigned(std::stoul(v));
        } else if (a == "--quiet") o.quiet = true;
        else if (a == "--validate") o.validate_only = true;
        else if (a == "-h" || a == "--help") help = true;
        else if (a == "--version") o.version = help = true;
        else if (o.case_path.empty() && !a.empty() && a[0] != '-') o.case_path = a;
        else throw InputError("unexpected argument '" + a + "' (tribodyn-run --help)");
    }
    if (!help && o.case_path.empty()) throw InputError("no case file given (tribodyn-run --help)");
    if (!help && !o.validate_only && o.out_path.empty()) throw InputError("no results file given (-o RESULTS.nc)");
    return o;
}

studies::ResultSet run_planetary(io::CaseReader& r, const Options& o) {
    const auto c = studies::read_planetary_hev_case(r);
    const size_t nv = c.speeds_m_s.size(), n = c.modes.size() * nv;
    if (o.validate_only) {
        std::cout << o.case_path << ": valid (planetary_hev: " << c.modes.size() << " modes x " << nv << " speeds)\n";
        return {};
    }
    std::vector<studies::ResultSet> points(n);  // each point in the layout as soon as it is done
    app::Progress bar("planetary_hev points", "pt", double(n), o.quiet);
    auto what = [&](size_t i) { return c.modes[i / nv] + " at " + std::to_string(c.speeds_m_s[i % nv] * 3.6) + " km/h"; };
    if (c.continuation != "none") {  // each mode is one chain of speeds: the modes run in parallel
        const size_t nm = c.modes.size();
        studies::for_each_point(
            nm, o.threads,
            [&](size_t m) {
                app::stop_if_interrupted();
                try {
                    const auto chain = studies::run_planetary_hev_mode(c, c.modes[m]);
                    for (size_t i = 0; i < nv; ++i) points[m * nv + i] = studies::planetary_hev_point_results(chain[i]);
                } catch (const SolverError& e) {
                    throw SolverError(c.source_name + ": " + c.modes[m] + " continuation (" + c.continuation + "): " + e.what());
                }
            },
            [&](size_t, size_t done) { bar.set(double(done * nv)); });  // a finished chain = its nv points
        return studies::planetary_hev_results(c, points, kProducer);
    }
    studies::for_each_point(
        n, o.threads,
        [&](size_t i) {
            app::stop_if_interrupted();  // the points not started yet are not started
            try {
                points[i] = studies::planetary_hev_point_results(
                    studies::run_planetary_hev_point(c, c.modes[i / nv], c.speeds_m_s[i % nv]));
            } catch (const SolverError& e) {  // say which point failed, keep the solver's reason and time
                throw SolverError(c.source_name + ": point " + what(i) + ": " + e.what());
            }
        },
        [&](size_t, size_t done) { bar.set(double(done)); });
    return studies::planetary_hev_results(c, points, kProducer);
}

studies::ResultSet run_hypoid(io::CaseReader& r, const Options& o) {
    const auto c = studies::read_hypoid_case(r);
    if (o.validate_only) {
        std::cout << o.case_path << ": valid (hypoid: " << c.simulation.duration_s << " s transient)\n";
        return {};
    }
    app::check_output_path(o.out_path, {o.case_path, c.mesh_data_path});
    app::Progress bar("hypoid transient", "s simulated", c.simulation.duration_s, o.quiet);
    const auto res = studies::run_hypoid_case(c, [&](double f) { bar.set(f * c.simulation.duration_s); });
    return studies::hypoid_result_set(c, res, kProducer);
}

studies::ResultSet run_ehl_contact(io::CaseReader& r, const Options& o) {
    const auto c = studies::read_ehl_contact_case(r);
    if (o.validate_only) {
        std::cout << o.case_path << ": valid (ehl_contact: " << c.points.size() << " point(s))\n";
        return {};
    }
    // Points done, with the running points' estimated fractions (a bar moving through a long single solve).
    app::Progress bar("EHL points", "pt", double(c.points.size()), o.quiet);
    const auto res = studies::run_ehl_contact_case(c, o.threads, [&](double done, size_t) { bar.set(done); });
    return studies::ehl_contact_results(c, res, kProducer);
}

studies::ResultSet run_double_helical(io::CaseReader& r, const Options& o) {
    const auto c = studies::read_double_helical_case(r);
    const size_t n = 1 + c.sweep_speeds_rad_s.size() + c.sweep_torques_N_m.size();
    if (o.validate_only) {
        std::cout << o.case_path << ": valid (double_helical_planetary: " << n << " coupled points)\n";
        return {};
    }
    app::Progress bar("double-helical points", "pt", double(n), o.quiet);
    return studies::run_double_helical_study(c, o.threads, kProducer,
                                             [&](size_t done, size_t) { bar.set(double(done)); });
}

int run(const Options& o) {
    io::CaseReader r = io::CaseReader::from_file(o.case_path);
    const io::KeySpec study{"study", io::KeyKind::String, "-", "which study this case runs", "", -1e300, 1e300,
                            false, false, {"planetary_hev", "hypoid", "ehl_contact", "double_helical_planetary"}};
    const std::string name = r.string(study);
    r.throw_problems();   // the study chooses the schema: nothing else can be read without it
    if (!o.validate_only) app::check_output_path(o.out_path, {o.case_path});  // before the run, not after it
    const studies::ResultSet results = name == "planetary_hev" ? run_planetary(r, o)
                                       : name == "hypoid"      ? run_hypoid(r, o)
                                       : name == "ehl_contact" ? run_ehl_contact(r, o)
                                                               : run_double_helical(r, o);
    if (o.validate_only) return 0;
    app::write_result_file(o.out_path, results, {o.case_path});
    if (!o.quiet) {   // on stdout, as `tribodyn run` prints them (progress and errors go to stderr)
        if (const std::string summary = app::summary_report(results); !summary.empty()) std::cout << summary << "\n";
        std::cout << "wrote " << o.out_path << "\n";
    }
    return 0;
}

/// Error messages stay on one line (solver messages may carry a residual history).
std::string one_line(std::string s) {
    for (char& ch : s)
        if (ch == '\n' || ch == '\r') ch = ' ';
    return s;
}

}  // namespace

int main(int argc, char** argv) {
    try {
        bool help = false;
        const Options o = parse_arguments(argc, argv, help);
        if (help) {
            std::cout << "tribodyn-run " << tribodyn::version() << "\n";
            if (o.version) {
                for (const auto& [name, v] : tribodyn::build_dependencies()) std::cout << "  " << name << "  " << v << "\n";
                std::cout << "  FFTW  " << tribodyn::ehl::fftw_library_version() << "\n";
                std::cout << "  netCDF-C  " << tribodyn::app::netcdf_library_version() << "\n";
            } else {
                std::cout << kUsage;
            }
            return 0;
        }
        tribodyn::app::catch_interrupts();
        return run(o);
    } catch (const tribodyn::app::Interrupted& e) {
        std::cerr << "tribodyn-run: " << e.what() << "; no results file was written\n";
        return e.exit_code();
    } catch (const tribodyn::InputError& e) {
        // Every problem of a case file, a line each (file:line: key ...).
        std::istringstream problems(e.what());
        for (std::string line; std::getline(problems, line);)
            if (!line.empty()) std::cerr << "tribodyn-run: input error: " << line << "\n";
        return 2;
    } catch (const tribodyn::SolverError& e) {
        std::cerr << "tribodyn-run: solver error: " << one_line(e.what()) << "\n";
        return 3;
    } catch (const std::exception& e) {
        std::cerr << "tribodyn-run: error: " << one_line(e.what()) << "\n";
        return 1;
    }
}
