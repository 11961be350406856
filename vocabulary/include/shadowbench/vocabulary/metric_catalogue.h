#pragma once
// The closed set of metric names: what a gate may name, what measure() produces, how each is pooled
// over frames. docs/metrics.md documents each one; tests hold the catalogue to the docs and to
// measure() in both directions.
#include <cstdint>
#include <string_view>
#include <vector>

namespace sb {

enum class MetricKind : uint8_t {
  Image,     // renderer buffer against the reference, per buffer, region and light
  Temporal,  // over the timed frames of one buffer
  Cost,      // per pass (needs `pass`) or per frame
  Other,     // determinism and counters
  Info,      // facts about the comparison, in report.json and curves; no gate reads them
};

// How a metric's value comes from the frames of a scenario.
enum class Aggregation : uint8_t {
  MeanOverFrames,    // one value per frame with a reference, averaged
  MaxOverFrames,     // one value per frame with a reference, the largest (a maximum by definition)
  OverTimedFrames,   // one value from the sequence of timed frames as a whole
  MedianOverFrames,  // one value per timed frame, the median (costs: robust to a stalled frame)
  LastFrame,         // read from the last timed frame (counters that do not change between frames)
  RepeatedFrame,     // frame 0 against its second render
  Setting,           // a property of the comparison, not of the images
};

struct MetricInfo {
  std::string_view name;
  MetricKind kind;
  Aggregation aggregation;
  bool needsPass;
  bool higherIsBetter;
  std::string_view summary;
  bool perRegion = true;  // false: measured over the whole image only (region "all")
};

const std::vector<MetricInfo>& metricCatalogue();
const MetricInfo* findMetric(std::string_view name);
std::string_view toString(Aggregation a);

}  // namespace sb
