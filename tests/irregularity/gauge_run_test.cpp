// `railsim run` on a track whose gauge varies (a measured record with a gauge column): the run
// completes; a gauge the profiles cannot take (too wide: the wheel profile does not reach the
// field side; too narrow: the flanges do not fit between the rails), or a gauge component with
// the cone geometry, exits 2 naming the case file and /track/irregularities (DESIGN.md §4),
// nothing written.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <nlohmann/json.hpp>
#include <numbers>
#include <string>

#include "support/run_railsim.h"
#include "support/test_paths.h"

namespace railsim::test {
namespace {

namespace fs = std::filesystem;

// A case on the bundled 3 km track with a measured record of gauge g(s) [m] every 1 m, in a
// new folder; returns the case file's path.
std::string gauge_case(const fs::path& folder, const std::function<double(double)>& gauge) {
  fs::remove_all(folder);
  fs::create_directories(folder);
  std::ofstream csv(folder / "record.csv");
  csv << "s,alignment,level,cross_level,gauge\n";
  for (int s = 0; s <= 3000; ++s) csv << s << ",0,0,0," << gauge(s) << '\n';
  const std::string track = std::string(RAILSIM_SOURCE_DIR) + "/cases/track_3km.json";
  std::ofstream(folder / "case.json")
      << R"({"include": [")" << track
      << R"("], "track": {"irregularities": {"measured": [{"file": "record.csv"}]}}})";
  return (folder / "case.json").string();
}

fs::path temp_folder(const std::string& name) {
  return fs::temp_directory_path() / ("railsim_gauge_" + name + "_" + std::to_string(getpid()));
}

TEST(GaugeRun, AVaryingGaugeRuns) {
  const fs::path folder = temp_folder("run");
  const std::string c = gauge_case(
      folder, [](double s) { return 0.003 * std::sin(2.0 * std::numbers::pi * s / 17.0); });
  const RunResult r = run_railsim("run '" + c + "' --set run.duration=0.5 --out '" +
                                  (folder / "out").string() + "'");
  ASSERT_EQ(r.status, 0) << r.err;
  std::ifstream in(folder / "out" / "summary.json");
  const nlohmann::json summary = nlohmann::json::parse(in);
  EXPECT_TRUE(summary.at("complete").get<bool>());
  fs::remove_all(folder);
}

TEST(GaugeRun, BadGaugeIsExitTwoNamingFileAndField) {
  struct Case {
    const char* name;
    double gauge;       // constant [m]
    std::string extra;  // more arguments
    std::string expected;
  };
  // The record ends in steps to zero, which the realisation's spline overshoots by about 10 %.
  const std::string wheel = std::string(RAILSIM_SOURCE_DIR) + "/cases/profiles/S1002.txt";
  const Case cases[] = {
      {"wide", 0.06, "",
       "where the contact geometry fails: " + wheel + ": the wheel profile covers"},
      {"narrow", -0.1, "",
       "where the contact geometry fails: " + wheel + ": the flanges do not fit"},
      {"cone", 0.002, R"( --set 'contact.geometry={"type": "cone", "conicity": 0.2, "b0": 0.75}')",
       "/contact/geometry is a cone, which has no gauge"},
  };
  for (const Case& k : cases) {
    const fs::path folder = temp_folder(k.name);
    const std::string c = gauge_case(folder, [&](double) { return k.gauge; });
    const RunResult r = run_railsim("run '" + c + "' --set run.duration=0.1" + k.extra +
                                    " --out '" + (folder / "out").string() + "'");
    EXPECT_EQ(r.status, 2) << k.name << "\n" << r.err;
    EXPECT_NE(r.err.find("case.json: /track/irregularities"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(k.expected), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(folder / "out")) << k.name;
    fs::remove_all(folder);
  }
}

}  // namespace
}  // namespace railsim::test
