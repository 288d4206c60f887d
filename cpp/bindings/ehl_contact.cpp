// Python bindings of the [ehl] contact study: case parsing/validation, the schema, the sweep.
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <thread>

#include "expose.hpp"
#include "result_set.hpp"
#include "tribodyn/studies/ehl_contact.hpp"

namespace py = pybind11;
using namespace pybind11::literals;

namespace tribodyn::bindings {

void expose_ehl_contact(py::module_& m) {
    using studies::EhlContactCase;
    py::class_<EhlContactCase>(m, "EhlContactCase", "A validated [ehl] contact case (read-only; build with parse/load).")
        .def_readonly("title", &EhlContactCase::title)
        .def_readonly("source_name", &EhlContactCase::source_name)
        .def_readonly("text", &EhlContactCase::text, "the case file's TOML text")
        .def_readonly("sweep_variable", &EhlContactCase::sweep_variable, "none, load, mean_speed or slide_roll_ratio")
        .def_property_readonly("points", [](const EhlContactCase& c) {
            py::list out;
            for (const auto& p : c.points)
                out.append(py::dict("load_N"_a = p.load_N, "speed_1_m_s"_a = p.speed_1_m_s,
                                    "speed_2_m_s"_a = p.speed_2_m_s, "mean_speed_m_s"_a = p.mean_speed_m_s(),
                                    "slide_roll_ratio"_a = p.slide_roll_ratio()));
            return out;
        }, "operating points: list of dicts (load_N, speed_1_m_s, speed_2_m_s, mean_speed_m_s, slide_roll_ratio)")
        .def_property_readonly("reduced_modulus", [](const EhlContactCase& c) { return c.contact.reduced_modulus_Pa; },
                               "E' from the two solids [Pa]");
    m.def("parse_ehl_contact_case", &studies::parse_ehl_contact_case, "text"_a, "source_name"_a,
          "Validate [ehl] contact case text; InputError names file, line, key and expectation.");
    m.def("load_ehl_contact_case", &studies::load_ehl_contact_case, "path"_a, "Read and validate an [ehl] contact case file.");
    m.def("ehl_contact_schema_markdown", [] { return io::schema_markdown(studies::ehl_contact_schema()); },
          "Markdown table of every [ehl] contact case key: meaning, unit, default, allowed values.");
    m.def(
        "run_ehl_contact_case",
        [](const EhlContactCase& c, unsigned threads, const py::object& progress) {
            if (threads == 0) threads = std::max(1u, std::thread::hardware_concurrency());
            std::function<void(double, std::size_t)> report;
            if (!progress.is_none())
                report = [&progress](double done, std::size_t total) {
                    py::gil_scoped_acquire gil;  // called on a worker thread; an exception ends the run
                    progress(done, total);
                };
            std::vector<ehl::PointContactResult> res;
            {
                py::gil_scoped_release release;  // the points run on C++ threads
                res = studies::run_ehl_contact_case(c, threads, report);
            }
            return result_set_dict(studies::ehl_contact_results(c, res, "Python front end"));
        },
        "case"_a, "threads"_a = 0, "progress"_a = py::none(),
        "Solve every point of the case on `threads` C++ threads (0: all cores; the GIL is released); progress: "
        "None or a callable(points done, points in all) called after each point and during the solves (each "
        "1 % of the points; points done then counts the running points' estimated fractions, a float). Returns the "
        "result layout of docs/results.md as {'dims', 'arrays', 'attrs'} (tribodyn.ehl_contact builds the "
        "Dataset). Raises InputError / SolverError naming the case file and the point.");
}

}  // namespace tribodyn::bindings
