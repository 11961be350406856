// LDR-FLIP: the error map from the stages (flip_color.cpp, flip_filters.cpp) in the reference
// implementation's order (NVlabs/flip cpp/FLIP.h, LDR_FLIP, computeColorDifference,
// computeFeatureDifferenceAndFinalError), and pooling as the FLIP tool reports it (tool/pooling.h).
#include "shadowbench/harness/flip.h"

#include <glm/common.hpp>

#include <algorithm>
#include <array>
#include <bit>
#include <cstring>
#include <cmath>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <string>
#include <utility>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_invoke.h>

namespace sb {

namespace {

void checkImage(const RgbImage& image, const char* which) {
  if (image.rgb.size() != image.pixelCount() * 3)
    throw std::invalid_argument(std::string("FLIP: the ") + which + " image's buffer does not match its dimensions");
}

// Pixels on every core, each computed alone, so the map is the same on any thread. `f` is a pure
// function of a pixel's N input floats, so where a pixel's inputs have the bits of the previous
// pixel's in its range, the previous result is the result (a flat lit, umbra or background area of a
// shadow image, where every filter window holds one value, filters to the same bits pixel after
// pixel). A range starts with no previous pixel, so any split gives the same map. write(i, result).
template <size_t N, class Inputs, class F, class Write>
void forEachPixelReusing(size_t n, Inputs&& inputs, F&& f, Write&& write) {
  tbb::parallel_for(tbb::blocked_range<size_t>(0, n, 4096), [&](const tbb::blocked_range<size_t>& r) {
    std::array<float, N> last{};
    decltype(f(last)) result{};
    bool have = false;
    for (size_t i = r.begin(); i < r.end(); ++i) {
      const std::array<float, N> in = inputs(i);
      if (!have || std::memcmp(in.data(), last.data(), sizeof(in)) != 0) {
        result = f(in);
        last = in;
        have = true;
      }
      write(i, result);
    }
  });
}

// One image's planes through the pipeline: eight of the image's size.
struct ImageWork {
  flip::ColourPlanes colour;
  flip::FeaturePlanes features;
};

// The planes of one call, kept for the next: at 1920x1080 each plane is 8 MB, and fresh ones cost a
// page fault per 4 KB and a zero fill. A pool, not thread-local storage: a thread waiting inside one
// call's parallel loop may run another call's task, which must not share its planes.
struct Work {
  ImageWork reference, test;
};

class WorkPool {
 public:
  std::unique_ptr<Work> take() {
    std::lock_guard<std::mutex> lock(mMutex);
    if (mFree.empty()) return std::make_unique<Work>();
    std::unique_ptr<Work> w = std::move(mFree.back());
    mFree.pop_back();
    return w;
  }
  void give(std::unique_ptr<Work> w) {
    std::lock_guard<std::mutex> lock(mMutex);
    mFree.push_back(std::move(w));
  }
  size_t bytes() {
    std::lock_guard<std::mutex> lock(mMutex);
    size_t total = 0;
    for (const auto& w : mFree)
      for (const ImageWork* i : {&w->reference, &w->test})
        for (const std::vector<float>* p : {&i->colour.y, &i->colour.cx, &i->colour.cz, &i->colour.cz1, &i->colour.scratch,
                                            &i->features.luminance, &i->features.edge, &i->features.point, &i->features.scratch})
          total += p->capacity() * sizeof(float);
    return total;
  }

 private:
  std::mutex mMutex;
  std::vector<std::unique_ptr<Work>> mFree;
};

WorkPool& workPool() {
  static WorkPool pool;
  return pool;
}

// sRGB in -> linear RGB, clamped to [0, 1] as the reference clamps its LDR input -> XYZ -> YCxCz, as
// planes, and the normalised luminance of the feature pipeline.
void toPlanes(const RgbImage& image, ImageWork& w) {
  const size_t n = image.pixelCount();
  for (std::vector<float>* p : {&w.colour.y, &w.colour.cx, &w.colour.cz, &w.features.luminance}) p->resize(n);
  forEachPixelReusing<3>(
      n, [&](size_t i) { return std::array<float, 3>{image.rgb[3 * i], image.rgb[3 * i + 1], image.rgb[3 * i + 2]}; },
      [](const std::array<float, 3>& encoded) {
        // Grey (the harness's visibility images): one transfer-function pow for the three channels.
        // The same bits in give the same bits out, so this is the three-channel result exactly.
        const uint32_t r = std::bit_cast<uint32_t>(encoded[0]);
        const glm::vec3 linear = r == std::bit_cast<uint32_t>(encoded[1]) && r == std::bit_cast<uint32_t>(encoded[2])
                                     ? glm::vec3(glm::clamp(flip::srgbToLinear(encoded[0]), 0.0f, 1.0f))
                                     : glm::clamp(flip::srgbToLinear(glm::vec3(encoded[0], encoded[1], encoded[2])), 0.0f, 1.0f);
        return flip::xyzToYcxcz(flip::linearRgbToXyz(linear));
      },
      [&](size_t i, glm::vec3 c) {
        w.colour.y[i] = c.x;
        w.colour.cx[i] = c.y;
        w.colour.cz[i] = c.z;
        w.features.luminance[i] = flip::normalisedLuminance(c);
      });
}

// The colour pipeline (filtered colours), then the feature pipeline (on the unfiltered luminance), of
// one image. One after the other, so that they share a scratch plane: the two images run side by
// side and every convolution spreads its rows over the cores, which keeps two cores busy already.
void runImage(const RgbImage& image, ImageWork& w, uint32_t width, uint32_t height, const flip::SpatialFilters& spatial,
              const flip::FeatureFilters& features) {
  toPlanes(image, w);
  flip::filterPlanes(w.colour, width, height, spatial);
  w.features.scratch.swap(w.colour.scratch);
  flip::detectFeatures(w.features, width, height, features);
  w.features.scratch.swap(w.colour.scratch);
}

}  // namespace

size_t flipRetainedBytes() { return workPool().bytes(); }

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

namespace {

// One call's planes from the pool, given back when the call ends, by an exception too.
struct PooledWork {
  std::unique_ptr<Work> work = workPool().take();
  ~PooledWork() { workPool().give(std::move(work)); }
};

void checkSameSize(const RgbImage& reference, const RgbImage& test) {
  if (reference.width != test.width || reference.height != test.height)
    throw std::invalid_argument("FLIP: the reference is " + std::to_string(reference.width) + "x" +
                                std::to_string(reference.height) + ", the test " + std::to_string(test.width) + "x" +
                                std::to_string(test.height));
}

// The per-pixel combination of the two images' planes, with equal neighbours computed once.
std::vector<float> combinePlanes(const ImageWork& ref, const ImageWork& tst, size_t pixels) {
  const float cmax = flip::maxColorError();
  std::vector<float> error(pixels);
  forEachPixelReusing<10>(
      error.size(),
      [&](size_t i) {
        const glm::vec3 a = ref.colour.filtered(i), b = tst.colour.filtered(i);
        return std::array<float, 10>{a.x, a.y, a.z, b.x, b.y, b.z, ref.features.edge[i], tst.features.edge[i],
                                     ref.features.point[i], tst.features.point[i]};
      },
      [&](const std::array<float, 10>& v) {
        const float color = flip::colorError({v[0], v[1], v[2]}, {v[3], v[4], v[5]}, cmax);
        return flip::combine(color, flip::featureDifference(v[6], v[7], v[8], v[9]));
      },
      [&](size_t i, float e) { error[i] = e; });
  return error;
}

}  // namespace

struct FlipReference::State {
  uint32_t width = 0, height = 0;
  float ppd = 0.0f;
  ImageWork planes;
};

FlipReference::FlipReference(const RgbImage& reference, const FlipOptions& o) : mState(std::make_unique<State>()) {
  checkImage(reference, "reference");
  mState->width = reference.width;
  mState->height = reference.height;
  mState->ppd = static_cast<float>(o.pixelsPerDegree);
  if (reference.pixelCount() == 0) return;
  runImage(reference, mState->planes, reference.width, reference.height, flip::spatialFilters(mState->ppd), flip::featureFilters(mState->ppd));
}

FlipReference::~FlipReference() = default;
FlipReference::FlipReference(FlipReference&&) noexcept = default;
FlipReference& FlipReference::operator=(FlipReference&&) noexcept = default;

std::vector<float> flipErrorMap(const FlipReference& reference, const RgbImage& test) {
  const FlipReference::State& r = *reference.mState;
  checkImage(test, "test");
  checkSameSize(RgbImage{r.width, r.height, {}}, test);
  if (test.pixelCount() == 0) return {};
  PooledWork pooled;
  Work* work = pooled.work.get();
  runImage(test, work->test, r.width, r.height, flip::spatialFilters(r.ppd), flip::featureFilters(r.ppd));
  return combinePlanes(r.planes, work->test, test.pixelCount());
}

std::vector<float> flipErrorMap(const RgbImage& reference, const RgbImage& test, const FlipOptions& o) {
  checkImage(reference, "reference");
  checkImage(test, "test");
  checkSameSize(reference, test);
  const uint32_t w = reference.width, h = reference.height;
  const float ppd = static_cast<float>(o.pixelsPerDegree);
  const flip::SpatialFilters spatial = flip::spatialFilters(ppd);
  const flip::FeatureFilters features = flip::featureFilters(ppd);
  if (reference.pixelCount() == 0) return {};

  PooledWork pooled;
  Work* work = pooled.work.get();
  ImageWork& ref = work->reference;
  ImageWork& tst = work->test;
  tbb::parallel_invoke([&] { runImage(reference, ref, w, h, spatial, features); },
                       [&] { runImage(test, tst, w, h, spatial, features); });
  return combinePlanes(ref, tst, reference.pixelCount());
}

void flip::sortAscending(std::vector<float>& values) {
  const size_t n = values.size();
  if (n < 2) return;
  // A float's bits as an unsigned key in the float's order: negative numbers reversed below the rest.
  std::vector<uint32_t> keys(n), swap(n);
  for (size_t i = 0; i < n; ++i) {
    uint32_t b;
    std::memcpy(&b, &values[i], sizeof b);
    keys[i] = (b & 0x80000000u) ? ~b : b | 0x80000000u;
  }
  constexpr int kBits = 11;
  constexpr uint32_t kBuckets = 1u << kBits;
  std::vector<size_t> count(kBuckets);
  for (int shift = 0; shift < 32; shift += kBits) {
    std::fill(count.begin(), count.end(), 0);
    for (uint32_t k : keys) ++count[(k >> shift) & (kBuckets - 1)];
    if (count[(keys[0] >> shift) & (kBuckets - 1)] == n) continue;  // one bucket: this digit orders nothing
    size_t sum = 0;
    for (size_t& c : count) sum += std::exchange(c, sum);
    for (uint32_t k : keys) swap[count[(k >> shift) & (kBuckets - 1)]++] = k;
    keys.swap(swap);
  }
  for (size_t i = 0; i < n; ++i) {
    const uint32_t k = keys[i];
    const uint32_t b = (k & 0x80000000u) ? k & 0x7FFFFFFFu : ~k;
    std::memcpy(&values[i], &b, sizeof b);
  }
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
  flip::sortAscending(values);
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
