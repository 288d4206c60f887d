#pragma once
// Elastic deformation of a half-space pair under a piecewise-constant pressure on a uniform grid:
// W_ij = sum_mn K(i-m, j-n) P_mn with K the integral of 1/r over a cell (Johnson 1985, eq. 3.25
// for a uniformly loaded rectangle; the caller multiplies by 2/(pi E') and the scales).
// Two evaluations of the same sum: zero-padded FFT convolution (DC-FFT, Liu, Wang & Liu 2000)
// in O(N log N) with FFTW3, and the direct O(N^2) summation kept as the reference.
#include <complex>
#include <memory>
#include <vector>

#include "tribodyn/ehl/fftw_plans.hpp"

namespace tribodyn::ehl {

/// Integral of 1/sqrt(x^2+y^2) over the cell [dx - hx/2, dx + hx/2] x [dy - hy/2, dy + hy/2].
double cell_influence(double dx, double dy, double hx, double hy);

class Deformation {
public:
    Deformation(int nx, int ny, double hx, double hy);
    virtual ~Deformation() = default;
    /// W (size nx*ny, x fastest) = K * P (W must not be P).
    virtual void apply(const std::vector<double>& P, std::vector<double>& W) const = 0;
    /// Kernel value K(di, dj) for integer offsets (symmetric in each): tabulated for |dj| < kNearRows (the
    /// relaxation's local film updates), cell_influence beyond (the same bits).
    double K(int di, int dj) const;
    int nx() const { return nx_; }
    int ny() const { return ny_; }
    static constexpr int kNearRows = 4;

protected:
    int nx_, ny_;
    double hx_, hy_;
    std::vector<double> near_;  ///< K(|di|, |dj|) for |dj| < min(ny, kNearRows), nx per row
};

/// Direct O(N^2) summation (reference, and the single-grid baseline of the benchmarks).
class DirectDeformation final : public Deformation {
public:
    DirectDeformation(int nx, int ny, double hx, double hy);
    void apply(const std::vector<double>& P, std::vector<double>& W) const override;

private:
    std::vector<double> kernel_;  ///< K(|di|, |dj|), nx * ny entries
};

/// DC-FFT (FFTW3): cyclic convolution on an Nx x Ny grid, Nx = 2 m >= 2(nx-1) and Ny >= 2(ny-1) likewise, m the next size
/// with prime factors 2, 3, 5, 7 only (FFTW's fast sizes; any nx, ny); exact because the kernel is even (at Nx = 2(nx-1) the one
/// aliased offset, +-(nx-1), carries equal values; beyond the grid the kernel row is zero). Real rows
/// are transformed real-to-complex (only the ny rows of data, the zero padding rows never stored) and only the
/// non-negative half of the x spectrum is kept; the y transforms run on blocks of columns padded to Ny. The
/// kernel spectrum is real and even in both frequencies: only its quarter (Ny/2 + 1) x (Nx/2 + 1) is stored,
/// computed as a DCT-I of the kernel's quarter (no complex temporary).
/// Memory at 1025^2 (Nx = Ny = 2048): work buffer 1025 x 1025 complex 16.8 MB (shared by a solve's levels), kernel
/// spectrum 8.4 MB, kernel table 4 rows.
class FftDeformation final : public Deformation {
public:
    /// threads: FFTW threads of the x transforms and threads over the column blocks (SolverOptions::threads); the
    /// result is bit-identical from run to run at a fixed count (and equal to rounding between counts).
    /// workspace: the work arrays, shared by the operators of one solve's levels (null: its own).
    FftDeformation(int nx, int ny, double hx, double hy, int threads = 1,
                   std::shared_ptr<DcFftWorkspace> workspace = nullptr);
    void apply(const std::vector<double>& P, std::vector<double>& W) const override;
    std::size_t fft_nx() const { return plans_->Nx; }
    std::size_t fft_ny() const { return plans_->Ny; }
    /// Grows a workspace to what an nx x ny operator needs (a solve does it for its finest grid first).
    static void reserve(DcFftWorkspace& workspace, int nx, int ny, int threads);

private:
    static std::size_t fft_size(int n);  ///< padded transform length of n nodes: 2 fft_friendly_size(n - 1)
    std::shared_ptr<DcFftWorkspace> workspace_;
    const DcFftPlans* plans_;                      ///< shared, kept by the process (fftw_plans.hpp)
    /// Real kernel spectrum / (Nx Ny), its quarter: Ny/2 + 1 rows of Nx/2 + 1 (x frequency fastest); shared by every
    /// live FftDeformation of the same grid (a solve's levels, points solved on threads), freed with the last.
    std::shared_ptr<const std::vector<double>> khat_;
};

enum class DeformationMethod { Fft, Direct };
/// threads: FFTW threads of the DC-FFT (ignored by the direct sum); workspace: see FftDeformation.
std::unique_ptr<Deformation> make_deformation(DeformationMethod method, int nx, int ny, double hx, double hy,
                                              int threads = 1, std::shared_ptr<DcFftWorkspace> workspace = nullptr);

}  // namespace tribodyn::ehl
