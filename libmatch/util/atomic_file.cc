#include "libmatch/util/atomic_file.h"

#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "libmatch/util/error.h"

namespace libmatch {
namespace {

std::string TemporaryName(const std::string& path) {
  static std::atomic<int> counter{0};
  return path + ".tmp-" + std::to_string(::getpid()) + "-" + std::to_string(counter++);
}

}  // namespace

void WriteFileAtomically(const std::string& path, const std::function<void(std::ostream&)>& writer,
                         bool binary) {
  AtomicPath target(path);
  {
    std::ofstream out(target.temporary(), binary ? std::ios::binary : std::ios::out);
    if (!out) throw InputError(path + ": cannot open for writing (" + std::strerror(errno) + ")");
    writer(out);
    out.flush();
    if (!out) throw InputError(path + ": write failed (" + std::strerror(errno) + ")");
  }
  target.Commit();
}

AtomicPath::AtomicPath(std::string final_path)
    : final_(std::move(final_path)), temporary_(TemporaryName(final_)) {}

AtomicPath::~AtomicPath() {
  if (!committed_) std::remove(temporary_.c_str());
}

void AtomicPath::Commit() {
  std::error_code ec;
  std::filesystem::rename(temporary_, final_, ec);
  if (ec)
    throw InputError(final_ +
                     ": cannot write (rename of the temporary file failed: " + ec.message() + ")");
  committed_ = true;
}

void CheckWritable(const std::string& path) {
  namespace fs = std::filesystem;
  if (path.empty()) throw InputError("an output file name is empty");
  std::error_code ec;
  if (fs::is_directory(path, ec)) throw InputError(path + ": is a directory, not an output file");
  const fs::path parent = fs::path(path).parent_path();
  if (!parent.empty() && !fs::is_directory(parent, ec))
    throw InputError(path + ": cannot write: directory " + parent.string() + " does not exist");
  // The real test: create (and remove) a file where the temporary will go.
  const std::string probe = TemporaryName(path);
  {
    std::ofstream out(probe);
    if (!out) throw InputError(path + ": cannot write (" + std::strerror(errno) + ")");
  }
  std::remove(probe.c_str());
}

}  // namespace libmatch
