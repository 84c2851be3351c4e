// The DOT reader: a recursive-descent parser of the DOT language as Graphviz defines it
// (grammar and lexical rules: https://graphviz.org/doc/info/lang.html), in one pass, so
// the limits and edge rules (graph/io_rules.hpp) are checked at each node and edge as it
// is read and a file is refused at its first offending statement, with its line. Nodes
// are numbered in order of first mention, which is DOT's declaration order.
#include <cctype>
#include <istream>
#include <map>
#include <optional>
#include <sstream>
#include <unordered_map>
#include <unordered_set>
#include <vector>

#include "core/input_error.hpp"
#include "graph/io.hpp"
#include "graph/io_rules.hpp"

namespace rescue::graph {
using core::InputError;

namespace {

constexpr int kMaxNesting = 256;  // subgraphs within one another

enum class Tok {
  id,      // a name, a numeral or an HTML string
  quoted,  // a double-quoted string (may be concatenated with '+')
  kw_strict,
  kw_graph,
  kw_digraph,
  kw_subgraph,
  kw_node,
  kw_edge,
  lbrace,
  rbrace,
  lbracket,
  rbracket,
  semicolon,
  comma,
  equals,
  colon,
  plus,
  undirected_edge,
  directed_edge,
  end
};

struct Token {
  Tok kind = Tok::end;
  std::string text;
  std::size_t line = 1;
};

// The file's characters, read from the stream a block at a time as the lexer asks, so a
// file is read only as far as the parser gets (peek(k): the character k ahead, or
// kEnd past the end).
class Source {
 public:
  static constexpr int kEnd = -1;
  Source(std::istream& in, const std::string& name) : in_(in), name_(name) {}

  int peek(std::size_t k = 0) {
    while (pos_ + k >= buf_.size() && !in_.eof()) refill();
    return pos_ + k < buf_.size() ? static_cast<unsigned char>(buf_[pos_ + k]) : kEnd;
  }
  int get() {
    const int c = peek();
    if (c != kEnd) ++pos_;
    return c;
  }
  bool starts(const char* two) { return peek() == two[0] && peek(1) == two[1]; }

 private:
  void refill() {
    buf_.erase(0, pos_);  // the characters read so far are not needed again
    pos_ = 0;
    char block[1 << 16];
    in_.read(block, sizeof block);
    if (in_.bad()) throw InputError(name_, "", "read failed");
    buf_.append(block, static_cast<std::size_t>(in_.gcount()));
  }
  std::istream& in_;
  const std::string& name_;
  std::string buf_;
  std::size_t pos_ = 0;
};

class Lexer {
 public:
  Lexer(std::istream& in, const std::string& name) : s_(in, name), name_(name) {}

  Token next() {
    skip_blanks_and_comments();
    Token t{Tok::end, "", line_};
    const int c = s_.peek();
    if (c == Source::kEnd) return t;
    auto punct = [&](Tok k, int n) {
      t.kind = k;
      for (int q = 0; q < n; ++q) t.text += static_cast<char>(s_.get());
      return t;
    };
    if (s_.starts("--")) return punct(Tok::undirected_edge, 2);
    if (s_.starts("->")) return punct(Tok::directed_edge, 2);
    switch (c) {
      case '{':
        return punct(Tok::lbrace, 1);
      case '}':
        return punct(Tok::rbrace, 1);
      case '[':
        return punct(Tok::lbracket, 1);
      case ']':
        return punct(Tok::rbracket, 1);
      case ';':
        return punct(Tok::semicolon, 1);
      case ',':
        return punct(Tok::comma, 1);
      case '=':
        return punct(Tok::equals, 1);
      case ':':
        return punct(Tok::colon, 1);
      case '+':
        return punct(Tok::plus, 1);
      case '"':
        return quoted(t);
      case '<':
        return html(t);
      default:
        break;
    }
    if (std::isdigit(c) || c == '.' || c == '-') return numeral(t);
    if (starts_name(c)) {
      while (in_name(s_.peek())) t.text += static_cast<char>(s_.get());
      t.kind = keyword(t.text);
      return t;
    }
    fail(std::string("invalid DOT: unexpected character '") + static_cast<char>(c) + "'");
  }

  [[noreturn]] void fail(const std::string& what) const {
    throw InputError(name_, "line " + std::to_string(line_), what);
  }

 private:
  static bool starts_name(int c) {
    return c != Source::kEnd && (std::isalpha(c) || c == '_' || c >= 0x80);
  }
  static bool in_name(int c) { return starts_name(c) || (c != Source::kEnd && std::isdigit(c)); }
  static bool digit(int c) { return c != Source::kEnd && std::isdigit(c); }

  static Tok keyword(std::string w) {
    for (char& ch : w) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
    if (w == "strict") return Tok::kw_strict;
    if (w == "graph") return Tok::kw_graph;
    if (w == "digraph") return Tok::kw_digraph;
    if (w == "subgraph") return Tok::kw_subgraph;
    if (w == "node") return Tok::kw_node;
    if (w == "edge") return Tok::kw_edge;
    return Tok::id;
  }

  int get() {  // the next character, counting lines
    const int c = s_.get();
    line_ += c == '\n';
    return c;
  }

  // Whitespace, /* */ and // comments, and lines starting with '#' (C preprocessor output).
  void skip_blanks_and_comments() {
    for (int c = s_.peek(); c != Source::kEnd; c = s_.peek()) {
      if (c == '\n') {
        get(), line_start_ = true;
      } else if (std::isspace(c)) {
        get();
      } else if ((c == '#' && line_start_) || s_.starts("//")) {
        while (s_.peek() != Source::kEnd && s_.peek() != '\n') get();
      } else if (s_.starts("/*")) {
        get(), get();
        while (!s_.starts("*/")) {
          if (s_.peek() == Source::kEnd) fail("invalid DOT: unterminated /* comment");
          get();
        }
        get(), get();
      } else {
        line_start_ = false;
        return;
      }
    }
  }

  // "...": \" is a quote, a backslash before a newline continues the line, any other
  // backslash is kept (Graphviz's scanner).
  Token quoted(Token t) {
    t.kind = Tok::quoted;
    get();
    for (int c = get(); c != '"'; c = get()) {
      if (c == Source::kEnd) fail("invalid DOT: unterminated quoted string");
      if (c == '\\' && (s_.peek() == '"' || s_.peek() == '\n')) {
        if (get() == '"') t.text += '"';
        continue;
      }
      t.text += static_cast<char>(c);
    }
    return t;
  }

  Token html(Token t) {  // <...> with balanced brackets
    t.kind = Tok::id;
    get();
    for (int depth = 1;;) {
      const int c = get();
      if (c == Source::kEnd) fail("invalid DOT: unterminated <...> string");
      depth += c == '<' ? 1 : c == '>' ? -1 : 0;
      if (depth == 0) return t;
      t.text += static_cast<char>(c);
    }
  }

  // [-]?(.[0-9]+ | [0-9]+(.[0-9]*)?), not run into letters ("1a" is badly delimited).
  Token numeral(Token t) {
    t.kind = Tok::id;
    if (s_.peek() == '-') t.text += static_cast<char>(get());
    std::size_t digits = 0;
    for (; digit(s_.peek()); ++digits) t.text += static_cast<char>(get());
    if (s_.peek() == '.')
      for (t.text += static_cast<char>(get()); digit(s_.peek()); ++digits)
        t.text += static_cast<char>(get());
    if (digits == 0) fail("invalid DOT: unexpected '" + t.text + "'");
    if (in_name(s_.peek()) || s_.peek() == '.')
      fail("invalid DOT: the number \"" + t.text +
           "\" runs into the characters after it (quote the id)");
    return t;
  }

  Source s_;
  const std::string& name_;
  std::size_t line_ = 1;
  bool line_start_ = true;
};

using Attributes = std::map<std::string, std::string>;

// A statement list's context: the edge attributes in force (a subgraph starts with its
// parent's), and the nodes it names (a subgraph's, for an edge to or from it).
struct Scope {
  Attributes edge_defaults;
  bool collects = false;
  std::vector<int> members;
  std::unordered_set<int> member_set;
  void add(int v) {
    if (collects && member_set.insert(v).second) members.push_back(v);
  }
};

class DotParser {
 public:
  DotParser(std::istream& in, const std::string& name)
      : name_(name), lex_(in, name), edges_(name, [this](std::size_t k) { return edge_at(k); }) {
    advance();
  }

  Graph parse() {
    if (cur_.kind == Tok::kw_strict) strict_ = true, advance();
    if (cur_.kind == Tok::kw_digraph)
      throw InputError(name_, "line " + std::to_string(cur_.line),
                       "directed DOT graph (expected an undirected 'graph')");
    expect(Tok::kw_graph, "'graph'");
    if (is_id()) id();
    expect(Tok::lbrace, "'{'");
    Scope top;
    statements(top, 1);
    expect(Tok::rbrace, "'}'");
    if (cur_.kind != Tok::end) syntax("the end of the file after the graph (one graph per file)");
    const std::vector<int> vertex = detail::vertex_numbers(names_, name_);
    edges_.set_nodes(static_cast<long long>(names_.size()));
    return edges_.finish(&vertex);
  }

 private:
  void advance() { cur_ = lex_.next(); }
  bool is_id() const { return cur_.kind == Tok::id || cur_.kind == Tok::quoted; }
  [[noreturn]] void syntax(const std::string& expected) const {
    throw InputError(
        name_, "line " + std::to_string(cur_.line),
        "invalid DOT: expected " + expected + ", got " +
            (cur_.kind == Tok::end ? std::string("the end of the file") : "'" + cur_.text + "'"));
  }
  void expect(Tok kind, const char* what) {
    if (cur_.kind != kind) syntax(what);
    advance();
  }
  // ID: a name, numeral, HTML string, or quoted strings joined by '+'.
  std::string id() {
    if (!is_id()) syntax("an id");
    std::string out = cur_.text;
    const bool joinable = cur_.kind == Tok::quoted;
    advance();
    while (joinable && cur_.kind == Tok::plus) {
      advance();
      if (cur_.kind != Tok::quoted) syntax("a quoted string after '+'");
      out += cur_.text;
      advance();
    }
    return out;
  }

  void statements(Scope& scope, int depth) {
    while (cur_.kind != Tok::rbrace && cur_.kind != Tok::end) {
      statement(scope, depth);
      if (cur_.kind == Tok::semicolon) advance();
    }
  }

  void statement(Scope& scope, int depth) {
    switch (cur_.kind) {
      case Tok::kw_graph:
      case Tok::kw_node:
        advance();
        attributes();
        return;
      case Tok::kw_edge:
        advance();
        for (auto& [k, v] : attributes()) scope.edge_defaults[k] = v;
        return;
      case Tok::lbrace:
      case Tok::kw_subgraph: {
        std::vector<int> members = subgraph(scope, depth);
        if (is_edge_op()) edge_statement(scope, depth, std::move(members));
        return;
      }
      default:
        break;
    }
    if (!is_id()) syntax("a statement");
    const std::size_t line = cur_.line;
    const std::string first = id();
    if (cur_.kind == Tok::equals) {  // a graph attribute
      advance();
      id();
      return;
    }
    port();
    const int v = node(first, line, scope);
    if (is_edge_op()) return edge_statement(scope, depth, {v});
    if (cur_.kind == Tok::lbracket) attributes();
  }

  // [ ID = ID (; or ,) ... ] ..., as one list.
  Attributes attributes() {
    Attributes out;
    if (cur_.kind != Tok::lbracket) syntax("'['");
    while (cur_.kind == Tok::lbracket) {
      advance();
      while (cur_.kind != Tok::rbracket) {
        const std::string key = id();
        expect(Tok::equals, "'='");
        out[key] = id();
        if (cur_.kind == Tok::semicolon || cur_.kind == Tok::comma) advance();
      }
      advance();
    }
    return out;
  }

  void port() {  // ':' ID [':' ID], which names a point of the node: not part of the graph
    for (int k = 0; k < 2 && cur_.kind == Tok::colon; ++k) advance(), id();
  }

  std::vector<int> subgraph(Scope& parent, int depth) {
    if (cur_.kind == Tok::kw_subgraph) {
      advance();
      if (is_id()) id();
    }
    if (depth + 1 > kMaxNesting)
      throw InputError(name_, "line " + std::to_string(cur_.line),
                       "subgraphs nested " + std::to_string(depth + 1) + " deep (limit " +
                           std::to_string(kMaxNesting) + ")");
    expect(Tok::lbrace, "'{'");
    Scope inner{parent.edge_defaults, true, {}, {}};
    statements(inner, depth + 1);
    expect(Tok::rbrace, "'}'");
    for (const int v : inner.members) parent.add(v);
    return std::move(inner.members);
  }

  bool is_edge_op() {
    if (cur_.kind == Tok::directed_edge)
      throw InputError(name_, "line " + std::to_string(cur_.line),
                       "invalid DOT: '->' in an undirected graph (expected '--')");
    return cur_.kind == Tok::undirected_edge;
  }

  // first -- operand -- operand ... [attributes]: an edge from every node of each
  // operand to every node of the next.
  void edge_statement(Scope& scope, int depth, std::vector<int> first) {
    std::vector<std::vector<int>> operands{std::move(first)};
    std::vector<std::size_t> lines;  // of the '--' before each operand after the first
    while (is_edge_op()) {
      lines.push_back(cur_.line);
      advance();
      if (cur_.kind == Tok::lbrace || cur_.kind == Tok::kw_subgraph) {
        operands.push_back(subgraph(scope, depth));
      } else {
        const std::size_t line = cur_.line;
        const std::string n = id();
        port();
        operands.push_back({node(n, line, scope)});
      }
    }
    Attributes attrs = cur_.kind == Tok::lbracket ? attributes() : Attributes{};
    std::optional<std::string> weight;
    if (auto w = attrs.find("weight"); w != attrs.end())
      weight = w->second;
    else if (auto d = scope.edge_defaults.find("weight"); d != scope.edge_defaults.end())
      weight = d->second;
    for (std::size_t k = 0; k + 1 < operands.size(); ++k)
      for (const int a : operands[k])
        for (const int b : operands[k + 1]) edge(a, b, weight, lines[k]);
  }

  void edge(int a, int b, const std::optional<std::string>& weight, std::size_t line) {
    current_ = {a, b, line};
    if (weight) detail::check_unit_weight(*weight, name_, edge_at(edges_.size()));
    if (strict_ && a != b && edges_.has(a, b)) return;  // a strict graph merges repeated edges
    edges_.add(a, b);
    lines_.push_back(static_cast<std::uint32_t>(line));
  }

  // The number of the node named `id`, numbering nodes in order of first mention.
  int node(const std::string& id, std::size_t line, Scope& scope) {
    const auto [it, added] = number_.emplace(id, static_cast<int>(names_.size()));
    if (added) {
      check_node_count(static_cast<long long>(names_.size()) + 1, name_,
                       "line " + std::to_string(line) + ", node \"" + id + "\"");
      names_.push_back(id);
    }
    scope.add(it->second);
    return it->second;
  }

  // Edge k as messages name it (the edge being read when k is the number collected).
  std::string edge_at(std::size_t k) const {
    const bool current = k >= edges_.size();
    const int a = current ? current_.a : edges_.edges()[k].i;
    const int b = current ? current_.b : edges_.edges()[k].j;
    return "line " + std::to_string(current ? current_.line : lines_[k]) + ", edge " +
           std::to_string(k) + " (" + names_[a] + " -- " + names_[b] + ")";
  }

  const std::string& name_;
  Lexer lex_;
  Token cur_;
  bool strict_ = false;
  std::unordered_map<std::string, int> number_;
  std::vector<std::string> names_;  // by number
  struct {
    int a = 0, b = 0;
    std::size_t line = 0;
  } current_;
  std::vector<std::uint32_t> lines_;  // of each edge collected
  EdgeCollector edges_;
};

}  // namespace

Graph read_dot(std::istream& in, const std::string& name) {
  return DotParser(in, name).parse();
}

Graph parse_dot(const std::string& text, const std::string& name) {
  std::istringstream in(text);
  return read_dot(in, name);
}

}  // namespace rescue::graph
