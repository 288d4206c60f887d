// Elastic deformation: cell kernel, direct summation and DC-FFT (FFTW3).
#include "tribodyn/ehl/deformation.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <map>
#include <mutex>
#include <tuple>

#include "tribodyn/ehl/parallel_rows.hpp"
#include "tribodyn/errors.hpp"

namespace tribodyn::ehl {
namespace {
/// Antiderivative of 1/r in x and y: x ln(y + r) + y ln(x + r), written as
/// x asinh(y/|x|) + y asinh(x/|y|) (the dropped x ln|x|, y ln|y| terms cancel in the double
/// difference); finite, and 0 on the axes.
double primitive(double x, double y) {
    double v = 0.0;
    if (x != 0.0) v += x * std::asinh(y / std::abs(x));
    if (y != 0.0) v += y * std::asinh(x / std::abs(y));
    return v;
}
}  // namespace

double cell_influence(double dx, double dy, double hx, double hy) {
    const double xp = dx + 0.5 * hx, xm = dx - 0.5 * hx, yp = dy + 0.5 * hy, ym = dy - 0.5 * hy;
    return primitive(xp, yp) - primitive(xp, ym) - primitive(xm, yp) + primitive(xm, ym);
}

Deformation::Deformation(int nx, int ny, double hx, double hy) : nx_(nx), ny_(ny), hx_(hx), hy_(hy) {
    if (nx < 2 || ny < 2 || !(hx > 0) || !(hy > 0)) throw InputError("Deformation: grid must be at least 2x2 with positive spacing");
    const int rows = std::min(ny, kNearRows);
    near_.resize(static_cast<std::size_t>(rows) * nx);
    for (int j = 0; j < rows; ++j)
        for (int i = 0; i < nx; ++i) near_[static_cast<std::size_t>(j) * nx + i] = cell_influence(i * hx, j * hy, hx, hy);
}

double Deformation::K(int di, int dj) const {
    const int i = std::abs(di), j = std::abs(dj);
    if (j < kNearRows && j < ny_ && i < nx_) return near_[static_cast<std::size_t>(j) * nx_ + i];
    return cell_influence(i * hx_, j * hy_, hx_, hy_);
}

DirectDeformation::DirectDeformation(int nx, int ny, double hx, double hy)
    : Deformation(nx, ny, hx, hy), kernel_(static_cast<std::size_t>(nx) * ny) {
    for (int j = 0; j < ny; ++j)
        for (int i = 0; i < nx; ++i) kernel_[static_cast<std::size_t>(j) * nx + i] = cell_influence(i * hx, j * hy, hx, hy);
}

void DirectDeformation::apply(const std::vector<double>& P, std::vector<double>& W) const {
    W.assign(P.size(), 0.0);
    for (int j = 0; j < ny_; ++j)
        for (int i = 0; i < nx_; ++i) {
            double s = 0.0;
            for (int n = 0; n < ny_; ++n) {
                const double* krow = &kernel_[static_cast<std::size_t>(std::abs(j - n)) * nx_];
                const double* prow = &P[static_cast<std::size_t>(n) * nx_];
                for (int m = 0; m < nx_; ++m) s += krow[std::abs(i - m)] * prow[m];
            }
            W[static_cast<std::size_t>(j) * nx_ + i] = s;
        }
}

namespace {
/// Kernel spectrum of the even cyclic kernel on the Nx x Ny grid (real and even in both frequencies), divided by
/// Nx Ny: its quarter (Ny/2 + 1) x (Nx/2 + 1) is the DCT-I of the kernel's quarter K(m, n), m <= Nx/2, n <= Ny/2
/// (zero beyond the grid), made in place (no temporary beyond the spectrum itself).
std::vector<double> kernel_spectrum(const Deformation& d, double hx, double hy, std::size_t Nx, std::size_t Ny) {
    const std::size_t cols = Nx / 2 + 1, rows = Ny / 2 + 1;
    const std::size_t nx = static_cast<std::size_t>(d.nx()), ny = static_cast<std::size_t>(d.ny());
    std::vector<double> khat(cols * rows, 0.0);
    for (std::size_t n = 0; n < ny; ++n)
        for (std::size_t m = 0; m < nx; ++m)
            khat[n * cols + m] = cell_influence(static_cast<int>(m) * hx, static_cast<int>(n) * hy, hx, hy);
    even_spectrum_2d(khat.data(), rows, cols);
    const double scale = 1.0 / static_cast<double>(Nx * Ny);
    for (double& v : khat) v *= scale;
    return khat;
}

/// The spectrum of grid (nx, ny, hx, hy), shared while some FftDeformation holds it (not kept after: a solve frees
/// its operators before the result's fields are made; rebuilding it costs about one deformation evaluation).
std::shared_ptr<const std::vector<double>> shared_kernel_spectrum(const Deformation& d, double hx, double hy,
                                                                  std::size_t Nx, std::size_t Ny) {
    using Key = std::tuple<int, int, double, double>;
    static std::mutex m;
    static std::map<Key, std::weak_ptr<const std::vector<double>>> cache;
    std::lock_guard<std::mutex> lock(m);
    for (auto it = cache.begin(); it != cache.end();) it = it->second.expired() ? cache.erase(it) : std::next(it);
    std::weak_ptr<const std::vector<double>>& slot = cache[Key{d.nx(), d.ny(), hx, hy}];
    std::shared_ptr<const std::vector<double>> s = slot.lock();
    if (!s) {
        s = std::make_shared<const std::vector<double>>(kernel_spectrum(d, hx, hy, Nx, Ny));
        slot = s;
    }
    return s;
}
}  // namespace

FftDeformation::FftDeformation(int nx, int ny, double hx, double hy, int threads, std::shared_ptr<DcFftWorkspace> workspace)
    : Deformation(nx, ny, hx, hy),
      workspace_(workspace ? std::move(workspace) : std::make_shared<DcFftWorkspace>()),
      plans_(&DcFftPlans::get(fft_size(nx), fft_size(ny), static_cast<std::size_t>(ny), threads, *workspace_)),
      khat_(shared_kernel_spectrum(*this, hx, hy, plans_->Nx, plans_->Ny)) {}

std::size_t FftDeformation::fft_size(int n) { return 2 * fft_friendly_size(static_cast<std::size_t>(n - 1)); }

void FftDeformation::reserve(DcFftWorkspace& workspace, int nx, int ny, int threads) {
    workspace.reserve(fft_size(nx), fft_size(ny), static_cast<std::size_t>(ny), threads);
}

void FftDeformation::apply(const std::vector<double>& P, std::vector<double>& W) const {
    const std::size_t nx = static_cast<std::size_t>(nx_), ny = static_cast<std::size_t>(ny_);
    const std::size_t Nx = plans_->Nx, Ny = plans_->Ny, kx = plans_->kx, B = kColumnBlock;
    std::complex<double>* b = workspace_->buffer(kx * ny);  // reserved by the constructor
    // 1. the ny real rows (zero beyond nx), transformed along x.
    for (std::size_t j = 0; j < ny; ++j) {
        double* row = reinterpret_cast<double*>(b + j * kx);
        std::copy(P.begin() + static_cast<std::ptrdiff_t>(j * nx), P.begin() + static_cast<std::ptrdiff_t>((j + 1) * nx), row);
        std::fill(row + nx, row + Nx, 0.0);
    }
    plans_->rows_forward(b);
    // 2. blocks of B columns: gathered with the Ny - ny zero padding rows, y transforms, product with the kernel
    // spectrum (row g of the full spectrum is row min(g, Ny - g) of the quarter), inverse, the ny rows put back.
    const double* kh = khat_->data();
    const std::size_t blocks = (kx + B - 1) / B;
    const int threads = blocks >= 8 ? std::min(plans_->threads, static_cast<int>(blocks)) : 1;
    workspace_->reserve(Nx, Ny, ny, threads);  // grown before the threads share the workspace (no-op once it is)
    for_each_row(0, static_cast<int>(blocks), threads, [&](int blk, int t) {
        const std::size_t c0 = static_cast<std::size_t>(blk) * B, w = std::min(B, kx - c0);
        std::complex<double>* s = workspace_->block(t, Ny * B);
        for (std::size_t g = 0; g < ny; ++g) std::copy(b + g * kx + c0, b + g * kx + c0 + w, s + g * B);
        for (std::size_t g = ny; g < Ny; ++g) std::fill(s + g * B, s + g * B + w, std::complex<double>(0.0, 0.0));
        plans_->columns_forward(s, w);
        for (std::size_t g = 0; g < Ny; ++g) {
            const double* krow = kh + std::min(g, Ny - g) * kx + c0;
            std::complex<double>* srow = s + g * B;
            for (std::size_t c = 0; c < w; ++c) srow[c] *= krow[c];
        }
        plans_->columns_backward(s, w);
        for (std::size_t g = 0; g < ny; ++g) std::copy(s + g * B, s + g * B + w, b + g * kx + c0);
    });
    // 3. inverse x transforms of the ny rows of data; the first nx values of each are W.
    plans_->rows_backward(b);
    W.resize(P.size());
    for (std::size_t j = 0; j < ny; ++j) {
        const double* row = reinterpret_cast<const double*>(b + j * kx);
        std::copy(row, row + nx, W.begin() + static_cast<std::ptrdiff_t>(j * nx));
    }
}

std::unique_ptr<Deformation> make_deformation(DeformationMethod method, int nx, int ny, double hx, double hy,
                                              int threads, std::shared_ptr<DcFftWorkspace> workspace) {
    if (method == DeformationMethod::Direct) return std::make_unique<DirectDeformation>(nx, ny, hx, hy);
    return std::make_unique<FftDeformation>(nx, ny, hx, hy, threads, std::move(workspace));
}

}  // namespace tribodyn::ehl
