#pragma once
// Command-line overrides (--set key.path=value) applied to the YAML tree of a case.
#include <yaml-cpp/yaml.h>

#include <string>
#include <vector>

#include "core/error.hpp"
#include "io/case.hpp"

namespace hywave::io {

// Applies each override to `root` (a map) in order. The value is parsed as YAML, so
// `[1, 2]`, `{x_min: 0}` and `auto` work; list elements are addressed by index
// (fnpf.domains.0.nx); missing map keys (and maps) are created. A path that cannot be
// followed, or a value that is not YAML, adds a diagnostic with file "--set" to
// `diags`. Returns the key paths (reader form: fnpf.domains[0].nx) of the nodes each
// override set or created, for attribute_to_overrides.
std::vector<std::string> apply_overrides(YAML::Node& root, const std::vector<Override>& overrides,
                                         std::vector<Diagnostic>& diags);

// Diagnostics whose key lies at or below one of `paths` concern a value that came
// from --set: their file becomes "--set" and their line and column 0.
void attribute_to_overrides(std::vector<Diagnostic>& diags, const std::vector<std::string>& paths);

}  // namespace hywave::io
