#pragma once
// FFTW3 plans of the DC-FFT deformation (FftDeformation), made once per transform shape and thread count for
// the life of the process, and the buffers they run on. FFTW's planner is not thread-safe: every plan is made
// under one lock; executing a plan on new arrays (fftw_execute_dft*) is, so one plan serves concurrent solves.
#include <complex>
#include <cstddef>
#include <memory>
#include <string>
#include <vector>

namespace tribodyn::ehl {

struct DcFftPlanSet;  // fftw_plan handles (fftw_plans.cpp)
class DcFftWorkspace;

/// Zero-filled complex buffer from fftw_malloc (the alignment the plans were made for).
struct FftwFree {
    void operator()(std::complex<double>* p) const;
};
using FftwBuffer = std::unique_ptr<std::complex<double>[], FftwFree>;
FftwBuffer make_fftw_buffer(std::size_t complex_values);

/// Columns of the y transforms done at once (DcFftPlans::columns_*): a block of Ny x kColumnBlock complex values
/// (256 kB at Ny = 2048) stays in the cache through the forward transform, the kernel product and the inverse.
constexpr std::size_t kColumnBlock = 8;

/// The transforms of one DC-FFT shape (cyclic Nx x Ny convolution whose data occupy the first `rows` rows):
///  - along x, in place on a buffer of `rows` rows of kx = Nx / 2 + 1 complex values (row-major, the x frequency
///    fastest; row n read as real holds Nx values then 2 of padding, FFTW's in-place r2c layout);
///  - along y, in place on a column block: Ny rows of kColumnBlock complex values (row stride kColumnBlock), of
///    which the first `width` columns are transformed (width = kColumnBlock, or kx % kColumnBlock for the last).
class DcFftPlans {
public:
    /// Shared plans on `threads` FFTW threads (the x transforms; the column blocks are serial, threads take
    /// blocks). FFTW_ESTIMATE: the plan comes from FFTW's heuristics, not from timing runs (FFTW_MEASURE can
    /// choose another algorithm from run to run), so the results are bit-identical from run to run at a fixed
    /// thread count.
    /// The workspace is grown to the shape first (DcFftWorkspace::reserve) and the plans, if new, are made on its
    /// arrays (FFTW_ESTIMATE does not touch them): no temporary arrays of the buffer's size.
    static const DcFftPlans& get(std::size_t Nx, std::size_t Ny, std::size_t rows, int threads, DcFftWorkspace& workspace);
    /// Forward real-to-complex transforms of the rows (in place).
    void rows_forward(std::complex<double>* buffer) const;
    /// Forward / backward (unscaled) complex transforms along y of a column block (in place).
    void columns_forward(std::complex<double>* block, std::size_t width) const;
    void columns_backward(std::complex<double>* block, std::size_t width) const;
    /// Backward (unscaled) complex-to-real transforms of the rows (in place; destroys the spectrum).
    void rows_backward(std::complex<double>* buffer) const;
    std::size_t Nx, Ny, kx, rows;
    int threads;
    explicit DcFftPlans(std::unique_ptr<DcFftPlanSet> p, std::size_t Nx, std::size_t Ny, std::size_t rows, int threads);
    ~DcFftPlans();

private:
    std::unique_ptr<DcFftPlanSet> plans_;
};

/// Work arrays of the DC-FFT, shared by the deformation operators of one solve's levels (which are applied one at a
/// time): the x-transform buffer and one column block per thread, each grown to the largest size asked for and
/// kept until the last operator holding the workspace is gone. Not for concurrent use (one per solve).
class DcFftWorkspace {
public:
    /// Grows the arrays for a DC-FFT of that shape (Nx x Ny, `rows` rows of data, `threads` column blocks). A solve
    /// reserves its finest grid's shape before its levels are made, so the arrays are allocated once (growing them
    /// level by level freed large blocks, after which glibc's malloc keeps further large arrays in its heap instead
    /// of mapping them: +1.3 MB of peak resident memory at 257^2, +6 MB at 513^2, measured).
    void reserve(std::size_t Nx, std::size_t Ny, std::size_t rows, int threads);
    std::complex<double>* buffer(std::size_t complex_values);
    std::complex<double>* block(int thread, std::size_t complex_values);

private:
    struct Grown {
        FftwBuffer data;
        std::size_t size = 0;
        std::complex<double>* at_least(std::size_t n);
    };
    Grown buffer_;
    std::vector<Grown> blocks_;
};

/// In place: the 2-D DCT-I (FFTW REDFT00 along both dimensions) of an n_rows x n_cols array (row-major), i.e.
/// the real, even spectrum of the even cyclic sequence of 2 (n_rows - 1) x 2 (n_cols - 1) values that this
/// quarter holds. Plan made and destroyed under the planner's lock (used once per kernel spectrum).
void even_spectrum_2d(double* data, std::size_t n_rows, std::size_t n_cols);

/// Smallest n' >= n whose prime factors are 2, 3, 5 and 7 (FFTW's fast sizes): the padded transform lengths.
std::size_t fft_friendly_size(std::size_t n);

/// The FFTW library's own version string (e.g. "fftw-3.3.10-sse2-avx"), for --version --verbose.
std::string fftw_library_version();

}  // namespace tribodyn::ehl
