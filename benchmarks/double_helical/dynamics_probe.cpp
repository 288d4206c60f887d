// Cost of the double-helical study's dynamics (issue 10 profile): one coupled point of the data with the
// analytical contact (two dynamics runs), reporting per run the steps, RHS evaluations, restarts and wall, and
// the amplitudes it reports (for comparing code versions on the same data). Build against a native build:
//   c++ -O2 -g -std=gnu++17 -DTOML_HEADER_ONLY=0 -DTOML_SHARED_LIB=1 -Icpp/include -isystem /usr/include/eigen3 \
//       benchmarks/double_helical/dynamics_probe.cpp build/prof/libtribodyn.a -lsundials_cvode \
//       -lsundials_nvecserial -lsundials_sunlinsoldense -lsundials_sunmatrixdense \
//       -lsundials_sunnonlinsolfixedpoint -ltomlplusplus -lpthread -o build/prof/dynamics_probe
//   build/prof/dynamics_probe cases/data/double_helical_planetary.toml [SPEED_RAD_S TORQUE_N_M]
#include <chrono>
#include <cstdio>
#include <cstdlib>

#include "tribodyn/studies/double_helical.hpp"
#include "tribodyn/studies/double_helical_point.hpp"

int main(int argc, char** argv) {
    using namespace tribodyn::studies;
    if (argc < 2) {
        std::fprintf(stderr, "usage: dynamics_probe DATA.toml [SPEED_RAD_S TORQUE_N_M]\n");
        return 2;
    }
    try {
        const DoubleHelicalCase c = load_double_helical_case(argv[1]);
        const double speed = argc > 3 ? std::atof(argv[2]) : c.nominal.input_speed_rad_s;
        const double torque = argc > 3 ? std::atof(argv[3]) : c.nominal.input_torque_N_m;
        auto m = build_double_helical_point(c, speed, torque);
        std::printf("%d DOF, %zu elements, f_m %.2f Hz, %d + %d mesh cycles\n", m.system.n_dof(),
                    m.system.elements().size(), m.mesh_frequency_Hz, c.simulation.settle_cycles,
                    c.simulation.record_cycles);
        const auto t0 = std::chrono::steady_clock::now();
        const auto contact = double_helical_analytical_contact(c);
        const DoubleHelicalPoint p = couple_double_helical_point(c, m, contact.get(), std::nullopt, 1, contact.get());
        const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        for (const auto& h : p.history) std::printf("iteration %d: %.2f s, residual %.4g\n", h.iteration, h.seconds, h.residual);
        const auto& s = p.record.stats;
        std::printf("last run: steps %ld, rhs %ld, restarts %ld, roots %ld, error-test failures %ld\n", s.steps,
                    s.rhs_evaluations, s.restarts, s.roots_found, s.error_test_failures);
        for (auto type : {DoubleHelicalMesh::SunPlanet, DoubleHelicalMesh::RingPlanet}) {
            const MeshAmplitudes a = mesh_amplitudes(m, p.record, type);
            std::printf("%s: displacement %.10e m, acceleration %.10e m/s^2, mean force %.10e N\n",
                        mesh_type_name(type), a.displacement_m, a.acceleration_m_s2, a.mean_force_N);
        }
        std::printf("point: %.2f s wall\n", wall);
    } catch (const std::exception& e) {
        std::fprintf(stderr, "error: %s\n", e.what());
        return 1;
    }
}
