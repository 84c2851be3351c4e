// The registration table of the attack signals (signal_kinds.hpp): each kind's parameters
// and the law they build, then the reading, schema and docs derived from the table.
#include "experiments/scenario/signal_kinds.hpp"

#include <algorithm>

#include "core/input_error.hpp"
#include "experiments/scenario/parameter_visitors.hpp"
#include "experiments/scenario/parts.hpp"
#include "experiments/scenario/scenario.hpp"

namespace rescue::experiments {
namespace {

using core::Rule;
using nlohmann::ordered_json;

constexpr std::size_t kMaxSignalTerms = 64;
constexpr int kMaxExoDim = 256;

// A number of magnitude at most kMaxMagnitude.
Rule magnitude(const char* doc, bool required, const char* unit = "") {
  return {.doc = doc,
          .unit = unit,
          .required = required,
          .lo = -kMaxMagnitude,
          .hi = kMaxMagnitude,
          .example = "1.0"};
}

template <class P>
SignalKind kind(const char* name, const char* title, const char* formula,
                std::vector<SignalPlace> places = {SignalPlace::whole, SignalPlace::axis,
                                                   SignalPlace::part}) {
  return {name, title, formula, std::move(places), [] { return std::make_unique<P>(); }};
}

const core::Signal kZero{core::Polynomial{{0.0}}};

struct Constant : SignalParameters {
  double value = 0;
  void describe(SignalVisitor& v) override {
    v.number("value", value, magnitude("the value", true));
  }
  SignalLaw law() const override { return core::Signal{core::Polynomial{{value}}}; }
};

struct Ramp : SignalParameters {
  double slope = 0, offset = 0;
  void describe(SignalVisitor& v) override {
    v.number("slope", slope, magnitude("the slope", true, "1/s"));
    v.number("offset", offset, magnitude("the value at s = 0", false));
  }
  SignalLaw law() const override { return core::Signal{core::Polynomial{{offset, slope}}}; }
};

struct Polynomial : SignalParameters {
  std::vector<double> coefficients;
  void describe(SignalVisitor& v) override {
    Rule r = magnitude("c0, c1, c2, ...: ascending powers of s", true);
    r.example = "[0.0, 0.5]";
    v.numbers("coefficients", coefficients, r, 1, 16);
  }
  SignalLaw law() const override { return core::Signal{core::Polynomial{coefficients}}; }
};

struct Sinusoid : SignalParameters {
  double amplitude = 0, frequency = 0, phase = 0;
  void describe(SignalVisitor& v) override {
    v.number("amplitude", amplitude, magnitude("the amplitude", true));
    v.number("frequency", frequency,
             {.doc = "the frequency (0: a constant)",
              .unit = "Hz",
              .required = true,
              .lo = 0,
              .hi = 1e6,
              .example = "0.5"});
    v.number("phase", phase, magnitude("the phase", false, "rad"));
  }
  SignalLaw law() const override {
    return core::Signal{core::Sinusoid{amplitude, frequency, phase}};
  }
};

struct Exponential : SignalParameters {
  double amplitude = 0, rate = 0;
  void describe(SignalVisitor& v) override {
    v.number("amplitude", amplitude, magnitude("the value at s = 0", true));
    v.number("rate", rate,
             {.doc = "the growth rate",
              .unit = "1/s",
              .required = true,
              .lo = -1e3,
              .hi = 1e3,
              .example = "-0.5"});
  }
  SignalLaw law() const override { return core::Signal{core::Exponential{amplitude, rate}}; }
};

constexpr const char* kPartExample = R"([{"kind": "constant", "value": 1.0}])";

struct Sum : SignalParameters {
  std::vector<core::Signal> terms;
  void describe(SignalVisitor& v) override {
    v.signals("terms", terms,
              {.doc = "the signals added", .required = true, .example = kPartExample}, 1,
              kMaxSignalTerms);
  }
  SignalLaw law() const override { return core::Signal{core::Sum{terms}}; }
};

struct Product : SignalParameters {
  std::vector<core::Signal> factors;
  void describe(SignalVisitor& v) override {
    v.signals("factors", factors,
              {.doc = "the signals multiplied", .required = true, .example = kPartExample}, 1,
              kMaxSignalTerms);
  }
  SignalLaw law() const override { return core::Signal{core::Product{factors}}; }
};

struct SamplesFile : SignalParameters {
  core::Samples samples;
  void describe(SignalVisitor& v) override {
    v.samples("file", samples,
              {.doc = "the CSV file of (time, value) rows, relative to the scenario file",
               .required = true,
               .example = R"("attack.csv")"});
  }
  SignalLaw law() const override { return core::Signal{samples}; }
};

struct Feedback : SignalParameters {
  events::Feedback f{0, 0, kZero, kZero, kZero};
  void describe(SignalVisitor& v) override {
    v.number("kp", f.kp, magnitude("the gain on the position error", true, "1/s²"));
    v.number("kv", f.kv, magnitude("the gain on the velocity error", true, "1/s"));
    v.signal("position", f.position, {.doc = "the reference displacement from p̃_i(start)"});
    v.signal("velocity", f.velocity, {.doc = "the reference velocity"});
    v.signal("feedforward", f.feedforward, {.doc = "the input added to the feedback"});
  }
  SignalLaw law() const override { return f; }
};

struct Zda : SignalParameters {
  ZdaRequest request;
  void describe(SignalVisitor& v) override {
    v.integer("mode", request.mode,
              {.doc = "the mode whose zero dynamics it follows",
               .required = true,
               .lo = 0,
               .hi_bound = core::Bound::modes,
               .example = "0"});
    v.number("amplitude", request.amplitude,
             {.doc = "the largest initial position offset of an attacker",
              .unit = "length",
              .required = true,
              .lo = 0,
              .hi = kMaxMagnitude,
              .lo_open = true,
              .example = "0.5"});
    v.zero("zero", request.zero,
           {.doc = "the attack's exponent lambda: it must be an invariant zero",
            .unit = "1/s",
            .lo = -1e6,
            .hi = 1e6});
  }
  SignalLaw law() const override { return request; }
};

const char* place_name(SignalPlace p) {
  switch (p) {
    case SignalPlace::axis:
      return "one of an attack's per-axis signals";
    case SignalPlace::part:
      return "part of another signal";
    case SignalPlace::whole:
      break;
  }
  return "an attack's whole signal";
}

bool may_stand(const SignalKind& k, SignalPlace p) {
  return std::find(k.places.begin(), k.places.end(), p) != k.places.end();
}

std::string places_text(const SignalKind& k) {
  if (may_stand(k, SignalPlace::part)) return "anywhere";
  if (may_stand(k, SignalPlace::axis)) return "an attack's whole signal, or one per axis";
  return "an attack's whole signal only";
}

}  // namespace

const std::vector<SignalKind>& signal_kinds() {
  static const std::vector<SignalKind> table = {
      kind<Constant>("constant", "Constant", "u(s) = value"),
      kind<Ramp>("ramp", "Ramp", "u(s) = offset + slope·s"),
      kind<Polynomial>("polynomial", "Polynomial", "u(s) = c0 + c1·s + c2·s² + …"),
      kind<Sinusoid>("sinusoid", "Sinusoid", "u(s) = amplitude·sin(2π·frequency·s + phase)"),
      kind<Exponential>("exponential", "Exponential", "u(s) = amplitude·e^(rate·s)"),
      kind<Sum>("sum", "Sum", "u(s) = the sum of the terms"),
      kind<Product>("product", "Product", "u(s) = the product of the factors"),
      kind<SamplesFile>("samples", "Samples",
                        "u(s) = piecewise linear through the file's points (constant outside "
                        "them); every sample time after 0 is an event"),
      kind<Feedback>("feedback", "Feedback tracking attack",
                     "u = feedforward(s) − kp·(p̃_i − p̃_i(start) − position(s)) − "
                     "kv·(v_i − velocity(s)): the attacker steers its own state along a "
                     "reference",
                     {SignalPlace::whole, SignalPlace::axis}),
      kind<Zda>("zda", "Zero-dynamics attack",
                "a stealthy attack built at load time from an output-zeroing direction of mode "
                "`mode` (Pasqualetti, Bicchi & Bullo 2012); every zda attack of the scenario "
                "shares it and starts at 0",
                {SignalPlace::whole}),
  };
  return table;
}

const SamplesRead::File& SamplesRead::file(const JsonReader& r, const InputFiles& input) {
  const std::string path = input.path(r).string();
  if (const auto f = files.find(path); f != files.end()) return f->second;
  constexpr std::uintmax_t kMaxSampleFileBytes = 64u << 20;
  File f;
  try {
    f.samples = parse_samples_csv(input.read(path, kMaxSampleFileBytes), path);
  } catch (const core::InputError& e) {  // name the scenario's JSON path too
    r.fail(e.what());
  }
  f.after_zero = static_cast<double>(std::count_if(f.samples.times.begin(), f.samples.times.end(),
                                                   [](double t) { return t > 0; }));
  return files.emplace(path, std::move(f)).first->second;
}

void SamplesRead::count(const File& f, const JsonReader& r) {
  segments += f.after_zero;
  if (segments > kMaxScheduledEvents)
    r.fail(
        "the samples files named so far give more than 2e8 sample times after 0, each an event "
        "of the run (attack_segment), and the limit is 2e8 events per run: use fewer rows or "
        "fewer sampled signals");
}

SignalLaw read_signal_law(const JsonReader& r, SignalPlace place, const SignalContext& context) {
  std::vector<std::string> names;
  for (const auto& k : signal_kinds()) names.push_back(k.name);
  const std::string name = r.at("kind").one_of(names);
  const SignalKind& k = *std::find_if(signal_kinds().begin(), signal_kinds().end(),
                                      [&](const SignalKind& s) { return s.name == name; });
  if (!may_stand(k, place)) {
    if (place == SignalPlace::axis)
      r.fail("a \"" + name +
             "\" attack is one signal with a \"direction\", not one signal per axis");
    r.fail("a \"" + name + "\" attack must be the attack's whole signal, not " + place_name(place));
  }
  if (name == "zda" && context.modes == 0)
    r.fail("a zda attack needs a topology with modes (not proximity)");
  auto parameters = k.defaults();
  detail::ParameterContext c;
  c.horizon = kMaxHorizon;
  c.signals = context;
  detail::read_declared(r, *parameters, c, {"kind"});
  SignalLaw law = parameters->law();
  if (const auto* s = std::get_if<core::Signal>(&law);
      s && core::exosystem_dim(*s, kMaxExoDim) > kMaxExoDim)
    r.fail("signal needs more than " + std::to_string(kMaxExoDim) + " exosystem states");
  return law;
}

// "signal": a oneOf of the kinds that may be parts; each other kind a def of its own
// (named by its kind), so that "axis_signal" and "attack_signal" are oneOfs of references
// and every kind's branch appears once.
ordered_json signal_schema_defs() {
  ordered_json parts = ordered_json::array();
  ordered_json defs = ordered_json::object();
  ordered_json axis = ordered_json::array({{{"$ref", "#/$defs/signal"}}});
  ordered_json whole = ordered_json::array({{{"$ref", "#/$defs/signal"}}});
  for (const auto& k : signal_kinds()) {
    ordered_json branch = detail::schema_branch(*k.defaults(), k.name, k.title, k.formula + ".");
    if (may_stand(k, SignalPlace::part)) {
      parts.push_back(std::move(branch));
      continue;
    }
    branch["type"] = "object";
    defs[k.name] = std::move(branch);
    const ordered_json ref = {{"$ref", "#/$defs/" + k.name}};
    if (may_stand(k, SignalPlace::axis)) axis.push_back(ref);
    if (may_stand(k, SignalPlace::whole)) whole.push_back(ref);
  }
  defs["signal"] = {{"type", "object"},
                    {"title", "Signal"},
                    {"description",
                     "A signal of s = t - start, by \"kind\", that may be part of another (it must "
                     "need at most 256 exosystem states)."},
                    {"oneOf", std::move(parts)}};
  defs["axis_signal"] = {{"title", "Per-axis attack signal"},
                         {"description", "One axis's signal of an attack given one per axis."},
                         {"oneOf", std::move(axis)}};
  defs["attack_signal"] = {{"title", "Attack signal"},
                           {"description",
                            "An attack's whole signal, by \"kind\". Generated from the signals' "
                            "declarations (experiments/scenario/signal_kinds.cpp)."},
                           {"oneOf", std::move(whole)}};
  return defs;
}

std::string signal_reference() {
  std::string out =
      "## Attack signals (`attacks[k].signal.kind`)\n\n"
      "`s` is seconds since the attack's `start`. Numbers are bounded by `|x| ≤ 10^12` unless "
      "a key says otherwise.\n\n"
      "| `kind` | keys (default) | value | where it may stand |\n|---|---|---|---|\n";
  std::string details;
  for (const auto& k : signal_kinds()) {
    detail::ReferenceWriter w;
    k.defaults()->describe(w);
    out += "| [`" + k.name + "`](#" + k.name + ") | " + w.keys + " | " + k.formula + " | " +
           places_text(k) + " |\n";
    details += "\n### " + k.name + "\n\n**" + k.title + ".** " + k.formula + ".\n\n" + w.table();
  }
  return out + details;
}

std::vector<ordered_json> signal_examples() {
  std::vector<ordered_json> out;
  for (const auto& k : signal_kinds()) {
    ordered_json signal = {{"kind", k.name}};
    detail::Examples examples(signal);
    k.defaults()->describe(examples);
    const ordered_json attack = {{"agent", 0}, {"mode", "additive"}, {"start", 0.0}};
    for (const SignalPlace place : k.places) {
      ordered_json a = attack;
      if (place == SignalPlace::whole) a["signal"] = signal;
      if (place == SignalPlace::axis) a["signal"] = ordered_json::array({signal, signal});
      if (place == SignalPlace::part)
        a["signal"] = {{"kind", "sum"}, {"terms", ordered_json::array({signal})}};
      out.push_back({{"kind", k.name},
                     {"place", place == SignalPlace::whole  ? "whole"
                               : place == SignalPlace::axis ? "axis"
                                                            : "part"},
                     {"dimension", place == SignalPlace::axis ? 2 : 1},
                     {"attack", std::move(a)}});
    }
  }
  return out;
}

}  // namespace rescue::experiments
