#include <pybind11/pybind11.h>

#include "core/input_error.hpp"
#include "core/parallel.hpp"
#include "events/simulator.hpp"
#include "experiments/run/run.hpp"
#include "experiments/scenario/json_reader.hpp"
#include "python/src/bindings.hpp"

namespace rescue::python {

SignalPoll::SignalPoll()
    : main_thread_(py::module_::import("threading")
                       .attr("main_thread")()
                       .attr("ident")
                       .cast<unsigned long>() == PyThread_get_thread_ident()),
      last_(std::chrono::steady_clock::now()) {}

void SignalPoll::operator()() {
  if (!main_thread_ || ++calls_ % 16 != 0) return;
  const auto now = std::chrono::steady_clock::now();
  if (now - last_ < std::chrono::milliseconds(50)) return;
  last_ = now;
  py::gil_scoped_acquire gil;
  if (PyErr_CheckSignals() != 0) throw PythonErrorPending();
}

}  // namespace rescue::python

namespace {

// A message may quote bytes of the user's input that are not UTF-8 (a file name, a key):
// they are shown as \xNN escapes rather than failing the error itself.
pybind11::str text(const std::string& s) {
  PyObject* o =
      PyUnicode_DecodeUTF8(s.data(), static_cast<Py_ssize_t>(s.size()), "backslashreplace");
  if (!o) throw pybind11::error_already_set();
  return pybind11::reinterpret_steal<pybind11::str>(o);
}

}  // namespace

PYBIND11_MODULE(_core, m) {
  namespace py = pybind11;
  using namespace rescue;
  m.doc() = "Compiled core of the rescue package; use the documented API of `rescue`.";
  m.attr("version") = experiments::version();
  core::keep_freed_memory();  // as a campaign does: runs on Python threads then scale
  m.attr("git_commit") = experiments::git_commit();
  // Scenario.from_dict refuses deeper dicts itself, naming their path (rescue/scenario.py).
  m.attr("max_json_depth") = experiments::kMaxJsonDepth;
  // The Python classes live in rescue/errors.py, so that they carry attributes and
  // docstrings like any Python exception.
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const core::InputError& e) {
      const py::object cls = py::module_::import("rescue.errors").attr("InputError");
      const py::object error =
          cls(text(e.what()), text(e.file()), text(e.where()), text(e.expected()));
      PyErr_SetObject(cls.ptr(), error.ptr());
    } catch (const events::NumericalError& e) {
      const py::object cls = py::module_::import("rescue.errors").attr("RunError");
      PyErr_SetObject(cls.ptr(), text(e.what()).ptr());
    }
  });
  python::bind_runs(m);
  python::bind_analysis(m);
  python::bind_campaigns(m);
  python::bind_participants(m);
}
