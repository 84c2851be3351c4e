#include "experiments/run/trace.hpp"

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>

namespace rescue::experiments {
namespace {

double state_norm(const events::Context& c) {
  double s = 0;
  for (int i = 0; i < c.spec().agents(); ++i)
    s += c.position(i) * c.position(i) + c.velocity(i) * c.velocity(i);
  return std::sqrt(s);
}

void put(std::ostream& out, double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", x);
  out << buf;
}

}  // namespace

TraceWriter::TraceWriter(std::ostream* jsonl, std::ostream* csv, SampleTable* table)
    : jsonl_(jsonl), csv_(csv), table_(table) {}

void TraceWriter::applied(const events::AppliedEvent& e, const events::Context& c) {
  if (!jsonl_) return;
  nlohmann::ordered_json j;
  j["t"] = events::to_seconds(e.time);
  j["t_ns"] = e.time;
  j["type"] = e.type;
  if (!e.agents.empty()) j["agents"] = e.agents;
  if (!e.links.empty()) {
    auto& links = j["links"] = nlohmann::ordered_json::array();
    for (const auto& l : e.links) links.push_back({l.i, l.j});
  }
  for (const auto& [k, v] : e.ids) j[k] = v;
  for (const auto& [k, v] : e.values) j[k] = v;
  j["state_norm"] = state_norm(c);
  *jsonl_ << j.dump() << '\n';
}

void TraceWriter::sample(const events::Context& c) {
  const int n = c.spec().agents();
  if (table_) {
    table_->agents = n;
    table_->rows.push_back(events::to_seconds(c.now()));
    for (int i = 0; i < n; ++i) table_->rows.push_back(c.position(i) + c.spec().formation[i]);
    for (int i = 0; i < n; ++i) table_->rows.push_back(c.velocity(i));
  }
  if (!csv_) return;
  if (!header_written_) {
    *csv_ << "t";
    for (int i = 0; i < n; ++i) *csv_ << ",p" << i;
    for (int i = 0; i < n; ++i) *csv_ << ",v" << i;
    *csv_ << '\n';
    header_written_ = true;
  }
  put(*csv_, events::to_seconds(c.now()));
  for (int i = 0; i < n; ++i) {
    *csv_ << ',';
    put(*csv_, c.position(i) + c.spec().formation[i]);
  }
  for (int i = 0; i < n; ++i) {
    *csv_ << ',';
    put(*csv_, c.velocity(i));
  }
  *csv_ << '\n';
}

}  // namespace rescue::experiments
