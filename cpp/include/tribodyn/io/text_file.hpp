#pragma once
// Reading a case or data file named in input: only a regular file of at most max_text_bytes is read, so a
// path to a directory, a device (/dev/zero, /dev/urandom), a FIFO or a huge file is an InputError naming
// the file, not a hang or std::bad_alloc. Both front ends read every case and data file through this.
#include <string>

namespace tribodyn::io {

/// The file's bytes. InputError "path: cannot read <what>: <reason>; expected ..." when it is missing, not
/// readable, not a regular file or larger than max_text_bytes (text_limits.hpp).
std::string read_text_file(const std::string& path, const std::string& what);

}  // namespace tribodyn::io
