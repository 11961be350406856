#pragma once
// LDR-FLIP (Andersson, Nilsson, Akenine-Moller, Oskarsson, Astrom, Fairchild: "FLIP: A Difference
// Evaluator for Alternating Images", HPG 2020), stage by stage as the paper defines it and NVIDIA's
// reference implementation (github.com/NVlabs/flip, cpp/FLIP.h) computes it: the same constants,
// kernels, normalisations, clamp-to-edge borders and single-precision order of operations. A
// double-precision implementation of the paper agrees to about 1e-6 per pixel, and to about 1e-4 in
// flat areas that differ, where ^qf = sqrt magnifies the float kernels' residual sums (about 1e-7),
// as it does in the reference. Pooling follows the FLIP tool.
//
// Pipeline per pixel (the paper's names):
//   colour pipeline: sRGB -> linear RGB -> XYZ -> YCxCz; contrast-sensitivity filters (sums of
//   Gaussians, separable) per channel; YCxCz -> linear RGB clamped to [0, 1] -> CIELab; Hunt
//   adjustment; HyAB distance; ^qc; redistribution with pc, pt into [0, 1].
//   feature pipeline: edge (1st derivative of Gaussian) and point (2nd derivative) magnitudes of
//   the luminance normalised to [0, 1]; difference ^qf.
//   final error: colour ^ (1 - feature).
// Inputs are display-encoded (sRGB) in [0, 1]; visibility is read as grey through the sRGB transfer
// function (docs/metrics.md), see greyFromLinear.
#include "shadowbench/harness/metric_value.h"
#include "shadowbench/harness/regions.h"

#include <glm/vec3.hpp>

#include <cstdint>
#include <memory>
#include <vector>

namespace sb {

// An sRGB-encoded colour image, interleaved RGB, row-major, row 0 at the top.
struct RgbImage {
  uint32_t width = 0;
  uint32_t height = 0;
  std::vector<float> rgb;  // width * height * 3, in [0, 1]

  size_t pixelCount() const { return static_cast<size_t>(width) * height; }
};

struct FlipOptions {
  // FLIP's own default computes to 67.02 (0.7 m from a 0.7 m wide, 3840-pixel monitor); shadowbench
  // uses exactly 67 and records the value with the metrics (flip_ppd).
  double pixelsPerDegree = 67.0;
};

// A linear buffer (visibility V) as the grey image a person sees: the sRGB transfer function
// applied to V clamped to [0, 1], in all three channels.
RgbImage greyFromLinear(const std::vector<float>& linear, uint32_t width, uint32_t height);

// The per-pixel LDR-FLIP error in [0, 1]. Throws std::invalid_argument when the images differ in
// size or their buffers do not match their dimensions.
std::vector<float> flipErrorMap(const RgbImage& reference, const RgbImage& test, const FlipOptions& o = {});

// A reference image with its half of FLIP done (colour planes filtered, features found), for a
// caller that compares several test images with one reference: the harness's still views have the
// same reference at every frame. flipErrorMap(reference, test) gives the two-image call's map bit
// for bit. One call at a time per FlipReference.
class FlipReference {
 public:
  explicit FlipReference(const RgbImage& reference, const FlipOptions& o = {});
  ~FlipReference();
  FlipReference(FlipReference&&) noexcept;
  FlipReference& operator=(FlipReference&&) noexcept;

 private:
  friend std::vector<float> flipErrorMap(const FlipReference& reference, const RgbImage& test);
  struct State;
  std::unique_ptr<State> mState;
};

std::vector<float> flipErrorMap(const FlipReference& reference, const RgbImage& test);

// The bytes of the planes flipErrorMap keeps between calls (eight per image and call in flight, of
// the largest size seen): what an evaluation needs beyond its two inputs and the map it returns.
size_t flipRetainedBytes();

// Pooled values of an error map, as the FLIP tool reports them.
struct FlipPool {
  size_t count = 0;
  double mean = 0.0;
  double median = 0.0;  // weighted median
  double q1 = 0.0;      // first weighted quartile
  double q3 = 0.0;      // third weighted quartile
  double max = 0.0;
};

// Over the pixels with inside[i] != 0 (the whole map when `inside` is empty). "Weighted" is the FLIP
// tool's definition: sort the values and weight each by itself; the p-th weighted percentile is the
// first value at which the running sum exceeds p times the total (strictly). A map of zeros gives 0.
FlipPool poolFlip(const std::vector<float>& errorMap, const std::vector<uint8_t>& inside = {});

// flip_mean, flip_median, flip_q1, flip_q3, flip_max over the mask (null with a reason when it has
// fewer than kMinRegionPixels pixels), and flip_ppd, the pixels per degree the map was computed with.
MetricMap flipMetrics(const std::vector<float>& errorMap, const RegionMask& mask, const FlipOptions& o = {});
// The same over the whole image.
MetricMap flipMetrics(const std::vector<float>& errorMap, const FlipOptions& o = {});

// The stages, each usable and tested on its own. Single precision throughout, as the reference.
namespace flip {

// Constants of the paper and the reference implementation (FLIPConstants).
inline constexpr float kQc = 0.7f;    // colour error exponent
inline constexpr float kPc = 0.4f;    // redistribution breakpoint, as a fraction of cmax
inline constexpr float kPt = 0.95f;   // error assigned to the breakpoint
inline constexpr float kW = 0.082f;   // feature detector width in degrees (sigma = w / 2)
inline constexpr float kQf = 0.5f;    // feature difference exponent
inline constexpr float kPi = 3.14159265358979f;

// sRGB transfer function (IEC 61966-2-1) both ways.
float srgbToLinear(float encoded);
float linearToSrgb(float linear);
glm::vec3 srgbToLinear(glm::vec3 encoded);

// Linear sRGB primaries <-> CIE XYZ, D65 (Y of white = 1).
glm::vec3 linearRgbToXyz(glm::vec3 rgb);
glm::vec3 xyzToLinearRgb(glm::vec3 xyz);

// XYZ <-> YCxCz (the linearised CIELab opponent space of the colour pipeline, white = (100, 0, 0),
// black = (-16, 0, 0)), relative to the D65 white FLIP uses.
glm::vec3 xyzToYcxcz(glm::vec3 xyz);
glm::vec3 ycxczToXyz(glm::vec3 ycxcz);

// XYZ -> CIELab relative to the same white.
glm::vec3 xyzToCielab(glm::vec3 xyz);

// Hunt adjustment: a and b scaled by 0.01 L.
glm::vec3 huntAdjust(glm::vec3 lab);

// HyAB distance: |dL| + sqrt(da^2 + db^2).
float hyab(glm::vec3 a, glm::vec3 b);

// cmax: the HyAB distance between Hunt-adjusted green and blue (the most different pair of sRGB
// primaries under HyAB), ^qc.
float maxColorError();

// Maps a colour error already raised to qc into [0, 1]: [0, pc cmax) linearly onto
// [0, pt), [pc cmax, cmax] linearly onto [pt, 1].
float redistributeColorError(float error, float cmax);

// The colour error of one pixel from the filtered YCxCz of the reference and the test:
// YCxCz -> linear RGB clamped to [0, 1] -> CIELab -> Hunt -> HyAB -> ^qc -> redistribution.
float colorError(glm::vec3 filteredReference, glm::vec3 filteredTest, float cmax);

// The contrast-sensitivity filters of the colour pipeline, separated. Achromatic and red-green are single
// Gaussians, each 1-D kernel summing to 1. Blue-yellow is a sum of two Gaussians: its 2-D kernel is
// outer(blueYellow1) + outer(blueYellow2), scaled so the whole 2-D kernel sums to 1.
struct SpatialFilters {
  int radius = 0;
  std::vector<float> achromatic, redGreen, blueYellow1, blueYellow2;  // 2 * radius + 1 taps each
};
int spatialFilterRadius(float pixelsPerDegree);
SpatialFilters spatialFilters(float pixelsPerDegree);

// Filters a YCxCz image (one vec3 per pixel) with the contrast-sensitivity filters, clamp-to-edge.
std::vector<glm::vec3> filterYcxcz(const std::vector<glm::vec3>& ycxcz, uint32_t width, uint32_t height,
                                   const SpatialFilters& f);

// The same on planes the caller keeps between calls (flipErrorMap reuses them): y, cx and cz in,
// filtered in place; the blue-yellow channel's two terms end in cz1 and cz. Bit-identical to
// filterYcxcz.
struct ColourPlanes {
  std::vector<float> y, cx, cz, cz1, scratch;
  glm::vec3 filtered(size_t i) const { return {y[i], cx[i], cz1[i] + cz[i]}; }
};
void filterPlanes(ColourPlanes& planes, uint32_t width, uint32_t height, const SpatialFilters& f);

// The feature detectors, separated: a Gaussian (sigma = 0.5 w ppd, radius ceil(3 sigma))
// summing to 1, its first derivative and its second derivative, each of those with positive weights
// summing to 1 and negative weights to -1. The 2-D edge kernel is firstDerivative(x) gaussian(y).
struct FeatureFilters {
  int radius = 0;
  float sigma = 0.0f;
  std::vector<float> gaussian, firstDerivative, secondDerivative;
};
FeatureFilters featureFilters(float pixelsPerDegree);

// Edge and point magnitudes (|gradient| and |(d2/dx2, d2/dy2)| of the filtered image) of a
// luminance normalised to [0, 1], clamp-to-edge.
struct FeatureMaps {
  std::vector<float> edge, point;
};
FeatureMaps detectFeatures(const std::vector<float>& luminance, uint32_t width, uint32_t height, const FeatureFilters& f);

// The same on planes the caller keeps: luminance in (overwritten), edge and point out.
struct FeaturePlanes {
  std::vector<float> luminance, edge, point, scratch;
};
void detectFeatures(FeaturePlanes& planes, uint32_t width, uint32_t height, const FeatureFilters& f);

// Luminance normalised to [0, 1] from YCxCz: (Y + 16) / 116 (the paper's erratum: 116, not 100).
float normalisedLuminance(glm::vec3 ycxcz);

// Feature difference: (max(|edge difference|, |point difference|) / sqrt(2)) ^ qf.
float featureDifference(float edgeReference, float edgeTest, float pointReference, float pointTest);

// The final error: colour ^ (1 - feature).
float combine(float colorError, float featureDifference);

// Ascending order, as std::sort gives it (every number in the same place; a -0 comes before a +0,
// negative NaNs first and positive ones last): an LSD radix sort on the bits, several times faster on a region's 10^4..10^6 values.
void sortAscending(std::vector<float>& values);

// The FLIP tool's weighted percentile of ascending values (see poolFlip).
double weightedPercentile(const std::vector<float>& sortedValues, double total, double fraction);

}  // namespace flip
}  // namespace sb
