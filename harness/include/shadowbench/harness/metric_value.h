#pragma once
// A metric's value: a finite number, or null with the reason it could not be computed (a region too
// small, PSNR of identical images). Never NaN or infinity, so reports and gates stay well defined.
#include <cmath>
#include <map>
#include <optional>
#include <string>

namespace sb {

struct MetricValue {
  std::optional<double> value;
  std::string note;  // why value is empty; beside a value, what it stands for (counter_mismatch names its identity)

  static MetricValue of(double v) {
    if (!std::isfinite(v)) return none("not a finite number");
    return {v, {}};
  }
  static MetricValue none(std::string why) { return {std::nullopt, std::move(why)}; }
  bool operator==(const MetricValue&) const = default;
};

using MetricMap = std::map<std::string, MetricValue>;

}  // namespace sb
