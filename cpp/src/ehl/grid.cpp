// Grid hierarchy sized from the Hertz ellipse.
#include "tribodyn/ehl/grid.hpp"

#include <cmath>
#include <sstream>

#include "tribodyn/errors.hpp"

namespace tribodyn::ehl {

void domain_extent(const Scales& sc, const GridOptions& g, double& x_min, double& x_max, double& y_half) {
    x_min = -g.inlet;
    x_max = g.outlet;
    y_half = sc.hertz_half_width_y_m / sc.length_m + g.side_margin;
}

namespace {
/// GridOptions::min_coarse/fine_intervals_minor_axis: InputError naming the option to raise and its value.
void check_minor_axis_resolution(const Scales& sc, const GridOptions& g, double h0, double hf) {
    const double want_c = g.min_coarse_intervals_minor_axis, want_f = g.min_fine_intervals_minor_axis;
    if (!(want_c >= 0.0 && want_c <= 64.0) || !(want_f >= 0.0 && want_f <= 1024.0))
        throw InputError("GridOptions.min_coarse_intervals_minor_axis / min_fine_intervals_minor_axis: expected 0..64 / "
                         "0..1024 (0: no check)");
    const double minor = sc.hertz_minor_semi_axis_m / sc.length_m;  // in half-widths along x
    if (minor / h0 < want_c) {
        int need = g.coarse_intervals_x;
        while (minor / ((g.inlet + g.outlet) / need) < want_c) need *= 2;
        std::ostringstream os;
        os << "GridOptions.coarse_intervals_x = " << g.coarse_intervals_x << ": the coarsest grid has " << minor / h0
           << " intervals across the minor semi-axis of the Hertz ellipse (" << minor
           << " of the half-width along the entrainment); min_coarse_intervals_minor_axis = " << want_c
           << " needs coarse_intervals_x >= " << need;
        throw InputError(os.str());
    }
    if (minor / hf < want_f) {
        int need = g.levels;
        while (minor / hf * (1 << (need - g.levels)) < want_f) ++need;
        std::ostringstream os;
        os << "GridOptions.levels = " << g.levels << ": the finest grid has " << minor / hf
           << " intervals across the minor semi-axis of the Hertz ellipse (" << minor
           << " of the half-width along the entrainment); min_fine_intervals_minor_axis = " << want_f
           << " needs levels >= " << need << " with coarse_intervals_x = " << g.coarse_intervals_x;
        throw InputError(os.str());
    }
}
/// GridOptions::size_by_minor_axis: the options with coarse_intervals_x doubled, then levels raised, until the
/// coarsest / finest grid have the minimum intervals across the minor semi-axis (the inlet stays a multiple of
/// the coarse spacing: halving it keeps the origin on a node).
GridOptions sized_by_minor_axis(const Scales& sc, GridOptions g) {
    if (!g.size_by_minor_axis) return g;
    const double minor = sc.hertz_minor_semi_axis_m / sc.length_m, span = g.inlet + g.outlet;
    while (g.coarse_intervals_x < 256 && minor / (span / g.coarse_intervals_x) < g.min_coarse_intervals_minor_axis)
        g.coarse_intervals_x *= 2;
    while (g.levels < 9 && minor / (span / g.coarse_intervals_x / (1 << (g.levels - 1))) < g.min_fine_intervals_minor_axis)
        ++g.levels;
    return g;
}
}  // namespace

std::vector<Level> build_levels(const Scales& sc, const GridOptions& options, DeformationMethod method, int finest_only,
                                const SurfaceProfile& profile, int fft_threads, bool keep_viscosity) {
    const GridOptions g = sized_by_minor_axis(sc, options);
    auto fail = [](const std::string& what) { throw InputError("GridOptions." + what); };
    if (g.levels < 1 || g.levels > 9) fail("levels = " + std::to_string(g.levels) + ": expected 1..9");
    // Any coarsest size: each finer grid halves the spacing (nx - 1 = coarse_intervals_x 2^l), and the DC-FFT
    // (FFTW) takes any length.
    if (g.coarse_intervals_x < 4 || g.coarse_intervals_x > 4096)
        fail("coarse_intervals_x = " + std::to_string(g.coarse_intervals_x) + ": expected an integer in 4..4096");
    if (!(g.inlet > 1.0) || !(g.outlet > 1.0) || !(g.side_margin > 0.0))
        fail("inlet/outlet/side_margin: expected inlet > 1, outlet > 1, side_margin > 0 (Hertz half-widths)");
    double x_min, x_max, y_half;
    domain_extent(sc, g, x_min, x_max, y_half);
    const int n0 = g.coarse_intervals_x;
    const double h0 = (x_max - x_min) / n0;
    // Coarse y intervals: even (so that y = 0 is a node on every grid), covering [-y_half, y_half].
    int m0 = 2 * static_cast<int>(std::ceil(y_half / h0 - 1e-9));
    if (m0 < 2) m0 = 2;
    const int finest_intervals = n0 << (g.levels - 1);
    const double hf = h0 / (1 << (g.levels - 1));
    if (1.0 / hf < 4.0) {
        std::ostringstream os;
        os << "GridOptions: the finest grid has " << 1.0 / hf
           << " nodes per Hertz half-width; at least 4 are needed (raise levels or coarse_intervals_x)";
        throw InputError(os.str());
    }
    const double ky = sc.hertz_half_width_y_m / sc.length_m;
    if (ky / h0 < 2.0) {
        std::ostringstream os;
        os << "GridOptions.coarse_intervals_x = " << n0 << ": the coarsest grid has " << ky / h0
           << " nodes across the Hertz half-width in y (the ellipse is narrow across the entrainment); at least 2 are "
              "needed: raise coarse_intervals_x";
        throw InputError(os.str());
    }
    check_minor_axis_resolution(sc, g, h0, hf);
    const double nodes = static_cast<double>(finest_intervals + 1) * ((m0 << (g.levels - 1)) + 1);
    if (nodes > 1.2e7) fail("levels: the finest grid would have " + std::to_string(nodes) + " nodes (limit 1.2e7)");
    // The origin must be a node: x_min must be a multiple of the coarse spacing.
    if (std::abs(std::round(-x_min / h0) * h0 + x_min) > 1e-9 * h0)
        fail("inlet: the origin must fall on a coarse node (inlet must be a multiple of (inlet+outlet)/coarse_intervals_x)");
    std::vector<Level> levels(g.levels);
    // One DC-FFT work array for all levels (they are applied one at a time), made once at the finest grid's size.
    const auto workspace = std::make_shared<DcFftWorkspace>();
    if (method == DeformationMethod::Fft)
        FftDeformation::reserve(*workspace, (n0 << (g.levels - 1)) + 1, (m0 << (g.levels - 1)) + 1, fft_threads);
    for (int l = 0; l < g.levels; ++l) {
        if (finest_only && l != g.levels - 1) continue;
        Level& L = levels[l];
        L.nx = (n0 << l) + 1;
        L.ny = (m0 << l) + 1;
        L.h = h0 / (1 << l);
        L.x0 = x_min;
        L.y0 = -0.5 * (L.ny - 1) * L.h;
        const std::size_t n = L.size();
        L.P.assign(n, 0.0);
        L.H.assign(n, 0.0);
        L.f.assign(n, 0.0);
        L.eps.assign(n, 0.0);
        L.rho.assign(n, 1.0);
        if (keep_viscosity) L.eta.assign(n, 1.0);
        L.Hgeo.resize(n);
        for (int j = 0; j < L.ny; ++j)
            for (int i = 0; i < L.nx; ++i) {
                const double X = L.x(i), Y = L.y(j);
                L.Hgeo[L.idx(i, j)] = sc.gxx * X * X + sc.gyy * Y * Y + sc.gxy * X * Y +
                                      profile.at(X * sc.length_m, Y * sc.length_m) / sc.film_scale_m();
            }
        L.deform = make_deformation(method, L.nx, L.ny, L.h, L.h, fft_threads, workspace);
        L.K00 = L.deform->K(0, 0);
        L.K10 = L.deform->K(1, 0);
        L.K20 = L.deform->K(2, 0);
        L.K30 = L.deform->K(3, 0);
        L.K11 = L.deform->K(1, 1);
        L.K21 = L.deform->K(2, 1);
        for (int b = -1; b <= 1; ++b)
            for (int a = -2; a <= 2; ++a) L.Kloc[b + 1][a + 2] = L.deform->K(a, b);
    }
    return levels;
}

}  // namespace tribodyn::ehl
