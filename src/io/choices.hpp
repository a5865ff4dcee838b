#pragma once
// The case file's choices as types (docs/case-format.md): each enum with the words a case
// file spells it with, in the order messages list them. The reader (MapReader::choice)
// turns a word into its value; nothing after the reader compares words.
#include <fmt/format.h>

#include <array>
#include <string>
#include <type_traits>
#include <string_view>
#include <utility>
#include <vector>

namespace hywave::io {

enum class Initial { still, waves, standing_wave, water_column };   // initial.type
enum class Sides { walls, periodic };                               // fnpf.domains[].sides, y_sides
enum class BedForm { points, whalin_shoal, berkhoff_shoal, grid };  // bathymetry.type
enum class SigmaSpacing { uniform, clustered };                     // fnpf.sigma
enum class ZoneType { generate, absorb, coupling };                 // fnpf.relaxation_zones[].kind
enum class SphKernel { gaussian, wendland_c2 };                     // sph.kernel
enum class SphScheme { dual, paper };                               // sph.scheme
enum class SurfaceReading { fraction, volume };                     // sph.surface_reading
enum class GhostInterpolation { shepard, mls };                     // sph.ghost_interpolation
enum class SphViscosity { artificial, riemann };                    // sph.viscosity
enum class WaveMakerType { piston };                                // sph.wave_maker.type
enum class FarField { fnpf, theory, still, current };               // coupling.source
enum class Feedback { eta_phi, eta_w, eta };                        // coupling.feedback
enum class FeedbackOver { region, sph };                            // coupling.feedback_over
enum class OpenFit { quadratic, linear, shepard };                  // coupling.open_fit
enum class OpenInflow { rows, segments };                           // coupling.open_inflow
enum class ChamberPto { constant, linear, quadratic, open };        // chambers[].pto.type
enum class FieldsFormat { compressed, binary, ascii };              // output.fields_format
enum class FieldsPrecision { single, double_ };                     // output.fields_precision
enum class BodyMotion { free, heave, surge, pitch, hinge, prescribed };  // bodies[].motion

template <class E>
struct ChoiceWords;  // static constexpr std::array<std::pair<std::string_view, E>, N> words

#define HYWAVE_CHOICE_WORDS(E, N, ...)                                     \
  template <>                                                              \
  struct ChoiceWords<E> {                                                  \
    static constexpr std::array<std::pair<std::string_view, E>, N> words{ \
        {__VA_ARGS__}};                                                    \
  }

HYWAVE_CHOICE_WORDS(Initial, 4, {"still", Initial::still}, {"waves", Initial::waves},
                    {"standing_wave", Initial::standing_wave}, {"water_column", Initial::water_column});
HYWAVE_CHOICE_WORDS(Sides, 2, {"walls", Sides::walls}, {"periodic", Sides::periodic});
HYWAVE_CHOICE_WORDS(BedForm, 4, {"points", BedForm::points}, {"whalin_shoal", BedForm::whalin_shoal},
                    {"berkhoff_shoal", BedForm::berkhoff_shoal}, {"grid", BedForm::grid});
HYWAVE_CHOICE_WORDS(SigmaSpacing, 2, {"uniform", SigmaSpacing::uniform},
                    {"clustered", SigmaSpacing::clustered});
HYWAVE_CHOICE_WORDS(ZoneType, 3, {"generate", ZoneType::generate}, {"absorb", ZoneType::absorb},
                    {"coupling", ZoneType::coupling});
HYWAVE_CHOICE_WORDS(SphKernel, 2, {"gaussian", SphKernel::gaussian},
                    {"wendland_c2", SphKernel::wendland_c2});
HYWAVE_CHOICE_WORDS(SphScheme, 2, {"dual", SphScheme::dual}, {"paper", SphScheme::paper});
HYWAVE_CHOICE_WORDS(SurfaceReading, 2, {"fraction", SurfaceReading::fraction},
                    {"volume", SurfaceReading::volume});
HYWAVE_CHOICE_WORDS(GhostInterpolation, 2, {"shepard", GhostInterpolation::shepard},
                    {"mls", GhostInterpolation::mls});
HYWAVE_CHOICE_WORDS(SphViscosity, 2, {"artificial", SphViscosity::artificial},
                    {"riemann", SphViscosity::riemann});
HYWAVE_CHOICE_WORDS(WaveMakerType, 1, {"piston", WaveMakerType::piston});
HYWAVE_CHOICE_WORDS(FarField, 4, {"fnpf", FarField::fnpf}, {"theory", FarField::theory},
                    {"still", FarField::still}, {"current", FarField::current});
HYWAVE_CHOICE_WORDS(Feedback, 3, {"eta_phi", Feedback::eta_phi}, {"eta_w", Feedback::eta_w},
                    {"eta", Feedback::eta});
HYWAVE_CHOICE_WORDS(FeedbackOver, 2, {"region", FeedbackOver::region}, {"sph", FeedbackOver::sph});
HYWAVE_CHOICE_WORDS(OpenFit, 3, {"quadratic", OpenFit::quadratic}, {"linear", OpenFit::linear},
                    {"shepard", OpenFit::shepard});
HYWAVE_CHOICE_WORDS(OpenInflow, 2, {"rows", OpenInflow::rows}, {"segments", OpenInflow::segments});
HYWAVE_CHOICE_WORDS(ChamberPto, 4, {"constant", ChamberPto::constant}, {"linear", ChamberPto::linear},
                    {"quadratic", ChamberPto::quadratic}, {"open", ChamberPto::open});
HYWAVE_CHOICE_WORDS(FieldsFormat, 3, {"compressed", FieldsFormat::compressed},
                    {"binary", FieldsFormat::binary}, {"ascii", FieldsFormat::ascii});
HYWAVE_CHOICE_WORDS(FieldsPrecision, 2, {"single", FieldsPrecision::single},
                    {"double", FieldsPrecision::double_});
HYWAVE_CHOICE_WORDS(BodyMotion, 6, {"free", BodyMotion::free}, {"heave", BodyMotion::heave},
                    {"surge", BodyMotion::surge}, {"pitch", BodyMotion::pitch},
                    {"hinge", BodyMotion::hinge}, {"prescribed", BodyMotion::prescribed});

#undef HYWAVE_CHOICE_WORDS

// The kernel's support radius in h (sph/kernel.hpp: 3h Gaussian, 2h Wendland C2).
inline double support_over_h(SphKernel k) { return k == SphKernel::wendland_c2 ? 2.0 : 3.0; }

// The word a case file spells a choice with.
template <class E>
std::string_view word_of(E e) {
  for (const auto& [w, v] : ChoiceWords<E>::words)
    if (v == e) return w;
  return "?";
}

// Every word of a choice, in order.
template <class E>
std::vector<std::string> words_of() {
  std::vector<std::string> out;
  for (const auto& [w, v] : ChoiceWords<E>::words) out.emplace_back(w);
  return out;
}

// The value of a word (false: not one of the choice's words).
template <class E>
bool value_of(std::string_view word, E& out) {
  for (const auto& [w, v] : ChoiceWords<E>::words)
    if (w == word) {
      out = v;
      return true;
    }
  return false;
}

}  // namespace hywave::io

// A choice formats as its word: fmt::format("{}", Initial::waves) is "waves".
template <class E>
struct fmt::formatter<E, char, std::void_t<decltype(hywave::io::ChoiceWords<E>::words)>>
    : fmt::formatter<std::string_view> {
  template <class Context>
  auto format(E e, Context& ctx) const {
    return fmt::formatter<std::string_view>::format(hywave::io::word_of(e), ctx);
  }
};
