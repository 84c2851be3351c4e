// .npy adjacency matrices (NumPy format description, versions 1.0 and 2.0): magic
// "\x93NUMPY", version, little-endian header length (2 bytes in v1, 4 in v2), a
// Python dict literal {'descr': ..., 'fortran_order': ..., 'shape': (...)}, data.
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <map>
#include <sstream>

#include "core/input_error.hpp"
#include "graph/io.hpp"

namespace rescue::graph {
using core::InputError;

namespace {

struct Header {
  std::string descr;
  bool fortran = false;
  std::vector<long long> shape;
};

// Tiny parser for the header's dict literal: string keys; values are strings,
// True/False, or tuples of non-negative integers.
class DictParser {
 public:
  DictParser(const std::string& s, const std::string& name) : s_(s), name_(name) {}
  Header parse() {
    Header h;
    bool seen_descr = false, seen_fortran = false, seen_shape = false;
    expect('{');
    while (!peek('}')) {
      const std::string key = str();
      expect(':');
      bool* seen = key == "descr"           ? &seen_descr
                   : key == "fortran_order" ? &seen_fortran
                   : key == "shape"         ? &seen_shape
                                            : nullptr;
      if (!seen) fail("unknown header key '" + key + "'");
      if (*seen) fail("header key '" + key + "' given twice (expected each once)");
      *seen = true;
      if (key == "descr")
        h.descr = str();
      else if (key == "fortran_order")
        h.fortran = boolean();
      else
        h.shape = tuple();
      if (!peek('}')) expect(',');
    }
    expect('}');
    skip();  // the padding: spaces and the closing newline
    if (pos_ != s_.size())
      fail("text after the header dict (expected only spaces and a newline up to the data)");
    if (!seen_descr || !seen_fortran || !seen_shape)
      fail("header lacks one of 'descr', 'fortran_order', 'shape'");
    return h;
  }

 private:
  [[noreturn]] void fail(const std::string& what) const {
    throw InputError(name_, "npy header", what);
  }
  void skip() {
    while (pos_ < s_.size() && std::isspace(static_cast<unsigned char>(s_[pos_]))) ++pos_;
  }
  bool peek(char c) {
    skip();
    return pos_ < s_.size() && s_[pos_] == c;
  }
  void expect(char c) {
    if (!peek(c)) fail(std::string("malformed dict: expected '") + c + "'");
    ++pos_;
  }
  std::string str() {
    skip();
    if (pos_ >= s_.size() || (s_[pos_] != '\'' && s_[pos_] != '"'))
      fail("malformed dict: expected a string");
    const char q = s_[pos_++];
    const auto end = s_.find(q, pos_);
    if (end == std::string::npos) fail("malformed dict: unterminated string");
    std::string out = s_.substr(pos_, end - pos_);
    pos_ = end + 1;
    return out;
  }
  bool boolean() {
    skip();
    if (s_.compare(pos_, 4, "True") == 0) return pos_ += 4, true;
    if (s_.compare(pos_, 5, "False") == 0) return pos_ += 5, false;
    fail("malformed dict: expected True or False");
  }
  std::vector<long long> tuple() {
    expect('(');
    std::vector<long long> out;
    while (!peek(')')) {
      skip();
      std::size_t used = 0;
      long long v = -1;
      try {
        v = std::stoll(s_.substr(pos_, 20), &used);
      } catch (const std::exception&) {
        fail("malformed shape");
      }
      if (v < 0) fail("malformed shape");
      out.push_back(v);
      pos_ += used;
      if (!peek(')')) expect(',');
    }
    expect(')');
    return out;
  }
  const std::string& s_;
  const std::string& name_;
  std::size_t pos_ = 0;
};

enum class Type { f4, f8, i1, i2, i4, i8, u1, b1 };

const std::map<std::string, std::pair<Type, int>>& dtypes() {
  static const std::map<std::string, std::pair<Type, int>> m = {
      {"<f4", {Type::f4, 4}}, {"<f8", {Type::f8, 8}}, {"<i1", {Type::i1, 1}},
      {"|i1", {Type::i1, 1}}, {"<i2", {Type::i2, 2}}, {"<i4", {Type::i4, 4}},
      {"<i8", {Type::i8, 8}}, {"|u1", {Type::u1, 1}}, {"<u1", {Type::u1, 1}},
      {"|b1", {Type::b1, 1}}};
  return m;
}

template <typename T>
T load(const char* p) {
  T v;
  std::memcpy(&v, p, sizeof v);  // the host is little-endian (x86-64, AArch64)
  return v;
}

double entry(Type t, const char* p) {
  switch (t) {
    case Type::f4:
      return load<float>(p);
    case Type::f8:
      return load<double>(p);
    case Type::i1:
      return load<std::int8_t>(p);
    case Type::i2:
      return load<std::int16_t>(p);
    case Type::i4:
      return load<std::int32_t>(p);
    case Type::i8:
      return static_cast<double>(load<std::int64_t>(p));
    case Type::u1:
    case Type::b1:
      return load<std::uint8_t>(p);
  }
  return 0;
}

std::string at(long long i, long long j) {
  return "entry [" + std::to_string(i) + ", " + std::to_string(j) + "]";
}

std::string show(double v) {
  std::ostringstream o;
  o << v;
  return o.str();
}

}  // namespace

Graph parse_graph_npy(const std::string& bytes, const std::string& name) {
  static const char kMagic[] = "\x93NUMPY";
  if (bytes.size() < 10 || bytes.compare(0, 6, kMagic, 6) != 0)
    throw InputError(name, "byte 0", "bad magic: not a NumPy .npy file");
  const int major = static_cast<unsigned char>(bytes[6]);
  if (major != 1 && major != 2)
    throw InputError(name, "byte 6",
                     "unsupported .npy version " + std::to_string(major) + " (expected 1 or 2)");
  const std::size_t len_bytes = major == 1 ? 2 : 4;
  if (bytes.size() < 8 + len_bytes) throw InputError(name, "header", "truncated header");
  std::size_t header_len = 0;
  for (std::size_t k = 0; k < len_bytes; ++k)
    header_len |= static_cast<std::size_t>(static_cast<unsigned char>(bytes[8 + k])) << (8 * k);
  const std::size_t data_start = 8 + len_bytes + header_len;
  if (bytes.size() < data_start) throw InputError(name, "header", "truncated header");
  const Header h = DictParser(bytes.substr(8 + len_bytes, header_len), name).parse();
  const auto dt = dtypes().find(h.descr);
  if (dt == dtypes().end())
    throw InputError(
        name, "npy header",
        "unsupported dtype '" + h.descr + "' (expected <f4, <f8, <i1, <i2, <i4, <i8, |u1 or |b1)");
  if (h.fortran) throw InputError(name, "npy header", "Fortran-order array (expected C order)");
  if (h.shape.size() != 2 || h.shape[0] != h.shape[1]) {
    std::string s;
    for (auto v : h.shape) s += (s.empty() ? "" : ", ") + std::to_string(v);
    throw InputError(name, "npy header", "shape (" + s + "): expected a square 2-D matrix");
  }
  const long long n = h.shape[0];
  check_node_count(n, name, "npy header");
  const auto type = dt->second.first;  // not a structured binding: lambdas capture it below
  const auto size = dt->second.second;
  const std::size_t need = static_cast<std::size_t>(n) * n * size;
  if (bytes.size() - data_start < need)
    throw InputError(name, "data",
                     "truncated: expected " + std::to_string(need) + " bytes of data, found " +
                         std::to_string(bytes.size() - data_start));
  if (bytes.size() - data_start > need)
    throw InputError(name, "data",
                     "trailing bytes after the " + std::to_string(need) + " bytes of data");
  const char* data = bytes.data() + data_start;
  auto value = [&](long long i, long long j) { return entry(type, data + (i * n + j) * size); };
  Graph g{static_cast<int>(n), {}};
  for (long long i = 0; i < n; ++i)
    for (long long j = 0; j < n; ++j) {
      const double v = value(i, j);
      if (std::isnan(v)) throw InputError(name, at(i, j), "NaN (expected 0 or 1)");
      if (v != 0.0 && v != 1.0) throw InputError(name, at(i, j), show(v) + " (expected 0 or 1)");
      if (i == j && v != 0.0) throw InputError(name, at(i, j), "nonzero diagonal (self-loop)");
      if (j > i && v != value(j, i))
        throw InputError(name, at(i, j),
                         show(v) + " but " + at(j, i) + " is " + show(value(j, i)) +
                             " (expected a symmetric matrix)");
      if (j > i && v == 1.0) {
        check_edge_count(g.edges.size(), name, at(i, j));
        g.edges.emplace_back(static_cast<int>(i), static_cast<int>(j));
      }
    }
  return g;  // row-major scan with j > i: already sorted and unique
}

std::string format_graph_npy(const Graph& g) {
  const long long n = g.nodes;
  std::string header = "{'descr': '|u1', 'fortran_order': False, 'shape': (" + std::to_string(n) +
                       ", " + std::to_string(n) + "), }";
  const std::size_t total = 10 + header.size() + 1;
  header.append((64 - total % 64) % 64, ' ');
  header += '\n';
  std::string out("\x93NUMPY\x01\x00", 8);
  out += static_cast<char>(header.size() & 0xff);
  out += static_cast<char>((header.size() >> 8) & 0xff);
  out += header;
  std::string data(static_cast<std::size_t>(n) * n, '\0');
  for (const auto& e : g.edges) data[e.i * n + e.j] = data[e.j * n + e.i] = 1;
  return out + data;
}

}  // namespace rescue::graph
