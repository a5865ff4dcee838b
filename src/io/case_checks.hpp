#pragma once
// Cross-section checks of a case that reads well key by key: domains inside the
// tank, zones inside a domain and apart, stencil sizes, gauges inside a model, the
// sections that need each other, and whether the wave theory can be built. Each
// problem is a located diagnostic in `reader`. Checks that depend on a section with
// a problem already reported are skipped, so that one mistake gives one message.
#include <memory>
#include <string>

#include "io/case.hpp"
#include "io/yaml_reader.hpp"
#include "waves/wave_theory.hpp"

namespace hywave::io {

void check_case(Reader& reader, const Case& c);

// The depth the incident wave is generated in: at the first FNPF generate zone, the
// first coupling region when the SPH source is the theory, or the SPH wave maker;
// else water_depth.
double generation_depth(const Case& c);

// The case key of a wave-theory parameter as waves::make_wave_theory names it (WaveParams'
// fields, "depth", "g"): waves.height, waves.f_min, water_depth, gravity, ...
std::string wave_key(const std::string& parameter);
// The theory of the case's waves (c.waves) at `depth`; its ParameterError comes back as
// the InputError of those keys.
std::unique_ptr<waves::WaveTheory> make_wave_theory(const Case& c, double depth);

}  // namespace hywave::io
