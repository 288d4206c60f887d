#include "netcdf_file.hpp"

#include <fcntl.h>
#include <netcdf.h>
#include <netcdf_mem.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <stdexcept>

namespace tribodyn::app {

std::string netcdf_library_version() { return nc_inq_libvers(); }

NetcdfFile::NetcdfFile(const std::string& path) : path_(path) {
    check(nc_create_mem(path.c_str(), NC_NETCDF4, 1 << 20, &id_), "nc_create_mem");
}

NetcdfFile::~NetcdfFile() {
    if (id_ >= 0) nc_abort(id_);  // not closed: a call failed; the file in memory is discarded
}

void NetcdfFile::check(int status, const std::string& what) const {
    if (status != NC_NOERR)
        throw std::runtime_error(path_ + ": netCDF " + what + " failed: " + nc_strerror(status));
}

int NetcdfFile::dimension(const std::string& name, size_t length) {
    int d = -1;
    check(nc_def_dim(id_, name.c_str(), length, &d), "nc_def_dim(" + name + ")");
    return d;
}

void NetcdfFile::global_attribute(const std::string& name, const std::string& value) {
    text_attribute(NC_GLOBAL, name, value);
}

void NetcdfFile::global_attribute(const std::string& name, double value) {
    check(nc_put_att_double(id_, NC_GLOBAL, name.c_str(), NC_DOUBLE, 1, &value), "attribute " + name);
}

void NetcdfFile::global_attribute(const std::string& name, long long value) {
    check(nc_put_att_longlong(id_, NC_GLOBAL, name.c_str(), NC_INT64, 1, &value), "attribute " + name);
}

void NetcdfFile::text_attribute(int var, const std::string& name, const std::string& value) {
    if (value.empty() && var != NC_GLOBAL) return;
    check(nc_put_att_text(id_, var, name.c_str(), value.size(), value.c_str()), "attribute " + name);
}

int NetcdfFile::define(const std::string& name, int type, const std::vector<int>& dims) {
    int v = -1;
    check(nc_def_var(id_, name.c_str(), type, static_cast<int>(dims.size()), dims.data(), &v), "nc_def_var(" + name + ")");
    // zlib level 4 with the byte shuffle, as tribodyn.save writes (variable-length strings take no filter).
    if (!dims.empty() && type != NC_STRING)
        check(nc_def_var_deflate(id_, v, 1, 1, 4), "nc_def_var_deflate(" + name + ")");
    return v;
}

int NetcdfFile::write_double(const std::string& name, const std::vector<int>& dims, const std::vector<double>& data) {
    const int v = define(name, NC_DOUBLE, dims);
    check(nc_put_var_double(id_, v, data.data()), "nc_put_var(" + name + ")");
    return v;
}

int NetcdfFile::write_int64(const std::string& name, const std::vector<int>& dims, const std::vector<long long>& data) {
    const int v = define(name, NC_INT64, dims);
    check(nc_put_var_longlong(id_, v, data.data()), "nc_put_var(" + name + ")");
    return v;
}

int NetcdfFile::write_bool(const std::string& name, const std::vector<int>& dims, const std::vector<long long>& data) {
    const int v = define(name, NC_BYTE, dims);
    text_attribute(v, "dtype", "bool");
    std::vector<signed char> bytes(data.begin(), data.end());
    check(nc_put_var_schar(id_, v, bytes.data()), "nc_put_var(" + name + ")");
    return v;
}

int NetcdfFile::write_strings(const std::string& name, const std::vector<int>& dims,
                              const std::vector<std::string>& values) {
    const int v = define(name, NC_STRING, dims);
    std::vector<const char*> p;
    for (const auto& s : values) p.push_back(s.c_str());
    check(nc_put_var_string(id_, v, p.data()), "nc_put_var(" + name + ")");
    return v;
}

void NetcdfFile::close() {
    if (id_ < 0) return;
    const int id = id_;
    id_ = -1;
    NC_memio image{};
    check(nc_close_memio(id, &image), "nc_close_memio");
    const std::unique_ptr<void, void (*)(void*)> owned(image.memory, std::free);
    // Plain POSIX writes: a full disk (ENOSPC) or any error is reported here, the file left for the caller
    // to remove. Not HDF5's own writes: HDF5 1.10 hitting a full disk leaves a file it cannot close, and
    // crashes at exit closing it (SIGSEGV after the error line; measured in issue 14).
    const int fd = ::open(path_.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
    if (fd < 0) throw std::runtime_error(path_ + ": cannot create the file (" + std::strerror(errno) + ")");
    const char* p = static_cast<const char*>(image.memory);
    size_t left = image.size;
    while (left > 0) {
        const ssize_t n = ::write(fd, p, left);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) {
            const int err = n < 0 ? errno : ENOSPC;
            ::close(fd);
            throw std::runtime_error(path_ + ": write failed (" + std::strerror(err) + ")");
        }
        p += n;
        left -= size_t(n);
    }
    if (::fsync(fd) != 0 || ::close(fd) != 0)  // NFS and some file systems report a full disk only here
        throw std::runtime_error(path_ + ": write failed (" + std::strerror(errno) + ")");
}

}  // namespace tribodyn::app
