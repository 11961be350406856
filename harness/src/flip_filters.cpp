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
  out.resize(in.size());  // a reused buffer keeps its pages: no fresh zeroed memory per call
  tbb::parallel_for(tbb::blocked_range<int>(0, height, kRowsPerTask), [&](const tbb::blocked_range<int>& rows) {
    for (int y = rows.begin(); y < rows.end(); ++y) {
      float* dst = out.data() + static_cast<size_t>(y) * w;
      std::fill(dst, dst + w, 0.0f);
      for (size_t j = 0; j < kernel.size(); ++j) {
        const int yy = std::clamp(y + static_cast<int>(j) - r, 0, height - 1);
        const float* src = in.data() + static_cast<size_t>(yy) * w;
        const float k = kernel[j];
        for (uint32_t x = 0; x < w; ++x) dst[x] += k * src[x];
      }
    }
  });
}

// out = sqrt(a^2 + b^2) per pixel (out may be a or b).
void magnitude(std::vector<float>& out, const std::vector<float>& a, const std::vector<float>& b) {
  tbb::parallel_for(tbb::blocked_range<size_t>(0, out.size(), 16384), [&](const tbb::blocked_range<size_t>& r) {
    for (size_t i = r.begin(); i < r.end(); ++i) out[i] = std::sqrt(a[i] * a[i] + b[i] * b[i]);
  });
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

void filterPlanes(ColourPlanes& c, uint32_t w, uint32_t h, const SpatialFilters& f) {
  const size_t n = static_cast<size_t>(w) * h;
  if (c.y.size() != n || c.cx.size() != n || c.cz.size() != n) throw std::invalid_argument("FLIP: image buffer does not match its dimensions");
  // Each column pass writes over a plane its row pass has already read, so four planes and one
  // scratch hold the whole pipeline; every output's sum is the same sequence of operations.
  convolveRows(c.y, c.scratch, w, h, f.achromatic);
  convolveColumns(c.scratch, c.y, w, h, f.achromatic);
  convolveRows(c.cx, c.scratch, w, h, f.redGreen);
  convolveColumns(c.scratch, c.cx, w, h, f.redGreen);
  convolveRows(c.cz, c.scratch, w, h, f.blueYellow1);
  convolveColumns(c.scratch, c.cz1, w, h, f.blueYellow1);
  convolveRows(c.cz, c.scratch, w, h, f.blueYellow2);
  convolveColumns(c.scratch, c.cz, w, h, f.blueYellow2);  // cz now holds the second term, cz1 the first
}

std::vector<glm::vec3> filterYcxcz(const std::vector<glm::vec3>& ycxcz, uint32_t w, uint32_t h, const SpatialFilters& f) {
  const size_t n = static_cast<size_t>(w) * h;
  if (ycxcz.size() != n) throw std::invalid_argument("FLIP: image buffer does not match its dimensions");
  ColourPlanes c;
  c.y.resize(n), c.cx.resize(n), c.cz.resize(n);
  for (size_t i = 0; i < n; ++i) c.y[i] = ycxcz[i].x, c.cx[i] = ycxcz[i].y, c.cz[i] = ycxcz[i].z;
  filterPlanes(c, w, h, f);
  std::vector<glm::vec3> out(n);
  for (size_t i = 0; i < n; ++i) out[i] = c.filtered(i);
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

void detectFeatures(FeaturePlanes& p, uint32_t w, uint32_t h, const FeatureFilters& f) {
  const size_t n = static_cast<size_t>(w) * h;
  if (p.luminance.size() != n) throw std::invalid_argument("FLIP: image buffer does not match its dimensions");
  // x derivatives: along x, then the Gaussian along y; y derivatives: the Gaussian along x, then
  // along y. Edge and point hold dx and dy until their magnitude replaces them; the luminance,
  // read last by the second-derivative row pass, then takes ddx.
  convolveRows(p.luminance, p.scratch, w, h, f.firstDerivative);
  convolveColumns(p.scratch, p.edge, w, h, f.gaussian);  // dx
  convolveRows(p.luminance, p.scratch, w, h, f.gaussian);
  convolveColumns(p.scratch, p.point, w, h, f.firstDerivative);  // dy
  magnitude(p.edge, p.edge, p.point);
  convolveColumns(p.scratch, p.point, w, h, f.secondDerivative);  // ddy, from the same Gaussian rows
  convolveRows(p.luminance, p.scratch, w, h, f.secondDerivative);
  convolveColumns(p.scratch, p.luminance, w, h, f.gaussian);  // ddx
  magnitude(p.point, p.luminance, p.point);
}

FeatureMaps detectFeatures(const std::vector<float>& lum, uint32_t w, uint32_t h, const FeatureFilters& f) {
  FeaturePlanes p;
  p.luminance = lum;
  detectFeatures(p, w, h, f);
  return {std::move(p.edge), std::move(p.point)};
}

}  // namespace sb::flip
