// Elastic deformation: cell kernel, direct summation and DC-FFT (FFTW3).
#include "tribodyn/ehl/deformation.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <map>
#include <mutex>
#include <tuple>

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

Deformation::Deformation(int nx, int ny, double hx, double hy)
    : nx_(nx), ny_(ny), hx_(hx), hy_(hy), kernel_(static_cast<std::size_t>(nx) * ny) {
    if (nx < 2 || ny < 2 || !(hx > 0) || !(hy > 0)) throw InputError("Deformation: grid must be at least 2x2 with positive spacing");
    for (int j = 0; j < ny; ++j)
        for (int i = 0; i < nx; ++i) kernel_[static_cast<std::size_t>(j) * nx + i] = cell_influence(i * hx, j * hy, hx, hy);
}

double Deformation::K(int di, int dj) const {
    return kernel_[static_cast<std::size_t>(std::abs(dj)) * nx_ + std::abs(di)];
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
/// Kernel spectrum of the even cyclic kernel on the plans' Nx x Ny grid (real), divided by Nx Ny. Made with
/// the serial plans whatever the solve's thread count, so a shared spectrum is the same bits for every count.
std::vector<double> kernel_spectrum(const Deformation& d, std::size_t Nx, std::size_t Ny) {
    const DcFftPlans& plans = DcFftPlans::get(Nx, Ny, static_cast<std::size_t>(d.ny()), 1);
    const std::size_t kx = plans.kx;
    FftwBuffer buf = make_fftw_buffer(kx * Ny);
    const long lx = static_cast<long>(Nx), ly = static_cast<long>(Ny);
    for (long n = 0; n < ly; ++n) {
        const long dn = n <= ly / 2 ? n : n - ly;
        if (std::abs(dn) > d.ny() - 1) continue;  // padding beyond the grid: zero
        double* row = reinterpret_cast<double*>(buf.get() + static_cast<std::size_t>(n) * kx);
        for (long m = 0; m < lx; ++m) {
            const long dm = m <= lx / 2 ? m : m - lx;
            row[m] = std::abs(dm) > d.nx() - 1 ? 0.0 : d.K(static_cast<int>(dm), static_cast<int>(dn));
        }
    }
    plans.all_rows_forward(buf.get());
    plans.columns_forward(buf.get());
    std::vector<double> khat(kx * Ny);
    const double scale = 1.0 / static_cast<double>(Nx * Ny);
    for (std::size_t k = 0; k < khat.size(); ++k) khat[k] = buf[k].real() * scale;
    return khat;
}

/// The spectrum of grid (nx, ny, hx, hy), shared while some FftDeformation holds it (not kept after: at
/// 2049^2 it is 67 MB, and a solve frees its operators before the result's fields are made; rebuilding it
/// costs about one deformation evaluation).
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
        s = std::make_shared<const std::vector<double>>(kernel_spectrum(d, Nx, Ny));
        slot = s;
    }
    return s;
}
}  // namespace

FftDeformation::FftDeformation(int nx, int ny, double hx, double hy, int threads)
    : Deformation(nx, ny, hx, hy),
      plans_(&DcFftPlans::get(2 * fft_friendly_size(static_cast<std::size_t>(nx - 1)),
                              2 * fft_friendly_size(static_cast<std::size_t>(ny - 1)), static_cast<std::size_t>(ny),
                              threads)),
      khat_(shared_kernel_spectrum(*this, hx, hy, plans_->Nx, plans_->Ny)),
      buffer_(make_fftw_buffer(plans_->kx * plans_->Ny)) {}

void FftDeformation::apply(const std::vector<double>& P, std::vector<double>& W) const {
    const std::size_t nx = static_cast<std::size_t>(nx_), ny = static_cast<std::size_t>(ny_);
    const std::size_t Nx = plans_->Nx, Ny = plans_->Ny, kx = plans_->kx;
    std::complex<double>* b = buffer_.get();
    // 1. the ny real rows (zero beyond nx), transformed along x.
    for (std::size_t j = 0; j < ny; ++j) {
        double* row = reinterpret_cast<double*>(b + j * kx);
        std::copy(P.begin() + static_cast<std::ptrdiff_t>(j * nx), P.begin() + static_cast<std::ptrdiff_t>((j + 1) * nx), row);
        std::fill(row + nx, row + Nx, 0.0);
    }
    plans_->rows_forward(b);
    // 2. the padding rows zero (they hold the last call's columns), y transforms, kernel product, inverse.
    std::fill(b + ny * kx, b + Ny * kx, std::complex<double>(0.0, 0.0));
    plans_->columns_forward(b);
    const double* kh = khat_->data();
    for (std::size_t k = 0; k < kx * Ny; ++k) b[k] *= kh[k];
    plans_->columns_backward(b);
    // 3. inverse x transforms of the ny rows of data; the first nx values of each are W.
    plans_->rows_backward(b);
    W.resize(P.size());
    for (std::size_t j = 0; j < ny; ++j) {
        const double* row = reinterpret_cast<const double*>(b + j * kx);
        std::copy(row, row + nx, W.begin() + static_cast<std::ptrdiff_t>(j * nx));
    }
}

std::unique_ptr<Deformation> make_deformation(DeformationMethod method, int nx, int ny, double hx, double hy,
                                              int threads) {
    if (method == DeformationMethod::Direct) return std::make_unique<DirectDeformation>(nx, ny, hx, hy);
    return std::make_unique<FftDeformation>(nx, ny, hx, hy, threads);
}

}  // namespace tribodyn::ehl
