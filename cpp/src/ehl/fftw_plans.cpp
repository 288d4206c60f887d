// FFTW3 plans of the DC-FFT deformation: made once per shape under a lock, executed on any buffer.
#include "tribodyn/ehl/fftw_plans.hpp"

#include <fftw3.h>

#include <map>
#include <mutex>
#include <tuple>

#include "tribodyn/errors.hpp"

namespace tribodyn::ehl {

struct DcFftPlanSet {
    fftw_plan rows_forward = nullptr, all_rows_forward = nullptr, columns_forward = nullptr,
              columns_backward = nullptr, rows_backward = nullptr;
    ~DcFftPlanSet() {
        for (fftw_plan p : {rows_forward, all_rows_forward, columns_forward, columns_backward, rows_backward})
            if (p) fftw_destroy_plan(p);
    }
};

namespace {
fftw_complex* as_fftw(std::complex<double>* p) { return reinterpret_cast<fftw_complex*>(p); }
double* as_real(std::complex<double>* p) { return reinterpret_cast<double*>(p); }

/// The planner's lock: fftw_plan_*, fftw_plan_with_nthreads and fftw_destroy_plan are not thread-safe.
std::mutex& planner_mutex() {
    static std::mutex m;
    return m;
}

std::unique_ptr<DcFftPlanSet> make_plans(std::size_t Nx, std::size_t Ny, std::size_t rows, int threads) {
    static const bool threads_ok = fftw_init_threads() != 0;
    if (!threads_ok) throw SolverError("FFTW: fftw_init_threads failed (DC-FFT deformation)");
    fftw_plan_with_nthreads(threads);
    const std::size_t kx = Nx / 2 + 1;
    FftwBuffer buf = make_fftw_buffer(kx * Ny);  // FFTW_ESTIMATE leaves it untouched; it fixes the alignment
    const int n_x[] = {static_cast<int>(Nx)}, n_y[] = {static_cast<int>(Ny)};
    const int real_row[] = {static_cast<int>(2 * kx)}, complex_row[] = {static_cast<int>(kx)};
    const int ikx = static_cast<int>(kx), irows = static_cast<int>(rows), iNy = static_cast<int>(Ny);
    const unsigned flags = FFTW_ESTIMATE;
    auto set = std::make_unique<DcFftPlanSet>();
    set->rows_forward = fftw_plan_many_dft_r2c(1, n_x, irows, as_real(buf.get()), real_row, 1, 2 * ikx,
                                               as_fftw(buf.get()), complex_row, 1, ikx, flags);
    set->all_rows_forward = fftw_plan_many_dft_r2c(1, n_x, iNy, as_real(buf.get()), real_row, 1, 2 * ikx,
                                                   as_fftw(buf.get()), complex_row, 1, ikx, flags);
    set->columns_forward = fftw_plan_many_dft(1, n_y, ikx, as_fftw(buf.get()), n_y, ikx, 1, as_fftw(buf.get()), n_y,
                                              ikx, 1, FFTW_FORWARD, flags);
    set->columns_backward = fftw_plan_many_dft(1, n_y, ikx, as_fftw(buf.get()), n_y, ikx, 1, as_fftw(buf.get()), n_y,
                                               ikx, 1, FFTW_BACKWARD, flags);
    set->rows_backward = fftw_plan_many_dft_c2r(1, n_x, irows, as_fftw(buf.get()), complex_row, 1, ikx,
                                                as_real(buf.get()), real_row, 1, 2 * ikx, flags);
    if (!set->rows_forward || !set->all_rows_forward || !set->columns_forward || !set->columns_backward ||
        !set->rows_backward)
        throw SolverError("FFTW: no plan for the " + std::to_string(Nx) + " x " + std::to_string(Ny) +
                          " DC-FFT transform (DC-FFT deformation)");
    return set;
}
}  // namespace

DcFftPlans::DcFftPlans(std::unique_ptr<DcFftPlanSet> p, std::size_t nx, std::size_t ny, std::size_t r)
    : Nx(nx), Ny(ny), kx(nx / 2 + 1), rows(r), plans_(std::move(p)) {}

DcFftPlans::~DcFftPlans() {
    std::lock_guard<std::mutex> lock(planner_mutex());
    plans_.reset();
}

const DcFftPlans& DcFftPlans::get(std::size_t Nx, std::size_t Ny, std::size_t rows, int threads) {
    if (Nx < 2 || Nx % 2 != 0 || Ny < 2 || rows < 1 || rows > Ny || threads < 1)
        throw InputError("DcFftPlans: expected an even Nx >= 2, Ny >= 2, 1 <= rows <= Ny and threads >= 1");
    using Key = std::tuple<std::size_t, std::size_t, std::size_t, int>;
    std::mutex& planner = planner_mutex();  // made before the cache, so destroyed after it
    // Plans are small (twiddle tables of a few 10 kB) and a process meets a handful of grid shapes: kept until exit.
    static std::map<Key, std::unique_ptr<DcFftPlans>> cache;
    std::lock_guard<std::mutex> lock(planner);
    std::unique_ptr<DcFftPlans>& slot = cache[Key{Nx, Ny, rows, threads}];
    if (!slot) slot = std::make_unique<DcFftPlans>(make_plans(Nx, Ny, rows, threads), Nx, Ny, rows);
    return *slot;
}

void DcFftPlans::rows_forward(std::complex<double>* b) const {
    fftw_execute_dft_r2c(plans_->rows_forward, as_real(b), as_fftw(b));
}
void DcFftPlans::all_rows_forward(std::complex<double>* b) const {
    fftw_execute_dft_r2c(plans_->all_rows_forward, as_real(b), as_fftw(b));
}
void DcFftPlans::columns_forward(std::complex<double>* b) const {
    fftw_execute_dft(plans_->columns_forward, as_fftw(b), as_fftw(b));
}
void DcFftPlans::columns_backward(std::complex<double>* b) const {
    fftw_execute_dft(plans_->columns_backward, as_fftw(b), as_fftw(b));
}
void DcFftPlans::rows_backward(std::complex<double>* b) const {
    fftw_execute_dft_c2r(plans_->rows_backward, as_fftw(b), as_real(b));
}

void FftwFree::operator()(std::complex<double>* p) const { fftw_free(p); }

FftwBuffer make_fftw_buffer(std::size_t n) {
    auto* p = static_cast<std::complex<double>*>(fftw_malloc(sizeof(std::complex<double>) * n));
    if (!p) throw SolverError("FFTW: out of memory for a " + std::to_string(n) + "-value DC-FFT buffer");
    for (std::size_t k = 0; k < n; ++k) p[k] = 0.0;
    return FftwBuffer(p);
}

std::size_t fft_friendly_size(std::size_t n) {
    for (std::size_t m = n < 1 ? 1 : n;; ++m) {
        std::size_t r = m;
        for (std::size_t f : {2, 3, 5, 7})
            while (r % f == 0) r /= f;
        if (r == 1) return m;
    }
}

std::string fftw_library_version() { return fftw_version; }

}  // namespace tribodyn::ehl
