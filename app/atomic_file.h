#pragma once
// An output file that appears whole or not at all: written to a temporary name
// beside the target, renamed on Commit(), removed if never committed.

#include <fstream>
#include <string>

namespace lksim {

class AtomicFile {
 public:
  explicit AtomicFile(std::string path);  // creates parent folders; throws on failure
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  std::ostream& stream() { return out_; }
  void Commit();  // flushes, checks for write errors, renames; throws on failure
  const std::string& path() const { return path_; }

 private:
  std::string path_, tmp_;
  std::ofstream out_;
  bool committed_ = false;
};

// Writes a whole string atomically.
void WriteFileAtomically(const std::string& path, const std::string& contents);

}  // namespace lksim
