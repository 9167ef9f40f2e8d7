// Writing output files atomically: content goes to a temporary name in the same directory and is
// renamed over the final name only when complete, so a crash or an error never leaves a partial
// file.
#pragma once

#include <functional>
#include <ostream>
#include <string>

namespace libmatch {

// Calls writer(stream) on a temporary file beside `path`, then renames it to `path`. Throws
// InputError naming the file if it cannot be written; the temporary is removed on failure.
void WriteFileAtomically(const std::string& path, const std::function<void(std::ostream&)>& writer,
                         bool binary = false);

// Throws InputError naming `path` unless a file can be written there (not empty, not a directory,
// in an existing, writable directory). Programs call it before long computations.
void CheckWritable(const std::string& path);

// For code that writes a file by name itself (e.g. an image library): hands out a temporary path;
// Commit() renames it to the final path; destruction without Commit() removes the temporary.
class AtomicPath {
 public:
  explicit AtomicPath(std::string final_path);
  ~AtomicPath();
  AtomicPath(const AtomicPath&) = delete;
  AtomicPath& operator=(const AtomicPath&) = delete;
  const std::string& temporary() const { return temporary_; }
  void Commit();

 private:
  std::string final_;
  std::string temporary_;
  bool committed_ = false;
};

}  // namespace libmatch
