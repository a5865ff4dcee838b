#pragma once
// Errors as exceptions that carry what went wrong, where, and how to fix it.
// main() maps them to exit codes: InputError and ParameterError -> 2, UnstableError -> 3,
// OutputError -> 4.
#include <stdexcept>
#include <string>
#include <vector>

namespace hywave {

// One located problem in a case file (or on the command line).
struct Diagnostic {
  std::string file;     // case file path, or "--set" for command-line overrides
  int line = 0;         // 1-based; 0 when unknown
  int column = 0;       // 1-based; 0 when unknown
  std::string key;      // dotted key path, e.g. "fnpf.domains[0].nx"
  std::string message;  // what is wrong and what was expected
  std::string format() const;
};

// Invalid input: the run never starts. Holds every problem found in the file.
class InputError : public std::runtime_error {
 public:
  explicit InputError(std::vector<Diagnostic> diagnostics);
  InputError(const std::string& key, const std::string& message);
  const std::vector<Diagnostic>& diagnostics() const { return diagnostics_; }

 private:
  std::vector<Diagnostic> diagnostics_;
};

// A model's parameter out of its range, named as the model names it ("height", "depth"):
// the models (waves, fnpf, sph, coupling) do not know the case file's keys; the assembly
// and the case checks map each parameter to its key (an InputError). main(): exit 2.
class ParameterError : public std::invalid_argument {
 public:
  struct Problem {
    std::string parameter;  // the model's name for it
    std::string message;    // what is wrong and what was expected
  };
  explicit ParameterError(std::vector<Problem> problems);
  ParameterError(const std::string& parameter, const std::string& message);
  const std::vector<Problem>& problems() const { return problems_; }

 private:
  std::vector<Problem> problems_;
};

// The simulation went unstable (NaN, solver divergence, dry cells...).
class UnstableError : public std::runtime_error {
 public:
  UnstableError(const std::string& what, double time, const std::string& where,
                const std::string& hint);
  double time() const { return time_; }

 private:
  double time_;
};

// An output could not be written (a full disk, a read-only folder, an I/O error): names the
// file and the operating system's reason. main(): exit 4.
class OutputError : public std::runtime_error {
 public:
  OutputError(const std::string& file, const std::string& reason);
  const std::string& file() const { return file_; }

 private:
  std::string file_;
};

// The OS's reason for the last failed call (strerror(errno)), or a generic one when errno
// is 0 (a stream's failure without a system call behind it).
std::string os_reason(int err);

}  // namespace hywave
