#include "result_file.hpp"

#include <stdlib.h>
#include <sys/statvfs.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <map>
#include <stdexcept>
#include <system_error>

#include "netcdf_file.hpp"
#include "tribodyn/errors.hpp"

namespace tribodyn::app {

namespace {
using studies::ArrayType;

// The dimensions of a multi-dimensional `time` array (a time per sample of each point of a sweep), or none.
// Such a time is a CF auxiliary coordinate: every array over all of its dimensions names it in a
// `coordinates` attribute, so that readers (xarray) attach it, e.g. ds.dte.plot(x="time").
std::vector<std::string> auxiliary_time_dims(const studies::ResultSet& s) {
    for (const auto& a : s.arrays())
        if (a.name == "time" && !(a.dims.size() == 1 && a.dims[0] == "time")) return a.dims;
    return {};
}

bool spans(const std::vector<std::string>& dims, const std::vector<std::string>& of) {
    for (const auto& d : of)
        if (std::find(dims.begin(), dims.end(), d) == dims.end()) return false;
    return true;
}

void write_netcdf(const std::string& path, const studies::ResultSet& s) {
    NetcdfFile f(path);
    std::map<std::string, int> dim;
    for (const auto& [name, size] : s.dimensions()) dim[name] = f.dimension(name, size);
    const auto time_dims = auxiliary_time_dims(s);
    for (const auto& a : s.arrays()) {
        std::vector<int> ids;
        for (const auto& d : a.dims) ids.push_back(dim.at(d));
        int v = -1;
        switch (a.type) {
            case ArrayType::Double: v = f.write_double(a.name, ids, a.values); break;
            case ArrayType::Int64: v = f.write_int64(a.name, ids, a.integers); break;
            case ArrayType::Bool: v = f.write_bool(a.name, ids, a.integers); break;
            case ArrayType::String: v = f.write_strings(a.name, ids, a.strings); break;
        }
        f.text_attribute(v, "units", a.units);
        f.text_attribute(v, "long_name", a.long_name);
        if (!time_dims.empty() && a.name != "time" && spans(a.dims, time_dims)) f.text_attribute(v, "coordinates", "time");
    }
    for (const auto& at : s.attributes()) {
        if (at.type == ArrayType::Double) f.global_attribute(at.name, at.number);
        else if (at.type == ArrayType::Int64) f.global_attribute(at.name, at.integer);
        else f.global_attribute(at.name, at.text);
    }
    f.close();
}
/// "; only N bytes are free on its file system" when the folder of `out` has less than 1 MiB free, else "".
std::string full_disk_note(const std::filesystem::path& out) {
    struct statvfs fs {};
    const std::string folder = out.has_parent_path() ? out.parent_path().string() : ".";
    if (::statvfs(folder.c_str(), &fs) != 0) return "";
    const unsigned long long free_bytes = (unsigned long long)fs.f_bavail * fs.f_frsize;
    return free_bytes < (1ull << 20) ? "; only " + std::to_string(free_bytes) + " bytes are free on its file system" : "";
}
}  // namespace

void check_output_path(const std::string& path, const std::vector<std::string>& inputs) {
    namespace fs = std::filesystem;
    const std::string head = "-o " + path + ": ";
    std::error_code ec;
    const fs::path out(path);
    const fs::file_status st = fs::status(out, ec);
    if (fs::is_directory(st)) throw InputError(head + "a directory; expected a results file name (e.g. " +
                                               (out / "results.nc").string() + ")");
    if (fs::exists(st) && !fs::is_regular_file(st))
        throw InputError(head + "not a regular file (a device, FIFO or socket): not replaced; expected a results file name");
    for (const auto& in : inputs)
        if (!in.empty() && fs::exists(st) && fs::equivalent(out, in, ec))
            throw InputError(head + "is the case file or a data file it reads (" + in +
                             "): not overwritten; expected a results file name");
    const fs::path folder = out.has_parent_path() ? out.parent_path() : fs::path(".");
    fs::path existing = folder;  // the nearest folder that exists (the rest is made when writing)
    while (!fs::exists(existing, ec) && existing.has_parent_path() && existing != existing.parent_path())
        existing = existing.parent_path();
    if (fs::exists(existing, ec) && !fs::is_directory(existing, ec))
        throw InputError(head + existing.string() + " is not a folder; expected a results file in a folder");
    // A probe file says what permissions alone do not (a read-only mount; root on sysfs).
    std::string probe = (existing / ".tribodyn-probe-XXXXXX").string();
    const int fd = ::mkstemp(probe.data());
    if (fd < 0)
        throw InputError(head + "the folder " + existing.string() + " is not writable (" + std::strerror(errno) + ")");
    ::close(fd);
    ::unlink(probe.c_str());
}

void write_result_file(const std::string& path, const studies::ResultSet& results,
                       const std::vector<std::string>& inputs) {
    namespace fs = std::filesystem;
    std::vector<std::string> protect = inputs;  // and the files the results say they were made from
    for (const auto& at : results.attributes())
        if (at.name == "case_source" || at.name == "case_data_source") protect.push_back(at.text);
    check_output_path(path, protect);
    const fs::path out(path);
    std::error_code made;
    if (out.has_parent_path()) fs::create_directories(out.parent_path(), made);
    if (made) throw InputError("-o " + path + ": cannot make the folder " + out.parent_path().string() + " (" + made.message() + ")");
    // Same folder (rename stays atomic on one file system); the pid keeps concurrent runs apart.
    const fs::path tmp = out.string() + "." + std::to_string(::getpid()) + ".partial";
    try {
        write_netcdf(tmp.string(), results);
        fs::rename(tmp, out);
    } catch (const std::exception& e) {
        std::error_code ignored;
        fs::remove(tmp, ignored);
        // NetCDF-4 reports a full disk as "Permission denied": the free space says what happened.
        throw std::runtime_error(path + ": the results file could not be written (" + e.what() + ")" +
                                 full_disk_note(out) + "; nothing was replaced");
    }
}

}  // namespace tribodyn::app
