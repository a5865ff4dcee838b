#include "core/error.hpp"

#include <fmt/format.h>

#include <cstring>

namespace hywave {

std::string Diagnostic::format() const {
  std::string loc = file.empty() ? std::string("<input>") : file;
  if (line > 0) loc += fmt::format(":{}:{}", line, column);
  if (!key.empty()) return fmt::format("{}: error: '{}': {}", loc, key, message);
  return fmt::format("{}: error: {}", loc, message);
}

static std::string join(const std::vector<Diagnostic>& d) {
  std::string s;
  for (const auto& x : d) {
    if (!s.empty()) s += '\n';
    s += x.format();
  }
  return s;
}

InputError::InputError(std::vector<Diagnostic> diagnostics)
    : std::runtime_error(join(diagnostics)), diagnostics_(std::move(diagnostics)) {}

InputError::InputError(const std::string& key, const std::string& message)
    : InputError(std::vector<Diagnostic>{Diagnostic{"", 0, 0, key, message}}) {}

static std::string join(const std::vector<ParameterError::Problem>& p) {
  std::string s;
  for (const auto& x : p) {
    if (!s.empty()) s += '\n';
    s += fmt::format("{}: {}", x.parameter, x.message);
  }
  return s;
}

ParameterError::ParameterError(std::vector<Problem> problems)
    : std::invalid_argument(join(problems)), problems_(std::move(problems)) {}

ParameterError::ParameterError(const std::string& parameter, const std::string& message)
    : ParameterError(std::vector<Problem>{Problem{parameter, message}}) {}

UnstableError::UnstableError(const std::string& what, double time, const std::string& where,
                             const std::string& hint)
    : std::runtime_error(fmt::format("unstable at t = {:.4f} s ({}): {}. Try: {}", time, where,
                                     what, hint)),
      time_(time) {}

OutputError::OutputError(const std::string& file, const std::string& reason)
    : std::runtime_error(fmt::format("cannot write {}: {}", file, reason)), file_(file) {}

std::string os_reason(int err) {
  return err != 0 ? std::string(std::strerror(err)) : std::string("write failed (disk full or I/O error)");
}

}  // namespace hywave
