#include <pybind11/stl.h>

#include "expose.hpp"
#include "tribodyn/ehl/fftw_plans.hpp"
#include "tribodyn/version.hpp"

PYBIND11_MODULE(_core, m) {
    m.doc() = "tribodyn compiled kernels (private: use the tribodyn package)";
    m.attr("__version__") = TRIBODYN_VERSION;
    m.def("build_dependencies", [] {
        auto d = tribodyn::build_dependencies();
        d.emplace_back("FFTW", tribodyn::ehl::fftw_library_version());  // the EHL DC-FFT (linked at run time)
        d.emplace_back("pybind11", PYBIND11_TOSTRING(PYBIND11_VERSION_MAJOR) "." PYBIND11_TOSTRING(
                                       PYBIND11_VERSION_MINOR) "." PYBIND11_TOSTRING(PYBIND11_VERSION_PATCH));
        return d;
    }, "The compiler and C++ libraries this module was built with: list of (name, version).");
    using namespace tribodyn::bindings;
    expose_errors(m);
    expose_result_set(m);
    expose_geometry(m);
    expose_tribology(m);
    expose_lubricant(m);
    expose_dynamics(m);
    expose_planetary(m);
    expose_ehl(m);
    expose_hypoid(m);
    expose_ehl_contact(m);
    expose_contact_models(m);
    expose_model_system(m);
    expose_model_builders(m);
    expose_model_simulate(m);
    expose_wear(m);
    expose_model_double_helical(m);
    expose_model_data(m);
    expose_double_helical_study(m);
}
