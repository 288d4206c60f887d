#include "summary_format.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>

namespace tribodyn::app::summary {

std::string format(double x, const char* spec) {
    // spec ".<n>f" or ".<n>g": C's %.*f / %.*g print what Python's format() prints for a finite float.
    const char kind = spec[std::char_traits<char>::length(spec) - 1];
    if (spec[0] != '.' || (kind != 'f' && kind != 'g')) throw std::logic_error(std::string("summary format ") + spec);
    const int digits = std::atoi(spec + 1);
    char buf[64];
    std::snprintf(buf, sizeof buf, kind == 'f' ? "%.*f" : "%.*g", digits, x);
    return buf;
}

std::string num(double x, double scale, const char* spec) {
    return std::isfinite(x) ? format(x * scale, spec) : "n/a";
}

namespace {
/// Characters (UTF-8 code points), as Python's len() of the text.
std::size_t width(const std::string& s) {
    std::size_t n = 0;
    for (unsigned char ch : s) n += (ch & 0xC0) != 0x80;
    return n;
}

std::string row(const std::vector<std::string>& cells, const std::vector<std::size_t>& widths) {
    std::string line;
    for (std::size_t i = 0; i < cells.size(); ++i) {
        if (i) line += "  ";
        line += cells[i] + std::string(widths[i] - width(cells[i]), ' ');
    }
    return line.erase(line.find_last_not_of(' ') + 1);
}

/// NumPy's pairwise summation of float64 (numpy/_core/src/umath/loops_utils.h.src, blocks of 128, 8 partial
/// sums), so that a mean here is the same double as NumPy's.
double pairwise_sum(const double* a, std::size_t n) {
    if (n < 8) {
        double s = 0.0;
        for (std::size_t i = 0; i < n; ++i) s += a[i];
        return s;
    }
    if (n <= 128) {
        double r[8];
        for (int j = 0; j < 8; ++j) r[j] = a[j];
        std::size_t i = 8;
        for (; i < n - n % 8; i += 8)
            for (int j = 0; j < 8; ++j) r[j] += a[i + j];
        double s = ((r[0] + r[1]) + (r[2] + r[3])) + ((r[4] + r[5]) + (r[6] + r[7]));
        for (; i < n; ++i) s += a[i];
        return s;
    }
    std::size_t half = n / 2;
    half -= half % 8;
    return pairwise_sum(a, half) + pairwise_sum(a + half, n - half);
}
}  // namespace

std::string table(const std::vector<std::string>& header, const std::vector<std::vector<std::string>>& rows) {
    std::vector<std::size_t> widths;
    for (std::size_t i = 0; i < header.size(); ++i) {
        std::size_t w = width(header[i]);
        for (const auto& r : rows) w = std::max(w, width(r[i]));
        widths.push_back(w);
    }
    std::vector<std::string> rule;
    for (std::size_t w : widths) rule.emplace_back(w, '-');
    std::string out = row(header, widths) + "\n" + row(rule, widths);
    for (const auto& r : rows) out += "\n" + row(r, widths);
    return out;
}

double nanmax(const std::vector<double>& v) {
    const long i = nanargmax(v);
    return i < 0 ? NAN : v[std::size_t(i)];
}

double nanmin(const std::vector<double>& v) {
    const long i = nanargmin(v);
    return i < 0 ? NAN : v[std::size_t(i)];
}

double nanmean(const std::vector<double>& v) {
    std::vector<double> finite_or_zero(v);   // numpy.nanmean: NaN -> 0, sum / count of the others
    std::size_t count = 0;
    for (double& x : finite_or_zero) {
        if (std::isnan(x)) x = 0.0;
        else ++count;
    }
    return count ? pairwise_sum(finite_or_zero.data(), finite_or_zero.size()) / double(count) : NAN;
}

long nanargmax(const std::vector<double>& v) {
    long best = -1;
    for (std::size_t i = 0; i < v.size(); ++i)
        if (!std::isnan(v[i]) && (best < 0 || v[i] > v[std::size_t(best)])) best = long(i);
    return best;
}

long nanargmin(const std::vector<double>& v) {
    long best = -1;
    for (std::size_t i = 0; i < v.size(); ++i)
        if (!std::isnan(v[i]) && (best < 0 || v[i] < v[std::size_t(best)])) best = long(i);
    return best;
}

}  // namespace tribodyn::app::summary
