#include "libmatch/util/atomic_file.h"

#include <unistd.h>

#include <atomic>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>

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
    if (!out) throw std::runtime_error(path + ": cannot open for writing");
    writer(out);
    out.flush();
    if (!out) throw std::runtime_error(path + ": write failed");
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
  if (ec) throw std::runtime_error(final_ + ": cannot rename temporary file: " + ec.message());
  committed_ = true;
}

}  // namespace libmatch
