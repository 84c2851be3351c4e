#include "experiments/scenario/defences_json.hpp"

#include <sstream>

#include "experiments/scenario/parameter_visitors.hpp"

namespace rescue::experiments {
namespace {

using nlohmann::ordered_json;

const char* role_name(detectors::DefenceRole role) {
  switch (role) {
    case detectors::DefenceRole::observers:
      return "detector (observers)";
    case detectors::DefenceRole::protocol:
      return "protocol (sampled)";
    case detectors::DefenceRole::none:
      break;
  }
  return "—";
}

std::string described(const detectors::DefenceKind& kind) {
  return detail::capitalised(kind.summary) +
         (kind.citation.empty() ? "" : " (" + kind.citation + ")") + ".";
}

}  // namespace

detectors::DetectorSpec read_defence(const JsonReader& r, const events::SimulationSpec& spec) {
  std::vector<std::string> names;
  for (const auto& k : detectors::defence_kinds()) names.push_back(k.name);
  const detectors::DefenceKind* kind = detectors::find_defence_kind(r.at("kind").one_of(names));
  auto parameters = kind->defaults();
  detail::ParameterContext context;
  context.horizon = events::to_seconds(spec.horizon);
  context.agents = spec.agents();
  context.dimension = spec.dimension;
  detail::read_declared(r, *parameters, context, {"kind"});
  if (kind->check)
    if (const auto error = kind->check(*parameters, spec)) {
      JsonReader at = r;
      std::istringstream path(error->key);
      for (std::string part; std::getline(path, part, '.');) at = at.at(part.c_str());
      at.fail(error->expected);
    }
  return detectors::DetectorSpec(*kind, std::move(parameters));
}

ordered_json defence_schema() {
  ordered_json branches = ordered_json::array();
  for (const auto& kind : detectors::defence_kinds())
    branches.push_back(
        detail::schema_branch(*kind.defaults(), kind.name, kind.title, described(kind)));
  return {{"type", "object"},
          {"title", "Detector"},
          {"description",
           "What the cooperative agents run against attacks, by \"kind\" (object, optional; "
           "default {\"kind\": \"none\"}). Generated from the defences' declarations "
           "(detectors/registry.cpp)."},
          {"oneOf", std::move(branches)}};
}

std::string defence_reference() {
  std::string out =
      "## Defences (`detector.kind`)\n\n"
      "| `kind` | role | what it is |\n|---|---|---|\n";
  for (const auto& kind : detectors::defence_kinds())
    out += "| [`" + kind.name + "`](#" + kind.name + ") | " + role_name(kind.role) + " | " +
           kind.summary + (kind.citation.empty() ? "" : " (" + kind.citation + ")") + " |\n";
  for (const auto& kind : detectors::defence_kinds()) {
    detail::ReferenceWriter w;
    kind.defaults()->describe(w);
    out += "\n### " + kind.name + "\n\n**" + kind.title + ".** " +
           detail::capitalised(kind.summary) + ".";
    if (!kind.citation.empty()) out += " After " + kind.citation + ".";
    out += std::string(" Each cooperative agent measures the positions of its ") +
           (kind.measured == detectors::Measured::two_hop ? "2-hop" : "1-hop") +
           " neighbourhood and its own velocity.\n\n";
    const std::string table = w.table();
    out += table.empty() ? "No keys besides `kind`.\n" : table;
  }
  return out;
}

std::vector<ordered_json> defence_examples() {
  std::vector<ordered_json> out;
  for (const auto& kind : detectors::defence_kinds()) {
    ordered_json j = {{"kind", kind.name}};
    detail::Examples examples(j);
    kind.defaults()->describe(examples);
    out.push_back(std::move(j));
  }
  return out;
}

}  // namespace rescue::experiments
