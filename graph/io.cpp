#include "graph/io.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/input_error.hpp"
#include "core/output_file.hpp"

namespace rescue::graph {
namespace fs = std::filesystem;
using core::InputError;

namespace {

std::string extension(const std::string& path) {
  std::string ext = fs::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return std::tolower(c); });
  return ext;
}

const char* kFormats = "a .json, .graphml, .dot, .gv or .npy graph file";

}  // namespace

Graph read_graph_file(const std::string& path) {
  if (path.find('\0') != std::string::npos)  // the file system would end the name there
    throw InputError(path, "", "expected a file name without a NUL character");
  std::error_code ec;
  const auto status = fs::status(path, ec);
  if (ec || !fs::exists(status)) throw InputError(path, "", "cannot open: no such file");
  if (!fs::is_regular_file(status)) throw InputError(path, "", "not a regular file");
  const auto size = fs::file_size(path, ec);
  if (ec) throw InputError(path, "", "cannot read file size");
  if (size > kMaxGraphFileBytes)
    throw InputError(path, "",
                     "file too large: " + std::to_string(size) + " bytes (limit " +
                         std::to_string(kMaxGraphFileBytes) + ")");
  const std::string ext = extension(path);
  if (ext != ".json" && ext != ".graphml" && ext != ".dot" && ext != ".gv" && ext != ".npy")
    throw InputError(path, "", std::string("unknown graph file extension: expected ") + kFormats);
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "", "cannot open for reading");
  // Read as far as the reader gets: a file is refused at its first offending element.
  if (ext == ".json") return read_graph_json(in, path);
  if (ext == ".graphml") return read_graphml(in, path);
  if (ext == ".dot" || ext == ".gv") return read_dot(in, path);
  std::string bytes(size, '\0');
  in.read(bytes.data(), static_cast<std::streamsize>(size));
  if (static_cast<std::uintmax_t>(in.gcount()) != size) throw InputError(path, "", "read failed");
  return parse_graph_npy(bytes, path);
}

Graph parse_graph_file(const std::string& bytes, const std::string& path) {
  const std::string ext = extension(path);
  if (ext != ".json" && ext != ".graphml" && ext != ".dot" && ext != ".gv" && ext != ".npy")
    throw InputError(path, "", std::string("unknown graph file extension: expected ") + kFormats);
  if (ext == ".json") return parse_graph_json(bytes, path);
  if (ext == ".npy") return parse_graph_npy(bytes, path);
  if (ext == ".graphml") return parse_graphml(bytes, path);
  return parse_dot(bytes, path);
}

void require_graph_extension(const std::string& path, const std::string& option) {
  const std::string ext = extension(path);
  if (ext != ".json" && ext != ".npy" && ext != ".graphml" && ext != ".dot" && ext != ".gv")
    throw InputError(path, option, std::string("unknown output extension: expected ") + kFormats);
}

std::string format_graph_file(const std::string& path, const Graph& g) {
  require_graph_extension(path, "");
  const std::string ext = extension(path);
  if (ext == ".json") return format_graph_json(g);
  if (ext == ".npy") return format_graph_npy(g);
  if (ext == ".graphml") return format_graphml(g);
  return format_dot(g);
}

void write_graph_file(const std::string& path, const Graph& g) {
  const std::string bytes = format_graph_file(path, g);
  core::write_output_file(path, "", bytes);
}

}  // namespace rescue::graph
