#include "libmatch/eval/output_file.h"

#include <filesystem>
#include <ostream>
#include <stdexcept>
#include <system_error>

#include "libmatch/util/atomic_file.h"
#include "libmatch/util/error.h"

namespace libmatch {

void WriteOutputFile(const std::string& path, const std::string& content) {
  namespace fs = std::filesystem;
  const fs::path target(path);
  std::error_code ec;
  if (target.has_parent_path()) fs::create_directories(target.parent_path(), ec);
  if (ec)
    throw InputError("cannot create directory " + target.parent_path().string() + ": " +
                     ec.message());
  try {
    WriteFileAtomically(
        path,
        [&](std::ostream& out) {
          out.write(content.data(), static_cast<std::streamsize>(content.size()));
        },
        /*binary=*/true);
  } catch (const std::runtime_error& error) {
    throw InputError(error.what());
  }
}

}  // namespace libmatch
