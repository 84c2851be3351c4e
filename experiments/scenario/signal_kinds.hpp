#pragma once
// The attack signals a scenario may name, in one registration table (signal_kinds.cpp). A
// kind is declared once -- its name, its formula, its parameters with their type, unit,
// default and range (core/parameters.hpp), where it may stand, and the law it builds --
// and the loader, the JSON Schema entries (docs/schema/kinds.schema.json) and the docs
// table (docs/reference.md) of the kind are derived from that declaration.
#include <nlohmann/json.hpp>

#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "core/parameters.hpp"
#include "events/spec.hpp"
#include "experiments/scenario/input_files.hpp"
#include "experiments/scenario/json_reader.hpp"
#include "experiments/scenario/zda.hpp"

namespace rescue::experiments {

// Where a signal stands: an attack's whole signal, one of its per-axis signals, or a part
// of another signal (a sum's term, a product's factor, a feedback law's reference).
enum class SignalPlace { whole, axis, part };

// The parameter types of signals on top of core's.
class SignalVisitor : public virtual core::ParameterVisitor {
 public:
  // Rule::lo and hi bound every number of the list.
  virtual void numbers(const char* key, std::vector<double>& values, const core::Rule& rule,
                       std::size_t min_count, std::size_t max_count) = 0;
  virtual void signal(const char* key, core::Signal& value, const core::Rule& rule) = 0;
  virtual void signals(const char* key, std::vector<core::Signal>& values, const core::Rule& rule,
                       std::size_t min_count, std::size_t max_count) = 0;
  // A CSV file of (time, value) rows, named relative to the scenario (docs/scenario.md).
  virtual void samples(const char* key, core::Samples& value, const core::Rule& rule) = 0;
  // An invariant zero: "largest_real" (none), a real number, or [re, im].
  virtual void zero(const char* key, std::optional<std::complex<double>>& value,
                    const core::Rule& rule) = 0;
};

// What a signal kind builds: a signal of s, a feedback tracking law, or a zero-dynamics
// attack (built once the whole scenario is known, experiments/scenario/zda.hpp).
using SignalLaw = std::variant<core::Signal, events::Feedback, ZdaRequest>;

struct SignalParameters {
  virtual ~SignalParameters() = default;
  virtual void describe(SignalVisitor& v) = 0;
  virtual SignalLaw law() const = 0;
};

struct SignalKind {
  std::string name;     // the signal's "kind"
  std::string title;    // a few words
  std::string formula;  // its value, "u(s) = ..." (or what it is)
  std::vector<SignalPlace> places = {SignalPlace::whole, SignalPlace::axis, SignalPlace::part};
  std::function<std::unique_ptr<SignalParameters>()> defaults;
};

// The table, in the order the docs list it.
const std::vector<SignalKind>& signal_kinds();

// The samples files a scenario's signals name: each file is read once, however many
// signals name it; every naming counts its sample times after 0, each an event of the run
// (attack_segment), against kMaxScheduledEvents, refused at the naming that passes it.
struct SamplesRead {
  struct File {
    core::Samples samples;
    double after_zero = 0;  // sample times > 0
  };
  // The file named at r (read on its first naming; a bad file is refused at r).
  const File& file(const JsonReader& r, const InputFiles& files);
  // Adds a naming of f, refused at r once the namings so far pass kMaxScheduledEvents.
  void count(const File& f, const JsonReader& r);

  std::map<std::string, File> files;  // by path
  double segments = 0;                // over every naming so far
};

// What reading a signal needs of the scenario.
struct SignalContext {
  InputFiles files;  // where sample files resolve, and their bytes
  int modes = 0;     // the topology's modes (zda)
  // The samples files the signals name, shared by the copies of the context.
  std::shared_ptr<SamplesRead> samples = std::make_shared<SamplesRead>();
};

// The signal object at r, at `place`: its kind from the table (an unknown kind, or one
// that may not stand there, is an error naming where it may), its parameters, and for a
// plain signal the exosystem size limit. Throws core::InputError.
SignalLaw read_signal_law(const JsonReader& r, SignalPlace place, const SignalContext& context);

// The generated $defs of kinds.schema.json: "signal" (the kinds that may be parts), a def
// per other kind, "axis_signal" (per-axis) and "attack_signal" (whole).
nlohmann::ordered_json signal_schema_defs();
// docs/reference.md's section on the signals.
std::string signal_reference();
// Each kind at each place it may stand, its required keys at their example values:
// {"kind", "place": "whole" | "axis" | "part", "dimension": d, "attack": an "attacks"
// entry}.
std::vector<nlohmann::ordered_json> signal_examples();

}  // namespace rescue::experiments
