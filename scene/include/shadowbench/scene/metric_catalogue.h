#pragma once
// The closed set of metric names a gate may name. docs/metrics.md documents each one; a test keeps
// the two in step.
#include <string_view>
#include <vector>

namespace sb {

enum class MetricKind : uint8_t {
  Image,     // renderer buffer against the reference, per region
  Temporal,  // over the timed frames of one buffer
  Cost,      // per pass (needs `pass`) or per frame
  Other,     // determinism and counters
};

struct MetricInfo {
  std::string_view name;
  MetricKind kind;
  bool needsPass;
  bool higherIsBetter;
  std::string_view summary;
  bool perRegion = true;  // false: measured over the whole image only (region "all")
};

const std::vector<MetricInfo>& metricCatalogue();
const MetricInfo* findMetric(std::string_view name);

}  // namespace sb

namespace sb {
// The renderer's pass names, as cost gates and debug delays name them.
const std::vector<std::string_view>& passNames();
}  // namespace sb
