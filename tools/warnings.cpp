#include "tools/warnings.hpp"

#include <cstdio>
#include <string>

namespace rescue::tools {
namespace {

bool warnings_are_errors = false;  // one process, one command line

}  // namespace

void add_warnings_as_errors_flag(CLI::App& command) {
  command.add_flag("--warnings-as-errors", warnings_are_errors,
                   "Treat warnings about suspicious input as errors: exit 2 before any work, "
                   "nothing written");
}

void report_warnings(const std::vector<core::InputWarning>& warnings) {
  for (const auto& w : warnings) std::fprintf(stderr, "warning: %s\n", w.what().c_str());
  if (warnings_are_errors && !warnings.empty())
    throw core::InputError(core::kCommandLine, "--warnings-as-errors",
                           std::to_string(warnings.size()) +
                               (warnings.size() == 1 ? " warning" : " warnings") +
                               " above; nothing was run or written");
}

}  // namespace rescue::tools
