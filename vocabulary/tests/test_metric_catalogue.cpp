// The metric names gates may use are documented, each one, in docs/metrics.md.
#include "shadowbench/vocabulary/metric_catalogue.h"
#include "shadowbench/vocabulary/names.h"

#include <gtest/gtest.h>

#include <fstream>
#include <set>
#include <sstream>

namespace sb {
namespace {

std::string readDoc() {
  std::ifstream in(std::string(SHADOWBENCH_SOURCE_DIR) + "/docs/metrics.md");
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

TEST(MetricCatalogue, EveryMetricAndPassIsDocumented) {
  std::string doc = readDoc();
  ASSERT_FALSE(doc.empty());
  for (const MetricInfo& m : metricCatalogue()) {
    std::string row = "| `";
    row.append(m.name).append("` |");
    EXPECT_NE(doc.find(row), std::string::npos) << m.name << " is not in docs/metrics.md";
  }
  for (std::string_view pass : passNames()) {
    std::string quoted = "`";
    quoted.append(pass).append("`");
    EXPECT_NE(doc.find(quoted), std::string::npos) << pass;
  }
}

TEST(MetricCatalogue, NamesAreUniqueAndFound) {
  std::set<std::string_view> seen;
  for (const MetricInfo& m : metricCatalogue()) {
    EXPECT_TRUE(seen.insert(m.name).second) << m.name;
    EXPECT_EQ(findMetric(m.name), &m);
  }
  EXPECT_EQ(findMetric("ssim"), nullptr);
  ASSERT_NE(findMetric("pass_ms"), nullptr);
  EXPECT_TRUE(findMetric("pass_ms")->needsPass);
}

}  // namespace
}  // namespace sb
