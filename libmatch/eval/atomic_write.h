// Writing result files so that a reader never sees a half-written one: the bytes go to a
// temporary file beside the destination, which is then renamed over it (atomic on POSIX).
#pragma once

#include <string>

namespace libmatch {

// Writes `content` to `path` via `path.tmp-<pid>` + rename. Creates missing parent directories.
// Throws InputError naming the path when the file cannot be written.
void WriteFileAtomically(const std::string& path, const std::string& content);

}  // namespace libmatch
