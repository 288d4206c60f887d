#pragma once
// Writes any study's ResultSet as NetCDF-4, atomically: into a temporary file beside the target, renamed
// over it only when complete, so an interrupted or failed run never leaves a truncated results file.
#include <string>
#include <vector>

#include "tribodyn/studies/result_arrays.hpp"

namespace tribodyn::app {

/// InputError "-o PATH: ..." unless PATH can become the results file without losing data: not an existing
/// directory, device, FIFO or socket, not one of `inputs` (the case file, its data files), and in a folder
/// that exists (or can be made) and is writable. Checked before a run and again when writing.
void check_output_path(const std::string& path, const std::vector<std::string>& inputs);

/// check_output_path() (inputs: also the case_source and case_data_source the results name), then the write.
void write_result_file(const std::string& path, const studies::ResultSet& results,
                       const std::vector<std::string>& inputs = {});

}  // namespace tribodyn::app
