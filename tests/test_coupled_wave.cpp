// The paper's core claim, in make test: a wave made in the FNPF crosses the coupling
// region into the SPH and reaches a gauge past it as the FNPF alone carries it there
// (cases/verification/coupled_wave_short.yaml and its FNPF-only twin; docs/validation.md).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "cli_run.hpp"

namespace {

// column `name` of a gauges.csv, with its times
void read_gauge(const std::string& file, const std::string& name, std::vector<double>& t,
                std::vector<double>& eta) {
  std::ifstream f(file);
  std::string line;
  std::getline(f, line);
  std::vector<std::string> head;
  std::stringstream hs(line);
  for (std::string c; std::getline(hs, c, ',');) head.push_back(c);
  const auto col = std::find(head.begin(), head.end(), name) - head.begin();
  ASSERT_LT(col, static_cast<long>(head.size())) << name << " not in " << file;
  while (std::getline(f, line)) {
    std::stringstream ls(line);
    std::vector<double> v;
    for (std::string c; std::getline(ls, c, ',');) v.push_back(std::stod(c));
    t.push_back(v[0]);
    eta.push_back(v[col]);
  }
}

}  // namespace

TEST(Coupled, WaveCrossesTheCouplingRegionAsInTheFnpf) {
  using hywave_test::run;
  using hywave_test::src;
  const std::string coupled = "/tmp/hywave_coupled_wave", fnpf = "/tmp/hywave_coupled_wave_fnpf";
  std::filesystem::remove_all(coupled);
  std::filesystem::remove_all(fnpf);
  auto r = run("run --quiet " + src("cases/verification/coupled_wave_short.yaml") + " --out " + coupled);
  ASSERT_EQ(r.code, 0) << r.output;
  r = run("run --quiet " + src("cases/verification/coupled_wave_short_fnpf.yaml") + " --out " + fnpf);
  ASSERT_EQ(r.code, 0) << r.output;
  const double H = 0.04;
  // g5: 0.5 m past L_b = 4.5 m, in the SPH; g2.5: in the FNPF, before L_a = 3 m
  for (const auto& [gauge, rms_bound] : {std::pair<std::string, double>{"g5", 0.05}, {"g2.5", 0.02}}) {
    std::vector<double> tc, ec, tf, ef;
    read_gauge(coupled + "/gauges.csv", gauge, tc, ec);
    read_gauge(fnpf + "/gauges.csv", gauge, tf, ef);
    ASSERT_EQ(tc.size(), tf.size());
    // 4.5-7 s: two waves after the ramped front has passed g5
    double lo_c = 1e9, hi_c = -1e9, lo_f = 1e9, hi_f = -1e9, se = 0.0;
    int n = 0;
    for (std::size_t k = 0; k < tc.size(); ++k) {
      if (tc[k] < 4.5 - 1e-9) continue;
      ASSERT_NEAR(tc[k], tf[k], 1e-9);
      lo_c = std::min(lo_c, ec[k]), hi_c = std::max(hi_c, ec[k]);
      lo_f = std::min(lo_f, ef[k]), hi_f = std::max(hi_f, ef[k]);
      se += (ec[k] - ef[k]) * (ec[k] - ef[k]);
      ++n;
    }
    ASSERT_GT(n, 200);
    const double Hc = hi_c - lo_c, Hf = hi_f - lo_f, rms = std::sqrt(se / n);
    RecordProperty(gauge + "_height_ratio", std::to_string(Hc / Hf));
    RecordProperty(gauge + "_rms_over_H", std::to_string(rms / H));
    EXPECT_GT(Hf, 0.75 * H) << gauge << ": the wave has not arrived";
    EXPECT_NEAR(Hc / Hf, 1.0, 0.02) << gauge << ": coupled " << Hc << " m, FNPF-only " << Hf << " m";
    EXPECT_LT(rms / H, rms_bound) << gauge << ": RMS difference " << rms << " m";
  }
}
