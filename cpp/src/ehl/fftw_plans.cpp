// FFTW3 plans of the DC-FFT deformation: made once per shape under a lock, executed on any buffer.
#include "tribodyn/ehl/fftw_plans.hpp"

#include <fftw3.h>

#include <map>
#include <mutex>
#include <tuple>

#include "tribodyn/errors.hpp"

namespace tribodyn::ehl {

struct DcFftPlanSet {
    fftw_plan rows_forward = nullptr, rows_backward = nullptr;
    fftw_plan columns_forward[2] = {nullptr, nullptr}, columns_backward[2] = {nullptr, nullptr};  ///< full block, last
    ~DcFftPlanSet() {
        for (fftw_plan p : {rows_forward, rows_backward, columns_forward[0], columns_forward[1], columns_backward[0],
                            columns_backward[1]})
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

/// fftw_plan_with_nthreads (under the planner's lock), after FFTW's threads were set up once.
void plan_with_threads(int threads) {
    static const bool threads_ok = fftw_init_threads() != 0;
    if (!threads_ok) throw SolverError("FFTW: fftw_init_threads failed (DC-FFT deformation)");
    fftw_plan_with_nthreads(threads);
}

/// Plans on the workspace's arrays (already reserved for the shape): FFTW_ESTIMATE leaves them untouched; they fix
/// the alignment the plans are executed with (fftw_malloc's, as every workspace's).
std::unique_ptr<DcFftPlanSet> make_plans(std::size_t Nx, std::size_t Ny, std::size_t rows, int threads, DcFftWorkspace& ws) {
    const std::size_t kx = Nx / 2 + 1;
    std::complex<double>* buf = ws.buffer(kx * rows);
    std::complex<double>* block = ws.block(0, Ny * kColumnBlock);
    const int n_x[] = {static_cast<int>(Nx)}, n_y[] = {static_cast<int>(Ny)};
    const int real_row[] = {static_cast<int>(2 * kx)}, complex_row[] = {static_cast<int>(kx)};
    const int ikx = static_cast<int>(kx), irows = static_cast<int>(rows), B = static_cast<int>(kColumnBlock);
    const unsigned flags = FFTW_ESTIMATE;
    auto set = std::make_unique<DcFftPlanSet>();
    plan_with_threads(threads);
    set->rows_forward = fftw_plan_many_dft_r2c(1, n_x, irows, as_real(buf), real_row, 1, 2 * ikx, as_fftw(buf),
                                               complex_row, 1, ikx, flags);
    set->rows_backward = fftw_plan_many_dft_c2r(1, n_x, irows, as_fftw(buf), complex_row, 1, ikx, as_real(buf), real_row,
                                                1, 2 * ikx, flags);
    plan_with_threads(1);  // column blocks: one thread each (DcFftPlans::get)
    const int widths[2] = {B, ikx % B};
    for (int w = 0; w < 2; ++w) {
        if (widths[w] == 0) continue;
        fftw_complex* b = as_fftw(block);
        set->columns_forward[w] = fftw_plan_many_dft(1, n_y, widths[w], b, n_y, B, 1, b, n_y, B, 1, FFTW_FORWARD, flags);
        set->columns_backward[w] = fftw_plan_many_dft(1, n_y, widths[w], b, n_y, B, 1, b, n_y, B, 1, FFTW_BACKWARD, flags);
        if (!set->columns_forward[w] || !set->columns_backward[w]) set->rows_forward = nullptr;  // reported below
    }
    if (!set->rows_forward || !set->rows_backward)
        throw SolverError("FFTW: no plan for the " + std::to_string(Nx) + " x " + std::to_string(Ny) +
                          " DC-FFT transform (DC-FFT deformation)");
    return set;
}
}  // namespace

DcFftPlans::DcFftPlans(std::unique_ptr<DcFftPlanSet> p, std::size_t nx, std::size_t ny, std::size_t r, int t)
    : Nx(nx), Ny(ny), kx(nx / 2 + 1), rows(r), threads(t), plans_(std::move(p)) {}

DcFftPlans::~DcFftPlans() {
    std::lock_guard<std::mutex> lock(planner_mutex());
    plans_.reset();
}

const DcFftPlans& DcFftPlans::get(std::size_t Nx, std::size_t Ny, std::size_t rows, int threads, DcFftWorkspace& ws) {
    if (Nx < 2 || Nx % 2 != 0 || Ny < 2 || rows < 1 || rows > Ny || threads < 1)
        throw InputError("DcFftPlans: expected an even Nx >= 2, Ny >= 2, 1 <= rows <= Ny and threads >= 1");
    ws.reserve(Nx, Ny, rows, threads);
    using Key = std::tuple<std::size_t, std::size_t, std::size_t, int>;
    std::mutex& planner = planner_mutex();  // made before the cache, so destroyed after it
    // Plans are small (twiddle tables of a few 10 kB) and a process meets a handful of grid shapes: kept until exit.
    static std::map<Key, std::unique_ptr<DcFftPlans>> cache;
    std::lock_guard<std::mutex> lock(planner);
    std::unique_ptr<DcFftPlans>& slot = cache[Key{Nx, Ny, rows, threads}];
    if (!slot) slot = std::make_unique<DcFftPlans>(make_plans(Nx, Ny, rows, threads, ws), Nx, Ny, rows, threads);
    return *slot;
}

void DcFftPlans::rows_forward(std::complex<double>* b) const {
    fftw_execute_dft_r2c(plans_->rows_forward, as_real(b), as_fftw(b));
}
void DcFftPlans::columns_forward(std::complex<double>* b, std::size_t width) const {
    fftw_execute_dft(plans_->columns_forward[width == kColumnBlock ? 0 : 1], as_fftw(b), as_fftw(b));
}
void DcFftPlans::columns_backward(std::complex<double>* b, std::size_t width) const {
    fftw_execute_dft(plans_->columns_backward[width == kColumnBlock ? 0 : 1], as_fftw(b), as_fftw(b));
}
void DcFftPlans::rows_backward(std::complex<double>* b) const {
    fftw_execute_dft_c2r(plans_->rows_backward, as_fftw(b), as_real(b));
}

std::complex<double>* DcFftWorkspace::Grown::at_least(std::size_t n) {
    if (n > size) {
        data.reset();  // the contents need not survive: free first, so the old and new arrays never coexist
        data = make_fftw_buffer(n);
        size = n;
    }
    return data.get();
}

void DcFftWorkspace::reserve(std::size_t Nx, std::size_t Ny, std::size_t rows, int threads) {
    buffer((Nx / 2 + 1) * rows);
    for (int t = 0; t < threads; ++t) block(t, Ny * kColumnBlock);
}

std::complex<double>* DcFftWorkspace::buffer(std::size_t n) { return buffer_.at_least(n); }

std::complex<double>* DcFftWorkspace::block(int thread, std::size_t n) {
    if (blocks_.size() <= static_cast<std::size_t>(thread)) blocks_.resize(static_cast<std::size_t>(thread) + 1);
    return blocks_[static_cast<std::size_t>(thread)].at_least(n);
}

void even_spectrum_2d(double* data, std::size_t n_rows, std::size_t n_cols) {
    fftw_plan p;
    {
        std::lock_guard<std::mutex> lock(planner_mutex());
        plan_with_threads(1);
        p = fftw_plan_r2r_2d(static_cast<int>(n_rows), static_cast<int>(n_cols), data, data, FFTW_REDFT00, FFTW_REDFT00,
                             FFTW_ESTIMATE);
    }
    if (!p)
        throw SolverError("FFTW: no plan for the " + std::to_string(n_rows) + " x " + std::to_string(n_cols) +
                          " DCT-I of the DC-FFT kernel (DC-FFT deformation)");
    fftw_execute(p);
    std::lock_guard<std::mutex> lock(planner_mutex());
    fftw_destroy_plan(p);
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
