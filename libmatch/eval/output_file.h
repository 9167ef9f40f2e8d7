// Result files of the evaluation and picture writers: parent directories are created, the bytes
// are written atomically through util/atomic_file.h (temporary name, then rename), and a failure
// becomes an InputError naming the file, which the programs report with exit code 2.
#pragma once

#include <string>

namespace libmatch {

void WriteOutputFile(const std::string& path, const std::string& content);

}  // namespace libmatch
