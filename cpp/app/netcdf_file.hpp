#pragma once
// Minimal checked wrapper over the netCDF-4 C API for writing result files. Every call is checked;
// a failure throws std::runtime_error naming the call and the variable. The file is built in memory and
// written out by close() with plain writes, so that a full disk is an error like any other (HDF5's own
// writes failing on a full disk crash the process at exit).
#include <string>
#include <vector>

namespace tribodyn::app {

/// The netCDF-C library's version string (nc_inq_libvers).
std::string netcdf_library_version();

class NetcdfFile {
public:
    explicit NetcdfFile(const std::string& path);  ///< a netCDF-4 file in memory, written to path by close()
    ~NetcdfFile();
    NetcdfFile(const NetcdfFile&) = delete;
    NetcdfFile& operator=(const NetcdfFile&) = delete;

    int dimension(const std::string& name, size_t length);
    void global_attribute(const std::string& name, const std::string& value);
    void global_attribute(const std::string& name, double value);
    void global_attribute(const std::string& name, long long value);
    /// Each writer defines the variable over the dimension ids and writes it; returns its id, to which
    /// text_attribute adds attributes (empty values are skipped).
    int write_double(const std::string& name, const std::vector<int>& dims, const std::vector<double>& data);
    int write_int64(const std::string& name, const std::vector<int>& dims, const std::vector<long long>& data);
    /// Booleans as bytes with dtype = "bool", which xarray reads back as booleans.
    int write_bool(const std::string& name, const std::vector<int>& dims, const std::vector<long long>& data);
    int write_strings(const std::string& name, const std::vector<int>& dims, const std::vector<std::string>& values);
    void text_attribute(int var, const std::string& name, const std::string& value);
    void close();

private:
    int define(const std::string& name, int type, const std::vector<int>& dims);
    void check(int status, const std::string& what) const;
    std::string path_;
    int id_ = -1;
};

}  // namespace tribodyn::app
