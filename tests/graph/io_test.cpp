// Graph files: round trips and every kind of bad input.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "core/input_error.hpp"
#include "graph/generators.hpp"
#include "graph/io.hpp"

namespace rescue::graph {
namespace {
namespace fs = std::filesystem;

class GraphFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("rescue_io_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string file(const std::string& name, const std::string& bytes) {
    const auto p = (dir_ / name).string();
    std::ofstream(p, std::ios::binary) << bytes;
    return p;
  }
  // The error must name the file and the place.
  void expect_error(const std::string& path, const std::string& where) {
    try {
      read_graph_file(path);
      ADD_FAILURE() << "no error for " << path;
    } catch (const core::InputError& e) {
      EXPECT_EQ(e.file(), path);
      EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(where), std::string::npos) << e.what();
      EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << "one line";
    }
  }
  fs::path dir_;
};

// An independent .npy writer (v1, C order) for the tests.
std::string npy(const std::string& descr, const std::string& shape, const std::string& data,
                bool fortran = false) {
  std::string h = "{'descr': '" + descr + "', 'fortran_order': " + (fortran ? "True" : "False") +
                  ", 'shape': " + shape + ", }";
  while ((10 + h.size() + 1) % 64) h += ' ';
  h += '\n';
  std::string out("\x93NUMPY\x01\x00", 8);
  out += static_cast<char>(h.size() & 0xff);
  out += static_cast<char>(h.size() >> 8);
  return out + h + data;
}

template <typename T>
std::string raw(const std::vector<T>& v) {
  std::string s(v.size() * sizeof(T), '\0');
  std::memcpy(s.data(), v.data(), s.size());
  return s;
}

TEST_F(GraphFiles, RoundTripEveryFormat) {
  const Graph g = leblanc2013_fig6();
  for (const char* ext : {".json", ".graphml", ".dot", ".npy"}) {
    const auto p = (dir_ / (std::string("g") + ext)).string();
    write_graph_file(p, g);
    const Graph h = read_graph_file(p);
    EXPECT_EQ(h.nodes, g.nodes) << ext;
    EXPECT_EQ(h.edges, g.edges) << ext;
  }
  const Graph empty{3, {}};
  write_graph_file((dir_ / "e.json").string(), empty);
  EXPECT_EQ(read_graph_file((dir_ / "e.json").string()).nodes, 3);
  // no temporary files left behind
  for (const auto& entry : fs::directory_iterator(dir_))
    EXPECT_NE(entry.path().filename().string().rfind(".rescue-", 0), 0u) << entry.path();
}

TEST_F(GraphFiles, NpyDtypes) {
  const std::vector<double> a{0, 1, 1, 0};
  EXPECT_EQ(read_graph_file(file("a.npy", npy("<f8", "(2, 2)", raw(a)))).edges.size(), 1u);
  const std::vector<float> f{0, 1, 1, 0};
  EXPECT_EQ(read_graph_file(file("f.npy", npy("<f4", "(2, 2)", raw(f)))).edges.size(), 1u);
  const std::vector<std::int64_t> i8{0, 1, 1, 0};
  EXPECT_EQ(read_graph_file(file("i.npy", npy("<i8", "(2, 2)", raw(i8)))).edges.size(), 1u);
  const std::vector<std::int16_t> i2{0, 1, 1, 0};
  EXPECT_EQ(read_graph_file(file("s.npy", npy("<i2", "(2, 2)", raw(i2)))).edges.size(), 1u);
  EXPECT_EQ(
      read_graph_file(file("b.npy", npy("|b1", "(2, 2)", std::string("\0\1\1\0", 4)))).edges.size(),
      1u);
}

TEST_F(GraphFiles, BadJson) {
  expect_error(file("a.json", R"({"edges": [[0, 1]]})"), "nodes");
  expect_error(file("b.json", R"({"nodes": 3, "edges": [[0, 1], [2, 2]]})"), "edges[1]");
  expect_error(file("c.json", R"({"nodes": 3, "edges": [[0, 1], [1, 3]]})"), "edges[1]");
  expect_error(file("d.json", R"({"nodes": 3, "edges": [[0, 1.5]]})"), "edges[0][1]");
  expect_error(file("e.json", R"({"nodes": 3, "edges": [[0, 1], [1, 0]]})"), "edges[1]");
  expect_error(file("f.json", R"({"nodes": 3, "edges": [], "weights": []})"), "weights");
  expect_error(file("g.json", R"({"nodes": 3, "edges": [[0, 1]})"), "byte");
  expect_error(file("h.json", R"({"nodes": -1, "edges": []})"), "nodes");
  expect_error(file("i.json", R"({"nodes": 2, "nodes": 3, "edges": []})"), "nodes");
  expect_error(file("j.json", R"({"nodes": 200000, "edges": []})"), "nodes");
  expect_error(file("k.json", R"({"nodes": 3, "edges": [[0, 1, 2]]})"), "edges[0]");
  expect_error(file("l.json", R"({"nodes": 3, "edges": [["0", 1]]})"), "edges[0][0]");
}

TEST_F(GraphFiles, BadNpy) {
  const std::vector<double> asym{0, 1, 0, 0};
  expect_error(file("a.npy", npy("<f8", "(2, 2)", raw(asym))), "entry [0, 1]");
  expect_error(file("b.npy", npy("<f8", "(2, 3)", raw(std::vector<double>(6, 0)))), "shape (2, 3)");
  const std::vector<double> nan{0, std::nan(""), std::nan(""), 0};
  expect_error(file("c.npy", npy("<f8", "(2, 2)", raw(nan))), "entry [0, 1]");
  expect_error(file("d.npy", "\x93NUMPX" + npy("<f8", "(2, 2)", raw(asym)).substr(6)), "magic");
  expect_error(file("e.npy", npy("<f8", "(2, 2)", raw(asym)).substr(0, 100)), "truncated");
  expect_error(file("f.npy", npy("<f8", "(2, 2)", raw(std::vector<double>(4, 0)), true)),
               "Fortran");
  const std::vector<double> diag{1, 0, 0, 0};
  expect_error(file("g.npy", npy("<f8", "(2, 2)", raw(diag))), "entry [0, 0]");
  const std::vector<double> half{0, 0.5, 0.5, 0};
  expect_error(file("h.npy", npy("<f8", "(2, 2)", raw(half))), "entry [0, 1]");
  expect_error(file("i.npy", npy(">f8", "(2, 2)", raw(half))), "dtype");
  expect_error(file("j.npy", npy("<f8", "(4,)", raw(half))), "shape (4)");
  std::string tail = npy("|u1", "(2, 2)", std::string("\0\1\1\0", 4));
  tail.replace(tail.find("}") + 1, 3, " x ");  // text inside the padding
  expect_error(file("k.npy", tail), "npy header: text after the header dict");
  std::string twice = npy("|u1", "(2, 2)", std::string("\0\1\1\0", 4));
  twice.replace(twice.find("'shape'"), 7, "'descr'");
  expect_error(file("l.npy", twice), "npy header: header key 'descr' given twice");
}

TEST_F(GraphFiles, BadGraphmlAndDot) {
  expect_error(file("a.dot", "graph G { 0 -- 1; 1 -- 1; }"), "self-loop");
  expect_error(file("b.dot", "digraph G { 0 -> 1; }"), "directed");
  expect_error(file("c.dot", "graph G { 0 -- 1; 1 -- 0; }"), "repeated edge");
  expect_error(file("d.dot", "graph G { 0 -- "), "invalid DOT");
  expect_error(file("e.graphml", "<graphml><graph edgedefault=\"undirected\"><node id=\"a\"/>"),
               "GraphML");
  EXPECT_EQ(read_graph_file(file("ok.dot", "graph G { 2 -- 1; 0 -- 2; }")).edges,
            (core::EdgeList{{0, 2}, {1, 2}}));  // integer ids keep their value
}

TEST_F(GraphFiles, DotKeepsItsIds) {
  // Numeric ids are the vertex numbers, not positions in a sorted list ("10" after "9").
  std::string ring = "graph G {";
  for (int v = 0; v < 11; ++v)
    ring += " " + std::to_string(v) + " -- " + std::to_string((v + 1) % 11) + ";";
  {
    const Graph g = read_graph_file(file("ring.dot", ring + " }")), c = cycle(11);
    EXPECT_EQ(g.nodes, c.nodes);
    EXPECT_EQ(g.edges, c.edges);
  }
  // Names: declaration order, whatever their alphabetical order.
  const Graph named = read_graph_file(
      file("named.dot",
           "graph G { node [shape=box]; zeta; alpha [label=\"a\"]; "
           "subgraph s { rank = same; mid } zeta -- mid [color=red]; alpha -- mid; }"));
  EXPECT_EQ(named.nodes, 3);
  EXPECT_EQ(named.edges, (core::EdgeList{{0, 2}, {1, 2}}));  // zeta 0, alpha 1, mid 2
  const Graph quoted = read_graph_file(
      file("quoted.dot", "graph \"g\" { /* b -- a */ \"b x\" -- \"a\" // c\n\"c\" + \"d\" -- a }"));
  EXPECT_EQ(quoted.nodes, 3);
  EXPECT_EQ(quoted.edges, (core::EdgeList{{0, 1}, {1, 2}}));  // "b x" 0, a 1, cd 2
  EXPECT_EQ(read_graph_file(file("w1.dot", "graph G { 0 -- 1 [weight=1]; }")).edges.size(), 1u);
  // A strict graph merges repeated edges, as DOT defines it.
  EXPECT_EQ(read_graph_file(file("strict.dot", "strict graph { a -- b; b -- a; a -- b }")).edges,
            (core::EdgeList{{0, 1}}));
}

TEST_F(GraphFiles, DotRefusesWhatItCannotKeep) {
  expect_error(file("gap.dot", "graph G { 1 -- 2; 2 -- 3; }"), "node \"3\"");
  expect_error(file("gap2.dot", "graph G { 1 -- 2; 2 -- 3; }"), "exactly 0..2");
  expect_error(file("mix.dot", "graph G { 0 -- a; }"), "node \"a\": a name among numeric node ids");
  expect_error(file("huge.dot", "graph G { 0 -- 99999999999999999999; }"),
               "numeric node id 99999999999999999999 out of range");
  std::string deep = "graph G { ";
  for (int k = 0; k < 300; ++k) deep += "subgraph { ";
  deep += "a -- b";
  for (int k = 0; k < 300; ++k) deep += " }";
  expect_error(file("deep.dot", deep + " }"), "subgraphs nested 257 deep (limit 256)");
  expect_error(file("twice.dot", "graph G { 0 -- 1; n0; }"), "given twice");
  expect_error(file("w0.dot", "graph G { 0 -- 1 [weight=0]; }"), "edge 0 (0 -- 1)");
  expect_error(file("w2.dot", "graph G { edge [weight=2.5]; 0 -- 1; }"), "weight \"2.5\"");
}

TEST_F(GraphFiles, GraphmlKeepsItsIds) {
  const std::string head =
      "<?xml version=\"1.0\"?><graphml xmlns=\"http://graphml.graphdrawing.org/xmlns\">"
      "<key id=\"w\" for=\"edge\" attr.name=\"weight\" attr.type=\"double\"/>"
      "<graph edgedefault=\"undirected\">";
  const std::string tail = "</graph></graphml>";
  // Numeric ids in any document order.
  EXPECT_EQ(
      read_graph_file(file("num.graphml", head +
                                              "<node id=\"n2\"/><node id=\"n0\"/><node id=\"n1\"/>"
                                              "<edge source=\"n0\" target=\"n2\"/>" +
                                              tail))
          .edges,
      (core::EdgeList{{0, 2}}));
  EXPECT_EQ(
      read_graph_file(file("named.graphml",
                           head +
                               "<node id=\"b\"/><node id=\"a\"/><node id=\"c\"/>"
                               "<edge source=\"a\" target=\"c\"><data key=\"w\">1</data></edge>" +
                               tail))
          .edges,
      (core::EdgeList{{1, 2}}));  // b 0, a 1, c 2
}

TEST_F(GraphFiles, GraphmlRefusesWhatItCannotKeep) {
  const std::string key = "<key id=\"w\" for=\"edge\" attr.name=\"weight\"/>";
  const std::string graph = "<graph edgedefault=\"undirected\">";
  const std::string nodes = "<node id=\"0\"/><node id=\"1\"/>";
  const std::string edge = "<edge source=\"0\" target=\"1\"";
  std::string deep = nodes;  // nested deeper than the parser may recurse
  for (int k = 0; k < 300; ++k) deep += "<desc>";
  for (int k = 0; k < 300; ++k) deep += "</desc>";
  struct Case {
    std::string name, keys, body, where;  // the file: <graphml>keys graph body</graph></graphml>
  };
  const std::vector<Case> cases = {
      {"undeclared", key, nodes + "<edge source=\"0\" target=\"7\"/>",
       "\"7\", which is not declared"},
      {"hyper", key, nodes + "<hyperedge><endpoint node=\"0\"/><endpoint node=\"1\"/></hyperedge>",
       "graphml/graph/hyperedge[0]"},
      {"w0", key, nodes + edge + "><data key=\"w\">0</data></edge>", "edge 0 (0 -- 1)"},
      {"wdefault", "<key id=\"w\" for=\"edge\" attr.name=\"weight\"><default>0</default></key>",
       nodes + edge + "/>", "weight \"0\""},
      {"gap", key, "<node id=\"n1\"/><node id=\"n2\"/>", "node \"n2\""},
      {"twice", key, "<node id=\"a\"/><node id=\"a\"/>", "declared twice"},
      {"dir", key, nodes + edge + " directed=\"true\"/>", "directed edge"},
      {"nested", key, "<node id=\"a\"><graph/></node>", "nested graph"},
      // Nesting that would change the graph is refused, not dropped.
      {"graph_in_graph", key, nodes + "<graph><node id=\"2\"/></graph>",
       "graphml/graph/graph[0]: a graph inside the graph"},
      {"node_in_node", key, "<node id=\"0\"><node id=\"1\"/></node>",
       "graphml/graph/node[0]: <node> here"},
      {"graph_in_edge", key, nodes + edge + "><graph/></edge>",
       "graphml/graph/edge[0]: a nested graph"},
      {"undeclared_key", key, nodes + edge + "><data key=\"weight\">2</data></edge>",
       "<data key=\"weight\"> names no <key>"},
      {"w_empty", key, nodes + edge + "><data key=\"w\"></data></edge>", "edge weight"},
      {"w_hex", key, nodes + edge + "><data key=\"w\">0x1</data></edge>", "edge weight"},
      {"w_inf", key, nodes + edge + "><data key=\"w\">inf</data></edge>", "edge weight"},
      {"deep", key, deep, "XML elements nested more than 256 deep"},
  };
  for (const auto& c : cases)
    expect_error(
        file(c.name + ".graphml", "<graphml>" + c.keys + graph + c.body + "</graph></graphml>"),
        c.where);
  expect_error(file("digraph.graphml",
                    "<graphml><graph edgedefault=\"directed\">" + nodes + "</graph></graphml>"),
               "directed");
}

// Limits are enforced while reading: a file far over one is refused at its first
// offending element, whatever follows (here a syntax error at the end, which a reader that
// parsed the whole file first would report instead, after building all of it).
TEST_F(GraphFiles, GraphmlIsRefusedAtTheFirstNodePastTheLimit) {
  const std::string path = (dir_ / "nodes.graphml").string();
  {
    std::ofstream out(path, std::ios::binary);  // about 20 MiB, written as it is made
    out << "<?xml version=\"1.0\"?>\n<graphml>\n<graph edgedefault=\"undirected\">\n";
    for (int v = 0; v < 750000; ++v) out << "<node id=\"n" << v << "\"/>\n";
    out << "</graph>\n<unclosed>\n";
  }
  // Node k is on line k + 4.
  expect_error(path, "line " + std::to_string(kMaxGraphNodes + 4) + ", graphml/graph/node[" +
                         std::to_string(kMaxGraphNodes) +
                         "]: too many nodes (limit 100000), got 100001");
}

TEST_F(GraphFiles, DotIsRefusedAtTheFirstRepeatedEdge) {
  std::string dot = "graph G {\n0 -- 1\n1 -- 0\n";
  for (int v = 2; v < 300000; ++v) dot += std::to_string(v) + " -- " + std::to_string(v + 1) + "\n";
  expect_error(file("repeat.dot", dot + "-> }"),
               "line 3, edge 1 (1 -- 0): repeated edge [0, 1] (first at line 2, edge 0 (0 -- 1))");
  std::string many = "graph G {\n";
  for (int v = 0; v <= kMaxGraphNodes; ++v) many += std::to_string(v) + "\n";
  expect_error(file("many.dot", many + "0 -- }"),
               "line 100002, node \"100000\": too many nodes (limit 100000), got 100001");
}

TEST_F(GraphFiles, JsonIsRefusedAtTheFirstBadEdge) {
  std::string json = R"({"nodes": 100000, "edges": [[0, 1], [1, 0])";
  for (int v = 2; v < 300000; ++v)
    json += ", [" + std::to_string(v % kMaxGraphNodes) + ", " + std::to_string(v / 3) + "]";
  expect_error(file("repeat.json", json + "]"),
               "edges[1]: repeated edge [0, 1] (first at edges[0])");
  expect_error(file("range.json", R"({"nodes": 3, "edges": [[0, 1], [0, 3], [0, 1]]})"),
               "edges[1]: vertex id out of range");
  // "nodes" after the edges: the edges are checked against the node limit as they come,
  // and against the count once it is read.
  expect_error(file("late.json", R"({"edges": [[0, 1], [0, 100000]], "nodes": 200000})"),
               "edges[1]: vertex id out of range: expected 0 <= id < 100000 (the node limit)");
  expect_error(file("late2.json", R"({"edges": [[0, 1], [0, 5]], "nodes": 3})"),
               "edges[1]: vertex id out of range: expected 0 <= id < 3");
}

TEST(EdgeCollector, RefusesTheEdgePastTheEdgeLimit) {
  EdgeCollector edges("g", [](std::size_t k) { return "edge " + std::to_string(k); });
  std::size_t added = 0;
  for (int i = 0; added < kMaxGraphEdges; ++i)
    for (int j = i + 1; j < 4500 && added < kMaxGraphEdges; ++j, ++added) edges.add(j, i);
  EXPECT_TRUE(edges.has(1, 0));
  EXPECT_FALSE(edges.has(4499, 4498));
  try {
    edges.add(4499, 4498);
    ADD_FAILURE() << "the edge past the limit was accepted";
  } catch (const core::InputError& e) {
    EXPECT_STREQ(e.what(), "g: edge 10000000: too many edges (limit 10000000)");
  }
  edges.set_nodes(4500);
  const Graph g = edges.finish();
  EXPECT_EQ(g.edges.size(), kMaxGraphEdges);
  EXPECT_TRUE(is_simple(g));
}

TEST_F(GraphFiles, NpyOverTheEdgeLimitIsRefusedAtTheEntry) {
  const int n = 4473;  // complete: n (n - 1) / 2 = 10 001 628 edges
  std::string data(static_cast<std::size_t>(n) * n, '\1');
  for (int v = 0; v < n; ++v) data[static_cast<std::size_t>(v) * n + v] = 0;
  const std::string shape = "(" + std::to_string(n) + ", " + std::to_string(n) + ")";
  // Row-major, j > i: edge 10^7 is the 10^7 + 1st entry above the diagonal.
  long long seen = 0, i = 0, j = 0;
  for (i = 0; i < n; ++i) {
    if (seen + (n - 1 - i) > static_cast<long long>(kMaxGraphEdges)) break;
    seen += n - 1 - i;
  }
  j = i + 1 + (static_cast<long long>(kMaxGraphEdges) - seen);
  expect_error(file("complete.npy", npy("|u1", shape, data)),
               "entry [" + std::to_string(i) + ", " + std::to_string(j) + "]: too many edges");
}

TEST_F(GraphFiles, MissingUnknownAndOversized) {
  expect_error((dir_ / "none.json").string(), "no such file");
  expect_error(file("x.txt", "0 1"), "extension");
  const auto big = (dir_ / "big.json").string();
  { std::ofstream(big) << " "; }
  fs::resize_file(big, kMaxGraphFileBytes + 1);
  expect_error(big, "too large");
  EXPECT_THROW(write_graph_file((dir_ / "out.txt").string(), path(3)), core::InputError);
  EXPECT_THROW(write_graph_file((dir_ / "no/such/dir/g.json").string(), path(3)), core::InputError);
}

}  // namespace
}  // namespace rescue::graph
