// LDR-FLIP, spatial stages: the contrast-sensitivity filters of the colour pipeline and the edge and
// point detectors of the feature pipeline, built and applied as separable 1-D kernels with
// clamp-to-edge borders. Kernel construction, normalisation and the order of summation follow the
// reference implementation (NVlabs/flip cpp/FLIP.h: calculateSpatialFilterRadius, setSpatialFilters,
// setFeatureFilter, and misc/separatedConvolutions.pdf for why the separation is exact).
#include "shadowbench/harness/flip.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

namespace sb::flip {

namespace {

// The contrast sensitivity functions of the paper as sums of two Gaussians in the spatial domain,
// S(x) = a1 sqrt(pi / b1) exp(-pi^2 x^2 / b1) + a2 sqrt(pi / b2) exp(-pi^2 x^2 / b2), x in degrees.
struct Csf {
  float a1, b1, a2, b2;
};
constexpr Csf kAchromatic{1.0f, 0.0047f, 0.0f, 1.0e-5f};
constexpr Csf kRedGreen{1.0f, 0.0053f, 0.0f, 1.0e-5f};
constexpr Csf kBlueYellow{34.1f, 0.04f, 13.5f, 0.025f};

const float kPiSquare = kPi * kPi;

float csfTerm(float x2, float a, float b) { return a * std::sqrt(kPi / b) * std::exp(-kPiSquare * x2 / b); }

// The same term with the square root of its amplitude: outer(t, t) is the 2-D term
// a sqrt(pi / b) exp(-pi^2 (x^2 + y^2) / b), so a sum of two Gaussians separates into two passes.
float csfRootTerm(float x2, float a, float b) { return std::sqrt(a * std::sqrt(kPi / b)) * std::exp(-kPiSquare * x2 / b); }

// Rows a task takes: enough work per task that scheduling costs little at 320x180.
constexpr int kRowsPerTask = 16;

// out(x, y) = sum over k in [-r, r] of kernel[k + r] * in(clamp(x + k), y), k ascending.
void convolveRows(const std::vector<float>& in, std::vector<float>& out, uint32_t w, uint32_t h,
                  const std::vector<float>& kernel) {
  const int r = static_cast<int>(kernel.size() / 2);
  const int width = static_cast<int>(w);
  out.resize(in.size());
  // Rows on every core: a pixel's sum is the same sequence of operations on any thread, so the map
  // stays bit-identical.
  tbb::parallel_for(tbb::blocked_range<uint32_t>(0, h, kRowsPerTask), [&](const tbb::blocked_range<uint32_t>& rows) {
    std::vector<float> padded(static_cast<size_t>(width + 2 * r));
    for (uint32_t y = rows.begin(); y < rows.end(); ++y) {
      const float* row = in.data() + static_cast<size_t>(y) * w;
      for (int i = 0; i < width + 2 * r; ++i) padded[static_cast<size_t>(i)] = row[std::clamp(i - r, 0, width - 1)];
      // Tap-major so the inner loop runs along the row (vectorises); each pixel still sums its taps in
      // ascending order from 0, as the reference does.
      float* dst = out.data() + static_cast<size_t>(y) * w;
      std::fill(dst, dst + w, 0.0f);
      for (size_t j = 0; j < kernel.size(); ++j) {
        const float k = kernel[j];
        const float* src = padded.data() + j;
        for (uint32_t x = 0; x < w; ++x) dst[x] += k * src[x];
      }
    }
  });
}

// out(x, y) = sum over k in [-r, r] of kernel[k + r] * in(x, clamp(y + k)), k ascending.
void convolveColumns(const std::vector<float>& in, std::vector<float>& out, uint32_t w, uint32_t h,
                     const std::vector<float>& kernel) {
  const int r = static_cast<int>(kernel.size() / 2);
  const int height = static_cast<int>(h);
  out.assign(in.size(), 0.0f);
  tbb::parallel_for(tbb::blocked_range<int>(0, height, kRowsPerTask), [&](const tbb::blocked_range<int>& rows) {
    for (int y = rows.begin(); y < rows.end(); ++y) {
      float* dst = out.data() + static_cast<size_t>(y) * w;
      for (size_t j = 0; j < kernel.size(); ++j) {
        const int yy = std::clamp(y + static_cast<int>(j) - r, 0, height - 1);
        const float* src = in.data() + static_cast<size_t>(yy) * w;
        const float k = kernel[j];
        for (uint32_t x = 0; x < w; ++x) dst[x] += k * src[x];
      }
    }
  });
}

std::vector<float> separable(const std::vector<float>& in, uint32_t w, uint32_t h, const std::vector<float>& alongX,
                             const std::vector<float>& alongY) {
  std::vector<float> tmp, out;
  convolveRows(in, tmp, w, h, alongX);
  convolveColumns(tmp, out, w, h, alongY);
  return out;
}

void checkPpd(float ppd) {
  if (!(ppd > 0.0f) || !std::isfinite(ppd)) throw std::invalid_argument("FLIP: pixels per degree must be positive and finite");
}

}  // namespace

int spatialFilterRadius(float ppd) {
  checkPpd(ppd);
  // Three standard deviations of the widest Gaussian: a term exp(-pi^2 x^2 / b) has sigma^2 = b / (2 pi^2).
  const float widest = std::max({kAchromatic.b1, kRedGreen.b1, kBlueYellow.b1, kAchromatic.b2, kRedGreen.b2, kBlueYellow.b2});
  return static_cast<int>(std::ceil(3.0f * std::sqrt(widest / (2.0f * kPiSquare)) * ppd));
}

SpatialFilters spatialFilters(float ppd) {
  SpatialFilters f;
  f.radius = spatialFilterRadius(ppd);
  const size_t taps = static_cast<size_t>(2 * f.radius + 1);
  f.achromatic.resize(taps);
  f.redGreen.resize(taps);
  f.blueYellow1.resize(taps);
  f.blueYellow2.resize(taps);
  const float degreesPerPixel = 1.0f / ppd;
  float sumA = 0.0f, sumRg = 0.0f, sumBy1 = 0.0f, sumBy2 = 0.0f;
  for (size_t i = 0; i < taps; ++i) {
    const float x = static_cast<float>(static_cast<int>(i) - f.radius) * degreesPerPixel;
    const float x2 = x * x;
    f.achromatic[i] = csfTerm(x2, kAchromatic.a1, kAchromatic.b1);  // a2 = 0: one Gaussian
    f.redGreen[i] = csfTerm(x2, kRedGreen.a1, kRedGreen.b1);
    f.blueYellow1[i] = csfRootTerm(x2, kBlueYellow.a1, kBlueYellow.b1);
    f.blueYellow2[i] = csfRootTerm(x2, kBlueYellow.a2, kBlueYellow.b2);
    sumA += f.achromatic[i];
    sumRg += f.redGreen[i];
    sumBy1 += f.blueYellow1[i];
    sumBy2 += f.blueYellow2[i];
  }
  // Each 2-D kernel sums to 1: for the separated sum, sum(outer(t1)) + sum(outer(t2)) = s1^2 + s2^2.
  const float normA = 1.0f / sumA, normRg = 1.0f / sumRg;
  const float normBy = 1.0f / std::sqrt(sumBy1 * sumBy1 + sumBy2 * sumBy2);
  for (size_t i = 0; i < taps; ++i) {
    f.achromatic[i] *= normA;
    f.redGreen[i] *= normRg;
    f.blueYellow1[i] *= normBy;
    f.blueYellow2[i] *= normBy;
  }
  return f;
}

std::vector<glm::vec3> filterYcxcz(const std::vector<glm::vec3>& ycxcz, uint32_t w, uint32_t h, const SpatialFilters& f) {
  const size_t n = static_cast<size_t>(w) * h;
  if (ycxcz.size() != n) throw std::invalid_argument("FLIP: image buffer does not match its dimensions");
  std::vector<float> y(n), cx(n), cz(n);
  for (size_t i = 0; i < n; ++i) {
    y[i] = ycxcz[i].x;
    cx[i] = ycxcz[i].y;
    cz[i] = ycxcz[i].z;
  }
  const std::vector<float> fy = separable(y, w, h, f.achromatic, f.achromatic);
  const std::vector<float> fcx = separable(cx, w, h, f.redGreen, f.redGreen);
  const std::vector<float> fcz1 = separable(cz, w, h, f.blueYellow1, f.blueYellow1);
  const std::vector<float> fcz2 = separable(cz, w, h, f.blueYellow2, f.blueYellow2);
  std::vector<glm::vec3> out(n);
  for (size_t i = 0; i < n; ++i) out[i] = {fy[i], fcx[i], fcz1[i] + fcz2[i]};
  return out;
}

FeatureFilters featureFilters(float ppd) {
  checkPpd(ppd);
  FeatureFilters f;
  f.sigma = 0.5f * kW * ppd;
  f.radius = static_cast<int>(std::ceil(3.0f * f.sigma));
  const size_t taps = static_cast<size_t>(2 * f.radius + 1);
  f.gaussian.resize(taps);
  f.firstDerivative.resize(taps);
  f.secondDerivative.resize(taps);
  float sumG = 0.0f, dPositive = 0.0f, dNegative = 0.0f, ddPositive = 0.0f, ddNegative = 0.0f;
  for (size_t i = 0; i < taps; ++i) {
    const float x = static_cast<float>(static_cast<int>(i) - f.radius);  // in pixels
    const float g = std::exp(-(x * x) / (2.0f * f.sigma * f.sigma));
    const float dg = -x * g;
    const float ddg = (x * x / (f.sigma * f.sigma) - 1.0f) * g;
    f.gaussian[i] = g;
    f.firstDerivative[i] = dg;
    f.secondDerivative[i] = ddg;
    sumG += g;
    if (dg > 0.0f) dPositive += dg;
    else dNegative -= dg;
    if (ddg > 0.0f) ddPositive += ddg;
    else ddNegative -= ddg;
  }
  // The Gaussian sums to 1; each derivative's positive weights sum to 1 and its negative to -1.
  for (size_t i = 0; i < taps; ++i) {
    f.gaussian[i] /= sumG;
    f.firstDerivative[i] /= f.firstDerivative[i] > 0.0f ? dPositive : dNegative;
    f.secondDerivative[i] /= f.secondDerivative[i] > 0.0f ? ddPositive : ddNegative;
  }
  return f;
}

FeatureMaps detectFeatures(const std::vector<float>& lum, uint32_t w, uint32_t h, const FeatureFilters& f) {
  const size_t n = static_cast<size_t>(w) * h;
  if (lum.size() != n) throw std::invalid_argument("FLIP: image buffer does not match its dimensions");
  // x pass: first and second derivative along x, Gaussian along x (for the y derivatives);
  // y pass: Gaussian along y for the x derivatives, derivatives along y of the Gaussian-filtered rows.
  std::vector<float> dxRows, ddxRows, gRows;
  convolveRows(lum, dxRows, w, h, f.firstDerivative);
  convolveRows(lum, ddxRows, w, h, f.secondDerivative);
  convolveRows(lum, gRows, w, h, f.gaussian);
  std::vector<float> dx, ddx, dy, ddy;
  convolveColumns(dxRows, dx, w, h, f.gaussian);
  convolveColumns(ddxRows, ddx, w, h, f.gaussian);
  convolveColumns(gRows, dy, w, h, f.firstDerivative);
  convolveColumns(gRows, ddy, w, h, f.secondDerivative);
  FeatureMaps m;
  m.edge.resize(n);
  m.point.resize(n);
  for (size_t i = 0; i < n; ++i) {
    m.edge[i] = std::sqrt(dx[i] * dx[i] + dy[i] * dy[i]);
    m.point[i] = std::sqrt(ddx[i] * ddx[i] + ddy[i] * ddy[i]);
  }
  return m;
}

}  // namespace sb::flip
