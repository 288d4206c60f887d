#pragma once
// The short report a tribodyn-run run ends with: the study's key results as a table and the warnings a user
// must know, computed from the results it writes. The same text as `tribodyn run` prints
// (python/tribodyn/summary.py: tribodyn.summary.report of the same results; tests/python/test_app_summary.py).
#include <string>

#include "tribodyn/studies/result_arrays.hpp"

namespace tribodyn::app {

/// "summary[: title]", the table, then a "warning: ..." line per warning; empty for a study without one.
std::string summary_report(const studies::ResultSet& results);

}  // namespace tribodyn::app
