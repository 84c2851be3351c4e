#pragma once
// The files a scenario names (a mode's graph file, an attack's samples CSV): where a name
// resolves, and whose bytes are parsed. A campaign reads (and hashes) each file once and
// pins those bytes, so that every run parses the same bytes whatever happens to the files
// on disk meanwhile (docs/campaign.md, "Resume").
#include <cstdint>
#include <filesystem>
#include <map>
#include <string>

namespace rescue::experiments {

class JsonReader;

// File bytes by input_file_key.
using PinnedFiles = std::map<std::string, std::string>;

// One spelling per file, whatever the working directory: absolute, lexically normal.
std::string input_file_key(const std::filesystem::path& path);

struct InputFiles {
  std::filesystem::path base_dir;       // relative names resolve here
  const PinnedFiles* pinned = nullptr;  // bytes to parse instead of the disk's, when it has them

  // The name at r: an absolute one as given, a relative one against base_dir (a name
  // holding a NUL is refused at r: detail::input_path).
  std::filesystem::path path(const JsonReader& name) const;
  // The pinned bytes of `path`, or nullptr: then the file is read from disk.
  const std::string* pinned_bytes(const std::filesystem::path& path) const;
  // The bytes of `path` (pinned, or read from disk), refused past max_bytes like
  // read_text_file. Throws core::InputError naming the file.
  std::string read(const std::filesystem::path& path, std::uintmax_t max_bytes) const;
};

}  // namespace rescue::experiments
