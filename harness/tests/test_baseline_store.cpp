#include "shadowbench/harness/baseline_store.h"
#include "shadowbench/vocabulary/diagnostics.h"

#include <gtest/gtest.h>

#include <fstream>
#include <unistd.h>

namespace sb {
namespace {

namespace fs = std::filesystem;

fs::path tempDir(const char* name) {
  fs::path d = fs::temp_directory_path() / (std::string(name) + "-" + std::to_string(::getpid()));
  fs::remove_all(d);
  return d;
}

StoredBaseline sample() {
  StoredBaseline b;
  b.data.metrics["rmse/visibility/all/light0"] = MetricValue::of(0.02);
  b.data.metrics["psnr/visibility/lit/light0"] = MetricValue::none("x");
  b.data.metricSpread["rmse/visibility/all/light0"] = 0.001;
  b.data.passes["shadows"] = {1.5, {1.4, 1.5, 1.6}};
  b.blessed = {"ana", "new scenario", "abc123", "2026-12-13T17:00:00Z", "run-1"};
  return b;
}

TEST(BaselineStore, RoundTripsEverythingAGateReads) {
  fs::path dir = tempDir("sb-baselines");
  EXPECT_FALSE(loadBaseline(dir, "smoke", "a"));
  saveBaseline(dir, "smoke", "a", sample());
  EXPECT_TRUE(fs::exists(dir / "smoke" / "a.json"));
  auto b = loadBaseline(dir, "smoke", "a");
  ASSERT_TRUE(b);
  EXPECT_EQ(*b->data.metrics.at("rmse/visibility/all/light0").value, 0.02);
  EXPECT_FALSE(b->data.metrics.at("psnr/visibility/lit/light0").value);
  EXPECT_EQ(b->data.metricSpread.at("rmse/visibility/all/light0"), 0.001);
  EXPECT_EQ(b->data.passes.at("shadows").samplesMs, (std::vector<double>{1.4, 1.5, 1.6}));
  EXPECT_EQ(b->blessed, sample().blessed);
  fs::remove_all(dir);
}

TEST(BaselineStore, CorruptFileIsAnInputErrorNamingTheField) {
  fs::path dir = tempDir("sb-baselines-bad");
  saveBaseline(dir, "smoke", "a", sample());
  auto j = baselineJson("smoke", "a", sample());
  j["passes"]["shadows"]["median_ms"] = "slow";
  std::ofstream(dir / "smoke" / "a.json") << j.dump();
  try {
    loadBaseline(dir, "smoke", "a");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.diagnostics().items()[0].path, "passes.shadows.median_ms");
  }
  std::ofstream(dir / "smoke" / "a.json") << "{\"schema_version\": 1,";
  EXPECT_THROW(loadBaseline(dir, "smoke", "a"), InputError);
  fs::remove_all(dir);
}

TEST(BaselineStore, DefaultFolderIsBesideTheSuite) {
  EXPECT_EQ(defaultBaselineDir("suites/smoke.json"), fs::path("suites/baselines"));
  EXPECT_EQ(defaultBaselineDir("smoke.json"), fs::path("./baselines"));
}

}  // namespace
}  // namespace sb
