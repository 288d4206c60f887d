#pragma once
// Text and number helpers of the run summary, each the counterpart of what python/tribodyn/summary.py
// uses, so that both front ends print the same characters from the same results: Python's format() of a
// float, str.ljust in code points (µ, ², μ are one character), NumPy's pairwise sum behind nanmean.
#include <string>
#include <vector>

namespace tribodyn::app::summary {

/// format(x * scale, spec) for spec ".<n>f" or ".<n>g"; "n/a" when x is not finite.
std::string num(double x, double scale, const char* spec);
/// Python's format(x, spec) for a finite x (".<n>f", ".<n>g").
std::string format(double x, const char* spec);
/// The header, a dashed rule and the rows, columns padded to their widest cell, two spaces apart.
std::string table(const std::vector<std::string>& header, const std::vector<std::vector<std::string>>& rows);

/// numpy.nanmax / nanmin / nanmean of the values (NaN when all are NaN).
double nanmax(const std::vector<double>& v);
double nanmin(const std::vector<double>& v);
double nanmean(const std::vector<double>& v);
/// Index of the first largest / smallest non-NaN value (numpy.nanargmax / nanargmin), -1 if all are NaN.
long nanargmax(const std::vector<double>& v);
long nanargmin(const std::vector<double>& v);

}  // namespace tribodyn::app::summary
