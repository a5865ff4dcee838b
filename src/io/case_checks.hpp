#pragma once
// Cross-section checks of a case that reads well key by key: domains inside the
// tank, zones inside a domain and apart, stencil sizes, gauges inside a model, the
// sections that need each other, and whether the wave theory can be built. Each
// problem is a located diagnostic in `reader`. Checks that depend on a section with
// a problem already reported are skipped, so that one mistake gives one message.
#include "io/case.hpp"
#include "io/yaml_reader.hpp"

namespace hywave::io {

void check_case(Reader& reader, const Case& c);

// The depth the incident wave is generated in: at the first FNPF generate zone, the
// first coupling region when the SPH source is the theory, or the SPH wave maker;
// else water_depth.
double generation_depth(const Case& c);

}  // namespace hywave::io
