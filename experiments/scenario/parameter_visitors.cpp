#include "experiments/scenario/parameter_visitors.hpp"

#include "experiments/scenario/agents_form.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/input_error.hpp"
#include "experiments/scenario/initial_set_json.hpp"
#include "experiments/scenario/parts.hpp"
#include "experiments/scenario/scenario.hpp"

namespace rescue::experiments::detail {

using core::Bound;
using core::Rule;
using detectors::Threshold;
using nlohmann::ordered_json;

std::string number_text(double x) {
  char b[32];
  std::snprintf(b, sizeof b, "%g", x);
  std::string s = b;
  if (const auto e = s.find("e+"); e != std::string::npos) s.erase(e + 1, 1);
  return s;
}

std::string capitalised(std::string s) {
  if (!s.empty()) s[0] = static_cast<char>(std::toupper(static_cast<unsigned char>(s[0])));
  return s;
}

namespace {

// A duration may be 0 when its rule says lo = 0 (closed); else it is at least 1 ns.
bool zero_allowed(const Rule& rule) {
  return rule.lo == 0 && !rule.lo_open;
}

// "expected a number > 0 and <= 1e12", "expected a number in [0, 1]", "... >= 0".
std::string range_text(const char* what, double lo, double hi, const Rule& rule) {
  const bool has_lo = std::isfinite(lo), has_hi = std::isfinite(hi);
  std::string s = std::string("expected ") + what;
  if (has_lo && has_hi && !rule.lo_open && !rule.hi_open)
    return s + " in [" + number_text(lo) + ", " + number_text(hi) + "]";
  if (has_lo) s += std::string(rule.lo_open ? " > " : " >= ") + number_text(lo);
  if (has_lo && has_hi) s += " and";
  if (has_hi) s += std::string(rule.hi_open ? " < " : " <= ") + number_text(hi);
  return s;
}

std::string bound_text(const Rule& rule) {
  switch (rule.hi_bound) {
    case Bound::agents:
      return "agents.count";
    case Bound::horizon:
      return "the horizon";
    case Bound::modes:
      return "the number of modes − 1";
    case Bound::value:
      break;
  }
  return number_text(rule.hi);
}

// An interval in docs: (0, 1e12], ≥ 0, any finite number.
std::string interval_text(const Rule& rule) {
  const bool lo = std::isfinite(rule.lo), hi = std::isfinite(rule.hi);
  if (lo && hi)
    return std::string(rule.lo_open ? "(" : "[") + number_text(rule.lo) + ", " +
           number_text(rule.hi) + (rule.hi_open ? ")" : "]");
  if (lo) return std::string(rule.lo_open ? "> " : "≥ ") + number_text(rule.lo);
  if (hi) return std::string(rule.hi_open ? "< " : "≤ ") + number_text(rule.hi);
  return "any finite number";
}

void number_limits(ordered_json& p, const Rule& rule) {
  if (std::isfinite(rule.lo)) p[rule.lo_open ? "exclusiveMinimum" : "minimum"] = rule.lo;
  if (rule.hi_bound == Bound::agents || rule.hi_bound == Bound::modes)
    p["maximum"] = kMaxAgents;
  else if (rule.hi_bound == Bound::horizon)
    p["maximum"] = kMaxHorizon;
  else if (std::isfinite(rule.hi))
    p[rule.hi_open ? "exclusiveMaximum" : "maximum"] = rule.hi;
}

}  // namespace

// ---- Reader --------------------------------------------------------------------------

std::optional<JsonReader> Reader::find(const char* key, const Rule& rule) const {
  if (rule.required) return r_.at(key);
  return r_.find(key);
}

double Reader::checked(const JsonReader& v, const Rule& rule) const {
  const double x = v.number(), lo = rule.lo;
  const double hi = rule.hi_bound == Bound::value ? rule.hi : context_.horizon;
  if ((rule.lo_open ? !(x > lo) : !(x >= lo)) || (rule.hi_open ? !(x < hi) : !(x <= hi))) {
    std::string text = range_text("a number", lo, hi, rule);
    if (*rule.why) text += std::string(": ") + rule.why;
    v.fail(text + ", got " + v.json().dump());
  }
  return x;
}

void Reader::number(const char* key, double& value, const Rule& rule) {
  if (const auto v = find(key, rule)) value = checked(*v, rule);
}

void Reader::integer(const char* key, int& value, const Rule& rule) {
  const auto v = find(key, rule);
  if (!v) return;
  double hi = rule.hi;
  if (rule.hi_bound == Bound::agents) hi = context_.agents;
  if (rule.hi_bound == Bound::modes) hi = context_.signals.modes - 1;
  value = static_cast<int>(
      v->integer(static_cast<std::int64_t>(rule.lo), static_cast<std::int64_t>(hi)));
}

void Reader::boolean(const char* key, bool& value, const Rule& rule) {
  if (const auto v = find(key, rule)) value = v->boolean();
}

void Reader::duration(const char* key, std::int64_t& ns, const Rule& rule) {
  const auto v = find(key, rule);
  if (!v) return;
  const double hi =
      rule.hi_bound == Bound::value && std::isfinite(rule.hi) ? rule.hi : context_.horizon;
  const events::Time t = read_time(*v, hi);
  if (t <= 0 && !zero_allowed(rule))
    v->fail("expected a duration of at least 1 ns, got " + v->json().dump() + " s");
  ns = t;
}

void Reader::agent_ids(const char* key, std::vector<int>& ids, const Rule& rule) {
  const auto v = find(key, rule);
  if (!v) return;
  const std::size_t n = v->size(0, static_cast<std::size_t>(context_.agents));
  std::vector<int> out;
  for (std::size_t k = 0; k < n; ++k) {
    const int id = static_cast<int>((*v)[k].integer(0, context_.agents - 1));
    if (std::find(out.begin(), out.end(), id) != out.end())
      (*v)[k].fail("expected distinct agent ids, got " + std::to_string(id) + " twice");
    out.push_back(id);
  }
  std::sort(out.begin(), out.end());
  ids = std::move(out);
}

void Reader::threshold(const char* key, Threshold& value, const Rule& rule) {
  const auto v = find(key, rule);
  if (!v) return;
  const JsonReader& r = *v;
  Threshold t;
  const std::string kind = r.at("kind").one_of({"constant", "exponential", "theorem", "envelope"});
  if (kind == "envelope") {
    // The table comes from an attack-free run (experiments/run/envelope_threshold.hpp).
    r.allow_only({"kind", "radius", "box", "positions_only", "center"});
    t.kind = Threshold::Kind::envelope;
    const bool positions_only = r.has("positions_only") && r.at("positions_only").boolean();
    if (r.has("radius") == r.has("box"))
      r.fail("expected exactly one of \"radius\" (a ball) and \"box\" (half-widths)");
    if (auto b = r.find("box")) {
      t.set = read_box_half_widths(*b, context_.agents, context_.dimension, positions_only);
    } else {
      t.set.radius = r.at("radius").positive(kMaxMagnitude);
      t.set.positions_only = positions_only;
    }
    if (auto c = r.find("center")) {
      c->allow_only({"position", "velocity"});
      t.center_position = read_agents_form(c->at("position"), context_.agents, context_.dimension);
      t.center_velocity = read_agents_form(c->at("velocity"), context_.agents, context_.dimension);
    }
  } else if (kind == "theorem") {
    // The constants come from the scenario (experiments/run/theorem_threshold.hpp).
    r.allow_only({"kind", "window"});
    t.kind = Threshold::Kind::theorem;
    if (auto w = r.find("window")) {
      t.window = w->positive(context_.horizon);
      if (const char* why = events::off_grid(t.window)) w->fail(why);
    }
  } else if (kind == "constant") {
    r.allow_only({"kind", "value"});
    t.kind = Threshold::Kind::constant;
    t.value = r.at("value").positive(kMaxMagnitude);
  } else {
    r.allow_only({"kind", "k", "rate", "floor", "since"});
    t.kind = Threshold::Kind::exponential;
    t.k = r.at("k").number(0, kMaxMagnitude);
    t.rate = r.at("rate").number(0, kMaxMagnitude);
    t.floor = r.at("floor").positive(kMaxMagnitude);
    if (auto s = r.find("since"))
      t.since = s->one_of({"start", "reset"}) == "start" ? Threshold::Since::start
                                                         : Threshold::Since::reset;
  }
  value = t;
}

void Reader::noise(const char* key, double& std, const Rule& rule) {
  const auto v = find(key, rule);
  if (!v) return;
  v->allow_only({"kind", "std"});
  const std::string kind = v->has("kind") ? v->at("kind").one_of({"none", "gaussian"}) : "gaussian";
  if (kind == "none") {
    v->allow_only({"kind"});
    std = 0;
    return;
  }
  std = v->at("std").number(0, kMaxMagnitude);
}

void Reader::numbers(const char* key, std::vector<double>& values, const Rule& rule,
                     std::size_t min_count, std::size_t max_count) {
  const auto v = find(key, rule);
  if (!v) return;
  std::vector<double> out;
  for (std::size_t k = 0, n = v->size(min_count, max_count); k < n; ++k)
    out.push_back(checked((*v)[k], rule));
  values = std::move(out);
}

void Reader::signal(const char* key, core::Signal& value, const Rule& rule) {
  if (const auto v = find(key, rule))
    value = std::get<core::Signal>(read_signal_law(*v, SignalPlace::part, context_.signals));
}

void Reader::signals(const char* key, std::vector<core::Signal>& values, const Rule& rule,
                     std::size_t min_count, std::size_t max_count) {
  const auto v = find(key, rule);
  if (!v) return;
  std::vector<core::Signal> out;
  for (std::size_t k = 0, n = v->size(min_count, max_count); k < n; ++k)
    out.push_back(
        std::get<core::Signal>(read_signal_law((*v)[k], SignalPlace::part, context_.signals)));
  values = std::move(out);
}

void Reader::samples(const char* key, core::Samples& value, const Rule& rule) {
  const auto v = find(key, rule);
  if (!v) return;
  SamplesRead& read = *context_.signals.samples;
  const SamplesRead::File& file = read.file(*v, context_.signals.files);
  read.count(file, *v);  // before the samples are copied once more
  value = file.samples;
}

void Reader::zero(const char* key, std::optional<std::complex<double>>& value, const Rule& rule) {
  const auto z = find(key, rule);
  if (!z) return;
  if (z->json().is_string()) {
    z->one_of({"largest_real"});
    value.reset();
  } else if (z->json().is_array()) {
    z->size(2, 2);
    value =
        std::complex<double>((*z)[0].number(rule.lo, rule.hi), (*z)[1].number(rule.lo, rule.hi));
  } else {
    value = std::complex<double>(z->number(rule.lo, rule.hi), 0.0);
  }
}

// ---- SchemaWriter --------------------------------------------------------------------

void SchemaWriter::add(const char* key, ordered_json p, const Rule& rule, const std::string& type,
                       const std::string& fallback) {
  std::string d = capitalised(rule.doc) + " (" + type;
  if (*rule.unit) d += std::string(", ") + rule.unit;
  if (rule.hi_bound == Bound::agents) d += ", at most agents.count";
  if (rule.hi_bound == Bound::modes) d += ", a mode index";
  d += rule.required ? ", required)." : (fallback.empty() ? ")." : ", default " + fallback + ").");
  p["title"] = key;
  p["description"] = d;
  properties[key] = std::move(p);
  if (rule.required) required.emplace_back(key);
}

void SchemaWriter::number(const char* key, double& value, const Rule& rule) {
  ordered_json p = {{"type", "number"}};
  number_limits(p, rule);
  add(key, std::move(p), rule, "number", number_text(value));
}
void SchemaWriter::integer(const char* key, int& value, const Rule& rule) {
  ordered_json p = {{"type", "integer"}};
  number_limits(p, rule);
  add(key, std::move(p), rule, "integer", std::to_string(value));
}
void SchemaWriter::boolean(const char* key, bool& value, const Rule& rule) {
  add(key, {{"type", "boolean"}}, rule, "boolean", value ? "true" : "false");
}
void SchemaWriter::duration(const char* key, std::int64_t& ns, const Rule& rule) {
  ordered_json p = zero_allowed(rule)
                       ? ordered_json{{"type", "number"}, {"minimum", 0}, {"maximum", kMaxHorizon}}
                       : ordered_json{{"$ref", "scenario.schema.json#/$defs/interval"}};
  add(key, std::move(p), rule, "seconds", number_text(events::to_seconds(ns)));
}
void SchemaWriter::agent_ids(const char* key, std::vector<int>&, const Rule& rule) {
  add(key,
      {{"type", "array"},
       {"items", {{"$ref", "scenario.schema.json#/$defs/agent_id"}}},
       {"uniqueItems", true}},
      rule, "agent ids", "none");
}
void SchemaWriter::threshold(const char* key, Threshold&, const Rule& rule) {
  add(key, {{"$ref", "scenario.schema.json#/$defs/threshold"}}, rule, "object", "");
}
void SchemaWriter::noise(const char* key, double&, const Rule& rule) {
  add(key, {{"$ref", "scenario.schema.json#/$defs/noise"}}, rule, "object", "no noise");
}
void SchemaWriter::numbers(const char* key, std::vector<double>&, const Rule& rule,
                           std::size_t min_count, std::size_t max_count) {
  ordered_json item = {{"type", "number"}};
  number_limits(item, rule);
  add(key, {{"type", "array"}, {"minItems", min_count}, {"maxItems", max_count}, {"items", item}},
      rule, std::to_string(min_count) + " to " + std::to_string(max_count) + " numbers", "");
}
void SchemaWriter::signal(const char* key, core::Signal&, const Rule& rule) {
  add(key, {{"$ref", "#/$defs/signal"}}, rule, "signal", "0");
}
void SchemaWriter::signals(const char* key, std::vector<core::Signal>&, const Rule& rule,
                           std::size_t min_count, std::size_t max_count) {
  add(key,
      {{"type", "array"},
       {"minItems", min_count},
       {"maxItems", max_count},
       {"items", {{"$ref", "#/$defs/signal"}}}},
      rule, std::to_string(min_count) + " to " + std::to_string(max_count) + " signals", "");
}
void SchemaWriter::samples(const char* key, core::Samples&, const Rule& rule) {
  add(key, {{"type", "string"}, {"minLength", 1}}, rule, "file name", "");
}
void SchemaWriter::zero(const char* key, std::optional<std::complex<double>>&, const Rule& rule) {
  const ordered_json part = {{"type", "number"}, {"minimum", rule.lo}, {"maximum", rule.hi}};
  add(key,
      {{"oneOf",
        {{{"title", "Largest real part"}, {"const", "largest_real"}},
         ordered_json{{"title", "Real zero"},
                      {"type", "number"},
                      {"minimum", rule.lo},
                      {"maximum", rule.hi}},
         {{"title", "Complex zero"},
          {"type", "array"},
          {"prefixItems", {part, part}},
          {"minItems", 2},
          {"maxItems", 2}}}}},
      rule, "\"largest_real\", a number or [re, im]", "\"largest_real\"");
}

// ---- ReferenceWriter -------------------------------------------------------------------

void ReferenceWriter::row(const char* key, const std::string& type, const Rule& rule,
                          const std::string& fallback, const std::string& allowed) {
  rows_ += std::string("| `") + key + "` | " + type + " | " + (*rule.unit ? rule.unit : "—") +
           " | " + (rule.required ? "required" : "`" + fallback + "`") + " | " + allowed + " | " +
           rule.doc + " |\n";
  keys += std::string(keys.empty() ? "" : ", ") + "`" + key + "`" +
          (rule.required ? "" : " (" + fallback + ")");
}

std::string ReferenceWriter::table() const {
  if (rows_.empty()) return "";
  return "| key | type | unit | default | allowed | meaning |\n|---|---|---|---|---|---|\n" + rows_;
}

void ReferenceWriter::number(const char* key, double& value, const Rule& rule) {
  row(key, "number", rule, number_text(value), interval_text(rule));
}
void ReferenceWriter::integer(const char* key, int& value, const Rule& rule) {
  row(key, "integer", rule, std::to_string(value), number_text(rule.lo) + " … " + bound_text(rule));
}
void ReferenceWriter::boolean(const char* key, bool& value, const Rule& rule) {
  row(key, "boolean", rule, value ? "true" : "false", "`true`, `false`");
}
void ReferenceWriter::duration(const char* key, std::int64_t& ns, const Rule& rule) {
  row(key, "number", rule, number_text(events::to_seconds(ns)),
      zero_allowed(rule)
          ? "`0 ≤ " + std::string(key) + " ≤ horizon`, on the 1 ns grid"
          : "`0 < " + std::string(key) + " ≤ horizon`, at least 1 ns, on the 1 ns grid");
}
void ReferenceWriter::agent_ids(const char* key, std::vector<int>&, const Rule& rule) {
  row(key, "array of integers", rule, "none", "distinct agent ids `0 … count−1`");
}
void ReferenceWriter::threshold(const char* key, Threshold&, const Rule& rule) {
  row(key, "object", rule, "", "[threshold](scenario.md#threshold)");
}
void ReferenceWriter::noise(const char* key, double&, const Rule& rule) {
  row(key, "object", rule, "no noise",
      "`{\"std\": σ}` or `{\"kind\": \"gaussian\", \"std\": σ}` with `0 ≤ σ ≤ 10^12`, or "
      "`{\"kind\": \"none\"}`");
}
void ReferenceWriter::numbers(const char* key, std::vector<double>&, const Rule& rule,
                              std::size_t min_count, std::size_t max_count) {
  row(key, "array of numbers", rule, "",
      std::to_string(min_count) + " … " + std::to_string(max_count) + " numbers, each " +
          interval_text(rule));
}
void ReferenceWriter::signal(const char* key, core::Signal&, const Rule& rule) {
  row(key, "signal", rule, "0", "a signal that may be a part (below)");
}
void ReferenceWriter::signals(const char* key, std::vector<core::Signal>&, const Rule& rule,
                              std::size_t min_count, std::size_t max_count) {
  row(key, "array of signals", rule, "",
      std::to_string(min_count) + " … " + std::to_string(max_count) +
          " signals that may be parts (below)");
}
void ReferenceWriter::samples(const char* key, core::Samples&, const Rule& rule) {
  row(key, "string", rule, "", "a CSV file name ([samples file](scenario.md#signals))");
}
void ReferenceWriter::zero(const char* key, std::optional<std::complex<double>>&,
                           const Rule& rule) {
  row(key, "string, number or `[re, im]`", rule, "\"largest_real\"",
      "`\"largest_real\"`, a real number, or a complex number `[re, im]`; parts in " +
          interval_text(rule));
}

// ---- Examples ----------------------------------------------------------------------------

void Examples::put(const char* key, const Rule& rule) {
  if (rule.required) j_[key] = ordered_json::parse(rule.example);
}

}  // namespace rescue::experiments::detail
