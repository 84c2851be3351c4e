#pragma once
// An output file that appears whole or not at all: written under a temporary
// name beside the target and renamed on commit(); removed if never committed.
#include <fstream>
#include <string>

namespace rescue::experiments {

class AtomicFile {
 public:
  explicit AtomicFile(std::string path);
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  std::ostream& stream() { return out_; }
  void commit();  // throws std::runtime_error if the data could not be written

 private:
  std::string path_, temp_;
  std::ofstream out_;
  bool committed_ = false;
};

// Writes `text` to `path` atomically.
void write_file_atomically(const std::string& path, const std::string& text);

}  // namespace rescue::experiments
