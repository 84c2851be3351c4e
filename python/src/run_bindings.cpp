// Scenarios and runs: rescue.Scenario and rescue.run (python/rescue/scenario.py, runs.py).
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <chrono>
#include <memory>
#include <optional>
#include <sstream>
#include <stdexcept>

#include "core/input_error.hpp"
#include "core/parallel.hpp"
#include "detectors/observer_parameters.hpp"
#include "experiments/campaign/record.hpp"
#include "experiments/run/resolution.hpp"
#include "experiments/run/run.hpp"
#include "experiments/scenario/json_path.hpp"
#include "experiments/scenario/scenario.hpp"
#include "python/src/bindings.hpp"
#include "python/src/participants.hpp"

namespace rescue::python {
namespace {

using experiments::Scenario;
using ScenarioPtr = std::shared_ptr<Scenario>;  // never changed after loading

template <class T>
py::array_t<T> to_numpy(std::vector<T>&& v) {
  auto* owner = new std::vector<T>(std::move(v));
  py::capsule free_when_done(owner, [](void* p) { delete static_cast<std::vector<T>*>(p); });
  return py::array_t<T>({owner->size()}, {sizeof(T)}, owner->data(), free_when_done);
}

// What an external participant makes impossible, refused before the run: residuals of
// observers a Python detector replaced, and the theorem threshold under a Python protocol
// (eq. res_threshold is about the scenario's own continuous protocol).
void refuse_replaced_outputs(const Scenario& sc, const experiments::ExternalDefences& external,
                             bool residuals) {
  if (residuals && external.detector)
    throw core::InputError("rescue.run", "residuals",
                           "expected residuals=False with detector=: the Python detector takes "
                           "the place of the scenario's observers, which record the residuals");
  const auto kind = sc.detector.observers()
                        ? sc.detector.as<detectors::ObserverParameters>().threshold.kind
                        : detectors::Threshold::Kind::constant;
  if (external.protocol &&
      (kind == detectors::Threshold::Kind::theorem || kind == detectors::Threshold::Kind::envelope))
    throw core::InputError(
        sc.file, "detector.threshold",
        std::string("kind \"") +
            (kind == detectors::Threshold::Kind::theorem ? "theorem" : "envelope") +
            "\" bounds the residuals of the scenario's own continuous "
            "protocol, not of a Python protocol (protocol=)");
}

py::dict run(const ScenarioPtr& sc, double sample_dt, bool residuals,
             const std::vector<int>& residual_agents, bool trace, int threads,
             const std::string& propagation, const py::object& protocol, const py::object& detector,
             bool isolate) {
  const char* source = "rescue.run";
  if (threads < 1 || threads > 256)
    throw core::InputError(source, "threads", "expected a thread count in 1..256");
  const auto method = core::propagation_method(propagation);
  if (!method)
    throw core::InputError(
        source, "propagation",
        "expected \"auto\", \"dense\", \"cascade\" or \"sparse\", got \"" + propagation + "\"");
  experiments::check_output_request(*sc, sample_dt, residuals, residual_agents,
                                    {source, "samples", "residuals=True", "residual_agents"});
  experiments::RunOptions options;
  options.propagation = *method;
  options.execution.threads = threads;
  options.external =
      external_defences(protocol, detector, isolate, events::to_seconds(sc->simulation->horizon));
  refuse_replaced_outputs(*sc, options.external, residuals);
  experiments::SampleTable samples;
  experiments::ResidualTable residual_rows;
  std::ostringstream trace_text;
  if (sample_dt > 0) {
    options.sample_table = &samples;
    options.sample_dt = events::from_seconds(sample_dt);
  }
  if (residuals) {
    options.residual_table = &residual_rows;
    options.residual_agents = residual_agents;
  }
  if (trace) options.trace = &trace_text;
  double call_s = 0;
  std::string metrics;
  const std::string summary = without_gil([&](SignalPoll& poll) {
    options.interruption_point = [&poll] { poll(); };
    const auto start = std::chrono::steady_clock::now();
    const experiments::RunSummary typed = experiments::run(experiments::resolve(*sc), options);
    auto j = experiments::summary_json(typed);
    call_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    // The campaign's per-run metrics, from the same typed summary
    // (experiments/campaign/record.hpp).
    metrics = experiments::metrics_to_json(experiments::run_metrics(typed, *sc)).dump();
    return j.dump();
  });
  py::dict out;
  out["summary"] = summary;
  out["metrics"] = metrics;
  // The whole run_scenario call, as the command line makes it (its summary's wall_time_s
  // stops before the run's state is freed): bench/python/python_bench.py's baseline.
  out["run_scenario_s"] = call_s;
  if (sample_dt > 0) {
    const auto columns =
        static_cast<std::size_t>(1 + 2 * sc->simulation->agents() * sc->simulation->dimension);
    const std::size_t rows = samples.rows.size() / columns;
    auto flat = to_numpy(std::move(samples.rows));
    out["samples"] = flat.reshape({rows, columns});
  }
  if (residuals) {
    py::dict r;
    r["time"] = to_numpy(std::move(residual_rows.time));
    r["detector"] = to_numpy(std::move(residual_rows.detector));
    r["neighbour"] = to_numpy(std::move(residual_rows.neighbour));
    r["value"] = to_numpy(std::move(residual_rows.residual));
    r["threshold"] = to_numpy(std::move(residual_rows.threshold));
    out["residuals"] = r;
  }
  if (trace) out["trace"] = trace_text.str();
  return out;
}

}  // namespace

void bind_runs(py::module_& m) {
  py::class_<Scenario, ScenarioPtr>(m, "LoadedScenario",
                                    "A validated scenario (wrapped by rescue.Scenario)")
      .def_property_readonly("name", [](const Scenario& s) { return s.name; })
      .def_property_readonly("file", [](const Scenario& s) { return s.file; })
      .def_property_readonly("sha256", [](const Scenario& s) { return s.sha256; })
      .def_property_readonly("agents", [](const Scenario& s) { return s.simulation->agents(); })
      .def_property_readonly("dimension", [](const Scenario& s) { return s.simulation->dimension; })
      .def_property_readonly(
          "horizon", [](const Scenario& s) { return events::to_seconds(s.simulation->horizon); })
      .def_property_readonly("adversaries", &Scenario::adversaries)
      .def_property_readonly("observers", [](const Scenario& s) { return s.detector.observers(); })
      .def_property_readonly("input_files", [](const Scenario& s) { return s.input_files; })
      .def_property_readonly(
          "warnings",  // (file, path, message, the one line) of each
          [](const Scenario& s) {
            std::vector<std::tuple<std::string, std::string, std::string, std::string>> out;
            for (const auto& w : s.warnings) out.emplace_back(w.file, w.where, w.message, w.what());
            return out;
          })
      .def("source_json", [](const Scenario& s) { return s.source.dump(); });
  m.def(
      "load_scenario",
      [](const std::string& path) {
        return without_gil([&](SignalPoll&) {
          return std::make_shared<Scenario>(experiments::load_scenario(path));
        });
      },
      py::arg("path"));
  m.def(
      "scenario_from_text",
      [](const std::string& text, const std::string& file, const std::string& base_dir,
         const std::optional<std::string>& sha256) {
        auto sc = std::make_shared<Scenario>(experiments::scenario_from_text(text, file, base_dir));
        if (sha256) sc->sha256 = *sha256;  // an unpickled scenario keeps its file's provenance
        return sc;
      },
      py::arg("text"), py::arg("file"), py::arg("base_dir"), py::arg("sha256") = py::none());
  m.def(
      "set_paths",
      [](const std::string& text, const std::vector<std::pair<std::string, std::string>>& values) {
        // Scenario.with_values: the paths and the rule of a campaign's sweeps.
        const char* source = "rescue.Scenario.with_values";
        nlohmann::ordered_json j = nlohmann::ordered_json::parse(text);
        for (const auto& [path, value] : values) {
          try {
            experiments::JsonPath::parse(path).set(j, nlohmann::ordered_json::parse(value));
          } catch (const std::invalid_argument& e) {
            throw core::InputError(source, path, e.what());
          }
        }
        return j.dump();
      },
      py::arg("text"), py::arg("values"));
  m.def("run", &run, py::arg("scenario"), py::arg("sample_dt"), py::arg("residuals"),
        py::arg("residual_agents"), py::arg("trace"), py::arg("threads"), py::arg("propagation"),
        py::arg("protocol") = py::none(), py::arg("detector") = py::none(),
        py::arg("isolate") = true);
  m.def("metric_names", &experiments::metric_names);
}

}  // namespace rescue::python
