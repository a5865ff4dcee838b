#include "fnpf/relaxation.hpp"

#include <algorithm>
#include <cmath>

namespace hywave::fnpf {

const char* to_string(ZoneKind k) {
  switch (k) {
    case ZoneKind::generate: return "generate";
    case ZoneKind::absorb: return "absorb";
    case ZoneKind::coupling: return "coupling";
  }
  return "?";
}

double relaxation_weight(double chi, double beta) {
  chi = std::clamp(chi, 0.0, 1.0);
  return 1.0 - (std::exp(std::pow(chi, beta)) - 1.0) / (std::exp(1.0) - 1.0);
}

}  // namespace hywave::fnpf
