#include "tribodyn/io/text_file.hpp"

#include <sys/stat.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>

#include "tribodyn/errors.hpp"
#include "tribodyn/io/text_limits.hpp"

namespace tribodyn::io {

std::string read_text_file(const std::string& path, const std::string& what) {
    const std::string head = path + ": cannot read " + what + ": ";
    struct stat st {};
    if (::stat(path.c_str(), &st) != 0) throw InputError(head + std::strerror(errno) + "; expected a TOML file");
    if (S_ISDIR(st.st_mode)) throw InputError(head + "a directory; expected a TOML file");
    if (!S_ISREG(st.st_mode))  // a device or FIFO may never end (/dev/zero) or block
        throw InputError(head + "not a regular file (a device, FIFO or socket); expected a TOML file");
    if (std::size_t(st.st_size) > max_text_bytes)
        throw InputError(head + std::to_string(st.st_size) + " bytes; expected a TOML file of at most " +
                         std::to_string(max_text_bytes) + " bytes (is this the right file?)");
    std::ifstream f(path, std::ios::binary);
    if (!f) throw InputError(head + std::strerror(errno) + "; expected a readable TOML file");
    // At most one byte beyond the limit, should the file grow while it is read.
    std::string text(max_text_bytes + 1, '\0');
    f.read(text.data(), std::streamsize(text.size()));
    if (f.bad()) throw InputError(head + "read error; expected a readable TOML file");
    text.resize(std::size_t(f.gcount()));
    return text;
}

}  // namespace tribodyn::io
