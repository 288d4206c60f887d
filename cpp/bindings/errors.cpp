#include "expose.hpp"
#include "tribodyn/errors.hpp"
#include "tribodyn/io/text_file.hpp"
#include "tribodyn/io/text_limits.hpp"

namespace py = pybind11;

namespace tribodyn::bindings {
void expose_errors(py::module_& m) {
    // tribodyn.InputError (a ValueError) and tribodyn.SolverError (a RuntimeError); the package
    // re-exports them. Registered translators turn the C++ exceptions into these.
    py::register_exception<InputError>(m, "InputError", PyExc_ValueError);
    py::register_exception<SolverError>(m, "SolverError", PyExc_RuntimeError);
    // The input limits every TOML text meets before a parser sees it (io/text_limits.hpp), shared with the
    // Python front end's own parsers (tomllib, tomlkit).
    m.attr("MAX_TEXT_BYTES") = io::max_text_bytes;
    m.attr("MAX_NESTING_DEPTH") = io::max_nesting_depth;
    m.def("check_text_limits", &io::check_text_limits, py::arg("text"), py::arg("source"),
          "InputError if a TOML text is larger than MAX_TEXT_BYTES or nests (tables, arrays, inline tables, dotted "
          "keys) deeper than MAX_NESTING_DEPTH; the message names the source and line.");
    m.def("read_text_file", [](const std::string& path, const std::string& what) {
              return py::bytes(io::read_text_file(path, what));
          }, py::arg("path"), py::arg("what"),
          "The bytes of a case or data file; InputError naming it unless it is a regular, readable file of at "
          "most MAX_TEXT_BYTES (a directory, /dev/zero, a FIFO are refused before anything is read).");
}
}  // namespace tribodyn::bindings
