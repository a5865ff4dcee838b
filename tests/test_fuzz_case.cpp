// The case reader against hostile input: every shipped case, mutated at random (seeded,
// so a failure reproduces) as a user could break it: a number replaced by an extreme or a
// wrong type, a line deleted, doubled or cut, a byte changed, an unknown key. Reading,
// checking and the derived quantities (what `hywave check` does) must either accept the
// case or refuse it with an InputError (exit 2): never crash, hang or throw anything else
// (exit 1, "internal error"). HYWAVE_FUZZ_SEED and HYWAVE_FUZZ_SECONDS (default 20261218,
// 4 s) run it longer or elsewhere by hand.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "app/simulation.hpp"
#include "core/error.hpp"
#include "io/case.hpp"

namespace {

namespace fs = std::filesystem;

std::vector<std::pair<std::string, std::string>> shipped_cases() {
  std::vector<std::pair<std::string, std::string>> v;
  for (const char* dir : {"cases", "cases/paper", "cases/verification"})
    for (const auto& e : fs::directory_iterator(std::string(HYWAVE_SOURCE_DIR) + "/" + dir)) {
      if (e.path().extension() != ".yaml") continue;
      std::ifstream f(e.path());
      std::stringstream ss;
      ss << f.rdbuf();
      v.emplace_back(e.path().filename().string(), ss.str());
    }
  return v;
}

std::vector<std::string> split_lines(const std::string& s) {
  std::vector<std::string> lines;
  std::stringstream ss(s);
  for (std::string l; std::getline(ss, l);) lines.push_back(l);
  return lines;
}

// One random change to the text.
std::string mutate(const std::string& text, std::mt19937_64& rng) {
  static const std::vector<std::string> values = {
      "0", "-1", "1e300", "-1e300", "1e-300", "-1e-300", ".nan", ".inf", "-.inf", "2147483648",
      "-2147483649", "9223372036854775808", "1e9", "abc", "[]", "{}", "~", "\"\"", "[1, 2",
      "{x: 1}", "0x10", "1_000", "true", "\xff\xfe", "../../x", "-0"};
  std::vector<std::string> lines = split_lines(text);
  if (lines.empty()) return text;
  auto pick = [&](std::size_t n) { return std::uniform_int_distribution<std::size_t>(0, n - 1)(rng); };
  const std::size_t i = pick(lines.size());
  std::string& l = lines[i];
  switch (pick(6)) {
    case 0: {  // a number (or any scalar after ': ') replaced
      std::vector<std::size_t> at;
      for (std::size_t k = 0; k + 1 < l.size(); ++k)
        if ((l[k] == ':' || l[k] == ',' || l[k] == '[') && l[k + 1] == ' ') at.push_back(k + 2);
      if (at.empty()) break;
      const std::size_t s = at[pick(at.size())];
      std::size_t e = s;
      while (e < l.size() && l[e] != ',' && l[e] != '}' && l[e] != ']' && l[e] != ' ') ++e;
      l = l.substr(0, s) + values[pick(values.size())] + l.substr(e);
      break;
    }
    case 1:
      lines.erase(lines.begin() + static_cast<long>(i));
      break;
    case 2:
      lines.insert(lines.begin() + static_cast<long>(i), l);
      break;
    case 3:
      l = l.substr(0, pick(l.size() + 1));
      break;
    case 4:
      if (!l.empty()) l[pick(l.size())] = static_cast<char>(pick(256));
      break;
    default:
      lines.insert(lines.begin() + static_cast<long>(i), std::string(2 * pick(3), ' ') + "bogus_key: 1");
  }
  std::string out;
  for (const auto& x : lines) out += x + "\n";
  return out;
}

}  // namespace

TEST(CaseFuzz, MutatedShippedCasesAreAcceptedOrRefusedNeverAnythingElse) {
  const auto cases = shipped_cases();
  ASSERT_GE(cases.size(), 20u);
  const char* seed_env = std::getenv("HYWAVE_FUZZ_SEED");
  const char* seconds_env = std::getenv("HYWAVE_FUZZ_SECONDS");
  const double seconds = seconds_env ? std::atof(seconds_env) : 4.0;
  const long max_inputs = seconds_env ? 1L << 40 : 20000;
  std::mt19937_64 rng(seed_env ? std::strtoull(seed_env, nullptr, 10) : 20261218ull);
  const auto t0 = std::chrono::steady_clock::now();
  long tried = 0, refused = 0;
  // bounded: 4 s of wall time or 20 000 inputs
  while (tried < max_inputs &&
         std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() < seconds) {
    const auto& [name, text] = cases[std::uniform_int_distribution<std::size_t>(0, cases.size() - 1)(rng)];
    std::string t = text;
    const int n = std::uniform_int_distribution<int>(1, 3)(rng);
    for (int k = 0; k < n; ++k) t = mutate(t, rng);
    ++tried;
    try {
      const hywave::io::Case c = hywave::io::read_case_text(t, name);
      (void)hywave::derive(c);
    } catch (const hywave::InputError&) {
      ++refused;
    } catch (const std::exception& e) {
      FAIL() << "input " << tried << " (from " << name << ") threw " << e.what() << "\n--- input:\n" << t;
    }
  }
  RecordProperty("inputs", static_cast<int>(tried));
  std::printf("[ fuzz ] %ld mutated cases, %ld refused with exit 2, %ld accepted\n", tried, refused,
              tried - refused);
  EXPECT_GE(tried, 500);
  EXPECT_GT(refused, 0);
}

namespace {

// A random structures: list (1-3 polygons of 3-7 points on a grid over and around the SPH
// domain, in random order) and chambers: list (0-2, random spans and pto keys)
std::string random_geometry(std::mt19937_64& rng, double x0, double x1) {
  auto uni = [&](double a, double b) { return std::uniform_real_distribution<double>(a, b)(rng); };
  auto pick = [&](int n) { return std::uniform_int_distribution<int>(0, n - 1)(rng); };
  auto grid = [](double v, double step) { return std::round(v / step) * step; };
  std::string s = "structures:\n";
  const int bodies = 1 + pick(3);
  for (int b = 0; b < bodies; ++b) {
    const double cx = uni(x0 - 0.2, x1 + 0.2), cz = uni(-0.5, 0.3), r = uni(0.001, 0.3);
    const int n = 3 + pick(5);
    s += fmt::format("  - {{name: s{}, polygon: [", b);
    for (int k = 0; k < n; ++k) {
      const double a = pick(4) == 0 ? uni(0, 2 * M_PI) : 2 * M_PI * k / n;  // mostly in order
      s += fmt::format("{}[{}, {}]", k ? ", " : "", grid(cx + r * std::cos(a), 0.01), grid(cz + r * std::sin(a), 0.01));
    }
    s += "]}\n";
  }
  const int chambers = pick(3);
  if (chambers > 0) s += "chambers:\n";
  static const std::vector<std::string> ptos = {
      "{type: open}", "{type: constant, pressure: 100}", "{type: linear, coefficient: 3000}",
      "{type: quadratic, opening_ratio: 0.01}", "{type: constant, pressure: 1, coefficient: 2}",
      "{type: linear}", "{type: quadratic, coefficient: 1}"};
  for (int k = 0; k < chambers; ++k) {
    const double a = grid(uni(x0 - 0.3, x1), 0.01), w = grid(uni(-0.1, 1.0), 0.005);
    s += fmt::format("  - {{name: c{}, x_min: {}, x_max: {}, ceiling: {}, pto: {}}}\n", k, a, a + w,
                     grid(uni(-0.1, 0.5), 0.01), ptos[pick(static_cast<int>(ptos.size()))]);
  }
  return s;
}

}  // namespace

TEST(CaseFuzz, RandomStructuresChambersAndSetOverridesAreAcceptedOrRefused) {
  // the chamber flume and the OWC: their structures and chambers replaced at random, and
  // up to two --set overrides of the geometry's keys with hostile values
  struct Base {
    std::string file;
    double x0, x1;
  };
  const std::vector<Base> bases = {{"cases/verification/sph_chamber_constant.yaml", 0.0, 1.5},
                                   {"cases/verification/owc_linear.yaml", 0.0, 6.0}};
  static const std::vector<std::string> keys = {
      "structures.0.polygon.0.0", "structures.0.polygon.1", "structures.1.name", "chambers.0.x_min",
      "chambers.0.x_max",          "chambers.0.pto.type",   "chambers.0.pto.coefficient", "chambers.0.ceiling",
      "sph.dx",                    "time.end",              "gauges.0.x",              "name",
      "structures",                "chambers"};
  static const std::vector<std::string> values = {
      "0", "-1", "1e300", ".nan", "abc", "[]", "{}", "~", "[1, 2]", "[[0, 0], [1, 0], [1, 1]]", "1.01", ".", "linear"};
  // HYWAVE_FUZZ_SEED and HYWAVE_FUZZ_SECONDS (default 20261225, 3 s) as for the test above
  const char* seed_env = std::getenv("HYWAVE_FUZZ_SEED");
  const char* seconds_env = std::getenv("HYWAVE_FUZZ_SECONDS");
  const double seconds = seconds_env ? std::atof(seconds_env) : 3.0;
  const long max_inputs = seconds_env ? 1L << 40 : 20000;
  std::mt19937_64 rng(seed_env ? std::strtoull(seed_env, nullptr, 10) : 20261225ull);
  auto pick = [&](std::size_t n) { return std::uniform_int_distribution<std::size_t>(0, n - 1)(rng); };
  const auto t0 = std::chrono::steady_clock::now();
  long tried = 0, refused = 0;
  while (tried < max_inputs &&
         std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() < seconds) {
    const Base& b = bases[pick(bases.size())];
    std::ifstream f(std::string(HYWAVE_SOURCE_DIR) + "/" + b.file);
    std::stringstream ss;
    ss << f.rdbuf();
    std::string text = ss.str();
    text = text.substr(0, text.find("\nstructures:") + 1) + random_geometry(rng, b.x0, b.x1) +
           text.substr(text.find("\ngauges:") + 1);
    std::vector<hywave::io::Override> sets;
    for (std::size_t k = pick(3); k > 0; --k) sets.push_back({keys[pick(keys.size())], values[pick(values.size())]});
    ++tried;
    try {
      const hywave::io::Case c = hywave::io::read_case_text(text, b.file, sets);
      (void)hywave::derive(c);
    } catch (const hywave::InputError&) {
      ++refused;
    } catch (const std::exception& e) {
      std::string s;
      for (const auto& o : sets) s += " --set " + o.path + "=" + o.value;
      FAIL() << "input " << tried << " threw " << e.what() << "\n" << s << "\n--- input:\n" << text;
    }
  }
  std::printf("[ fuzz ] %ld random geometries, %ld refused with exit 2, %ld accepted\n", tried, refused,
              tried - refused);
  EXPECT_GE(tried, 200);
  EXPECT_GT(refused, 0);
  EXPECT_GT(tried - refused, 0);  // some are valid: the fuzz reaches the checks past the reader's
}
