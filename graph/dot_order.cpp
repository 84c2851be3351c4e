#include "graph/dot_order.hpp"

#include <algorithm>
#include <cctype>
#include <set>

namespace rescue::graph::detail {
namespace {

enum class Kind { kName, kKeyword, kPunct };
struct Token {
  Kind kind;
  std::string text;
};

bool starts_id(unsigned char c) {
  return std::isalpha(c) || c == '_' || c >= 0x80;
}
bool in_id(unsigned char c) {
  return starts_id(c) || std::isdigit(c);
}

bool keyword(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  return s == "graph" || s == "digraph" || s == "subgraph" || s == "node" || s == "edge" ||
         s == "strict";
}

// The DOT lexical structure: comments, C-preprocessor lines, quoted strings
// (escaped quote, line continuation, '+' concatenation), HTML strings, numerals.
std::vector<Token> tokens(const std::string& s) {
  std::vector<Token> out;
  std::size_t i = 0;
  bool line_start = true;
  while (i < s.size()) {
    const unsigned char c = s[i];
    if (c == '\n') {
      line_start = true;
      ++i;
    } else if (std::isspace(c)) {
      ++i;
    } else if (line_start && c == '#') {
      i = std::min(s.find('\n', i), s.size());
    } else if (s.compare(i, 2, "//") == 0) {
      i = std::min(s.find('\n', i), s.size());
    } else if (s.compare(i, 2, "/*") == 0) {
      const auto end = s.find("*/", i + 2);
      i = end == std::string::npos ? s.size() : end + 2;
    } else if (c == '"') {
      std::string value;
      for (++i; i < s.size() && s[i] != '"'; ++i) {
        if (s[i] == '\\' && i + 1 < s.size() && (s[i + 1] == '"' || s[i + 1] == '\n')) {
          if (s[++i] == '"') value += '"';
        } else {
          value += s[i];
        }
      }
      ++i;
      if (!out.empty() && out.back().kind == Kind::kPunct && out.back().text == "+" &&
          out.size() >= 2 && out[out.size() - 2].kind == Kind::kName) {
        out.pop_back();
        out.back().text += value;
      } else {
        out.push_back({Kind::kName, value});
      }
    } else if (c == '<') {
      int depth = 0;
      const std::size_t from = i;
      for (; i < s.size(); ++i) {
        depth += s[i] == '<' ? 1 : s[i] == '>' ? -1 : 0;
        if (depth == 0) break;
      }
      out.push_back({Kind::kName, s.substr(from + 1, i - from - 1)});
      ++i;
    } else if (s.compare(i, 2, "--") == 0 || s.compare(i, 2, "->") == 0) {
      out.push_back({Kind::kPunct, s.substr(i, 2)});
      i += 2;
    } else if (std::isdigit(c) || c == '.' || c == '-') {
      const std::size_t from = i++;
      while (i < s.size() && (std::isdigit(static_cast<unsigned char>(s[i])) || s[i] == '.')) ++i;
      out.push_back({Kind::kName, s.substr(from, i - from)});
    } else if (starts_id(c)) {
      const std::size_t from = i;
      while (i < s.size() && in_id(s[i])) ++i;
      std::string word = s.substr(from, i - from);
      out.push_back({keyword(word) ? Kind::kKeyword : Kind::kName, std::move(word)});
    } else {
      out.push_back({Kind::kPunct, std::string(1, static_cast<char>(c))});
      ++i;
    }
    if (c != '\n' && !std::isspace(c)) line_start = false;
  }
  return out;
}

bool is(const Token& t, const char* punct) {
  return t.kind == Kind::kPunct && t.text == punct;
}

}  // namespace

std::vector<std::string> dot_node_order(const std::string& text) {
  const std::vector<Token> t = tokens(text);
  std::vector<std::string> order;
  std::set<std::string> seen;
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (is(t[i], "[")) {  // attribute list
      while (i < t.size() && !is(t[i], "]")) ++i;
      continue;
    }
    if (t[i].kind != Kind::kName) continue;
    if (i + 1 < t.size() && is(t[i + 1], "=")) {  // graph attribute: ID = ID
      i += 2;
      continue;
    }
    if (i > 0 && (is(t[i - 1], ":") || t[i - 1].kind == Kind::kKeyword)) continue;  // port, name
    if (seen.insert(t[i].text).second) order.push_back(t[i].text);
  }
  return order;
}

bool dot_is_strict(const std::string& text) {
  const std::vector<Token> t = tokens(text);
  if (t.empty() || t[0].kind != Kind::kKeyword) return false;
  std::string first = t[0].text;
  std::transform(first.begin(), first.end(), first.begin(),
                 [](unsigned char c) { return std::tolower(c); });
  return first == "strict";
}

int dot_nesting_depth(const std::string& text) {
  int depth = 0, deepest = 0;
  for (const Token& t : tokens(text)) {
    if (is(t, "{") || is(t, "[")) deepest = std::max(deepest, ++depth);
    if (is(t, "}") || is(t, "]")) --depth;
  }
  return deepest;
}

}  // namespace rescue::graph::detail
