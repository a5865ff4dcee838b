#pragma once
// Where a coupled case lies against the coupling-region study (docs/coupling_guide.md,
// tools/coupling_study.py): a warning for each setting outside the range the study
// measured, naming the setting, what was measured at the nearest point of that range, and
// the guide's recommendation. Advice only: `check` and `run` print it and go on.
#include <string>
#include <vector>

#include "io/case.hpp"

namespace hywave {

struct Advice {
  std::string key;      // the case key, e.g. "coupling.regions[0]"
  std::string message;  // the setting, the measurement, the recommendation
};

// Regular waves and an SPH with coupling regions: the region's length in wavelengths at
// its depth, coupling.beta, kh and H/L at the region, and H/dx, each against the study's
// range. Anything else: none.
std::vector<Advice> coupling_advice(const io::Case& c);

}  // namespace hywave
