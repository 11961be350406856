// LDR-FLIP: the error map from the stages (flip_color.cpp, flip_filters.cpp) in the reference
// implementation's order (NVlabs/flip cpp/FLIP.h, LDR_FLIP, computeColorDifference,
// computeFeatureDifferenceAndFinalError), and pooling as the FLIP tool reports it (tool/pooling.h).
#include "shadowbench/harness/flip.h"

#include <glm/common.hpp>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_invoke.h>

namespace sb {

namespace {

void checkImage(const RgbImage& image, const char* which) {
  if (image.rgb.size() != image.pixelCount() * 3)
    throw std::invalid_argument(std::string("FLIP: the ") + which + " image's buffer does not match its dimensions");
}

// Pixels on every core: each pixel's value is computed alone, so the map is the same on any thread.
template <class F>
void forEachPixel(size_t n, F&& f) {
  tbb::parallel_for(tbb::blocked_range<size_t>(0, n, 4096), [&](const tbb::blocked_range<size_t>& r) {
    for (size_t i = r.begin(); i < r.end(); ++i) f(i);
  });
}

// sRGB in -> linear RGB, clamped to [0, 1] as the reference clamps its LDR input -> XYZ -> YCxCz.
std::vector<glm::vec3> toYcxcz(const RgbImage& image) {
  std::vector<glm::vec3> out(image.pixelCount());
  forEachPixel(out.size(), [&](size_t i) {
    glm::vec3 encoded(image.rgb[3 * i], image.rgb[3 * i + 1], image.rgb[3 * i + 2]);
    glm::vec3 linear = glm::clamp(flip::srgbToLinear(encoded), 0.0f, 1.0f);
    out[i] = flip::xyzToYcxcz(flip::linearRgbToXyz(linear));
  });
  return out;
}

std::vector<float> luminance(const std::vector<glm::vec3>& ycxcz) {
  std::vector<float> out(ycxcz.size());
  std::transform(ycxcz.begin(), ycxcz.end(), out.begin(), [](glm::vec3 c) { return flip::normalisedLuminance(c); });
  return out;
}

}  // namespace

RgbImage greyFromLinear(const std::vector<float>& linear, uint32_t width, uint32_t height) {
  RgbImage image{width, height, {}};
  if (linear.size() != image.pixelCount()) throw std::invalid_argument("FLIP: buffer does not match its dimensions");
  image.rgb.resize(linear.size() * 3);
  for (size_t i = 0; i < linear.size(); ++i) {
    const float v = flip::linearToSrgb(linear[i]);
    image.rgb[3 * i] = image.rgb[3 * i + 1] = image.rgb[3 * i + 2] = v;
  }
  return image;
}

std::vector<float> flipErrorMap(const RgbImage& reference, const RgbImage& test, const FlipOptions& o) {
  checkImage(reference, "reference");
  checkImage(test, "test");
  if (reference.width != test.width || reference.height != test.height)
    throw std::invalid_argument("FLIP: the reference is " + std::to_string(reference.width) + "x" +
                                std::to_string(reference.height) + ", the test " + std::to_string(test.width) + "x" +
                                std::to_string(test.height));
  const uint32_t w = reference.width, h = reference.height;
  const float ppd = static_cast<float>(o.pixelsPerDegree);
  const flip::SpatialFilters spatial = flip::spatialFilters(ppd);
  const flip::FeatureFilters features = flip::featureFilters(ppd);
  if (reference.pixelCount() == 0) return {};

  std::vector<glm::vec3> refYcxcz, testYcxcz;
  tbb::parallel_invoke([&] { refYcxcz = toYcxcz(reference); }, [&] { testYcxcz = toYcxcz(test); });

  // The colour pipeline (filtered colours) and the feature pipeline (on the unfiltered luminance),
  // each for both images: four independent computations, run side by side.
  std::vector<glm::vec3> refFiltered, testFiltered;
  flip::FeatureMaps refFeatures, testFeatures;
  tbb::parallel_invoke([&] { refFiltered = flip::filterYcxcz(refYcxcz, w, h, spatial); },
                       [&] { testFiltered = flip::filterYcxcz(testYcxcz, w, h, spatial); },
                       [&] { refFeatures = flip::detectFeatures(luminance(refYcxcz), w, h, features); },
                       [&] { testFeatures = flip::detectFeatures(luminance(testYcxcz), w, h, features); });
  const float cmax = flip::maxColorError();

  std::vector<float> error(reference.pixelCount());
  forEachPixel(error.size(), [&](size_t i) {
    const float color = flip::colorError(refFiltered[i], testFiltered[i], cmax);
    const float feature = flip::featureDifference(refFeatures.edge[i], testFeatures.edge[i], refFeatures.point[i],
                                                  testFeatures.point[i]);
    error[i] = flip::combine(color, feature);
  });
  return error;
}

double flip::weightedPercentile(const std::vector<float>& sorted, double total, double fraction) {
  const double threshold = fraction * total;
  double running = 0.0;
  for (float v : sorted) {
    running += v;
    if (running > threshold) return v;
  }
  return 0.0;  // only when every value is zero (or the list is empty)
}

FlipPool poolFlip(const std::vector<float>& errorMap, const std::vector<uint8_t>& inside) {
  if (!inside.empty() && inside.size() != errorMap.size())
    throw std::invalid_argument("FLIP: the mask and the error map differ in size");
  std::vector<float> values;
  values.reserve(errorMap.size());
  for (size_t i = 0; i < errorMap.size(); ++i)
    if (inside.empty() || inside[i]) values.push_back(errorMap[i]);
  FlipPool p;
  p.count = values.size();
  if (values.empty()) return p;
  std::sort(values.begin(), values.end());
  double sum = 0.0;
  for (float v : values) sum += v;
  p.mean = sum / static_cast<double>(values.size());
  p.median = flip::weightedPercentile(values, sum, 0.5);
  p.q1 = flip::weightedPercentile(values, sum, 0.25);
  p.q3 = flip::weightedPercentile(values, sum, 0.75);
  p.max = values.back();
  return p;
}

namespace {

MetricMap pooledMetrics(const std::vector<float>& errorMap, const std::vector<uint8_t>& inside, size_t count,
                        const FlipOptions& o) {
  MetricMap m;
  m["flip_ppd"] = MetricValue::of(o.pixelsPerDegree);
  const char* names[] = {"flip_mean", "flip_median", "flip_q1", "flip_q3", "flip_max"};
  if (count < kMinRegionPixels) {
    std::string why = "region has " + std::to_string(count) + " pixels, fewer than " + std::to_string(kMinRegionPixels);
    for (const char* n : names) m[n] = MetricValue::none(why);
    return m;
  }
  const FlipPool p = poolFlip(errorMap, inside);
  m["flip_mean"] = MetricValue::of(p.mean);
  m["flip_median"] = MetricValue::of(p.median);
  m["flip_q1"] = MetricValue::of(p.q1);
  m["flip_q3"] = MetricValue::of(p.q3);
  m["flip_max"] = MetricValue::of(p.max);
  return m;
}

}  // namespace

MetricMap flipMetrics(const std::vector<float>& errorMap, const RegionMask& mask, const FlipOptions& o) {
  if (mask.inside.size() != errorMap.size()) throw std::invalid_argument("FLIP: the mask and the error map differ in size");
  // Counted from the mask itself, so a hand-made mask without `count` is judged by what it holds.
  const size_t count = static_cast<size_t>(std::count_if(mask.inside.begin(), mask.inside.end(), [](uint8_t v) { return v != 0; }));
  return pooledMetrics(errorMap, mask.inside, count, o);
}

MetricMap flipMetrics(const std::vector<float>& errorMap, const FlipOptions& o) {
  return pooledMetrics(errorMap, {}, errorMap.size(), o);
}

}  // namespace sb
