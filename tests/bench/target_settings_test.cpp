// `railsim bench --suite target --set …`: the settings are checked before anything runs.
// How it can fail: a bad setting handed to the child runs (exit 1 after minutes, from inside the
// suite), --set accepted for a suite that ignores it, an --out folder made before the refusal.
#include <gtest/gtest.h>

#include <filesystem>

#include "support/run_railsim.h"

namespace railsim {
namespace {

namespace fs = std::filesystem;

TEST(BenchTargetSettings, BadInputIsRefusedBeforeAnyRun) {
  const fs::path out = fs::temp_directory_path() / "railsim_bench_settings_out";
  fs::remove_all(out);
  const auto wrong_suite = test::run_railsim("bench --suite speed --set integrator.rtol=1e-5");
  EXPECT_EQ(wrong_suite.status, 2);
  EXPECT_NE(wrong_suite.err.find("--set: applies to --suite target only"), std::string::npos)
      << wrong_suite.err;
  const auto out_of_range = test::run_railsim(
      "bench --suite target --set contact.jump_smoothing=0.005 --out '" + out.string() + "'");
  EXPECT_EQ(out_of_range.status, 2);
  EXPECT_NE(out_of_range.err.find("/contact/jump_smoothing"), std::string::npos)
      << out_of_range.err;
  EXPECT_FALSE(fs::exists(out));
}

}  // namespace
}  // namespace railsim
