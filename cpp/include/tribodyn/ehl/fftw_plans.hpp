#pragma once
// FFTW3 plans of the DC-FFT deformation (FftDeformation), made once per transform shape and thread count for
// the life of the process, and the buffers they run on. FFTW's planner is not thread-safe: every plan is made
// under one lock; executing a plan on new arrays (fftw_execute_dft*) is, so one plan serves concurrent solves.
#include <complex>
#include <cstddef>
#include <memory>
#include <string>

namespace tribodyn::ehl {

struct DcFftPlanSet;  // fftw_plan handles (fftw_plans.cpp)

/// The transforms of one DC-FFT shape on a buffer of `Ny` rows of `Nx / 2 + 1` complex values (row-major, the
/// x frequency fastest; row n read as real holds Nx values then 2 of padding, FFTW's in-place r2c layout).
class DcFftPlans {
public:
    /// Shared plans for a cyclic Nx x Ny convolution whose data occupy the first `rows` rows, on `threads`
    /// FFTW threads. FFTW_ESTIMATE: the plan comes from FFTW's heuristics, not from timing runs (FFTW_MEASURE
    /// can choose another algorithm from run to run), so the results are bit-identical from run to run at a fixed
    /// thread count.
    static const DcFftPlans& get(std::size_t Nx, std::size_t Ny, std::size_t rows, int threads);
    /// Forward real-to-complex transforms of rows 0 .. rows-1 (in place).
    void rows_forward(std::complex<double>* buffer) const;
    /// The same of all Ny rows (the kernel spectrum).
    void all_rows_forward(std::complex<double>* buffer) const;
    /// Forward / backward (unscaled) complex transforms along y of the Nx / 2 + 1 columns (in place).
    void columns_forward(std::complex<double>* buffer) const;
    void columns_backward(std::complex<double>* buffer) const;
    /// Backward (unscaled) complex-to-real transforms of rows 0 .. rows-1 (in place; destroys the spectrum).
    void rows_backward(std::complex<double>* buffer) const;
    std::size_t Nx, Ny, kx, rows;
    explicit DcFftPlans(std::unique_ptr<DcFftPlanSet> p, std::size_t Nx, std::size_t Ny, std::size_t rows);
    ~DcFftPlans();

private:
    std::unique_ptr<DcFftPlanSet> plans_;
};

/// Zero-filled complex buffer from fftw_malloc (the alignment the plans were made for).
struct FftwFree {
    void operator()(std::complex<double>* p) const;
};
using FftwBuffer = std::unique_ptr<std::complex<double>[], FftwFree>;
FftwBuffer make_fftw_buffer(std::size_t complex_values);

/// Smallest n' >= n whose prime factors are 2, 3, 5 and 7 (FFTW's fast sizes): the padded transform lengths.
std::size_t fft_friendly_size(std::size_t n);

/// The FFTW library's own version string (e.g. "fftw-3.3.10-sse2-avx"), for --version --verbose.
std::string fftw_library_version();

}  // namespace tribodyn::ehl
