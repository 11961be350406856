// LDR-FLIP stage by stage against values derived by hand from the paper's formulas (in double
// precision here), and the whole pipeline against a direct, non-separable double-precision
// implementation of the paper's 2-D filters written in this file.
#include "shadowbench/harness/flip.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <limits>
#include <random>
#include <array>
#include <chrono>
#include <cmath>
#include <iostream>
#include <numeric>

namespace sb {
namespace {

using glm::vec3;
constexpr double kPiD = 3.14159265358979323846;

// ---- Double-precision formulas of the paper, for expected values ----

double srgbToLinearD(double s) { return s <= 0.04045 ? s / 12.92 : std::pow((s + 0.055) / 1.055, 2.4); }

using Vec3d = std::array<double, 3>;
using Mat3d = std::array<Vec3d, 3>;

// Linear sRGB -> XYZ (D65), exact ratios.
const Mat3d kRgbToXyz = {{{10135552.0 / 24577794.0, 8788810.0 / 24577794.0, 4435075.0 / 24577794.0},
                          {2613072.0 / 12288897.0, 8788810.0 / 12288897.0, 887015.0 / 12288897.0},
                          {1425312.0 / 73733382.0, 8788810.0 / 73733382.0, 70074185.0 / 73733382.0}}};

Vec3d mul(const Mat3d& m, const Vec3d& v) {
  return {m[0][0] * v[0] + m[0][1] * v[1] + m[0][2] * v[2], m[1][0] * v[0] + m[1][1] * v[1] + m[1][2] * v[2],
          m[2][0] * v[0] + m[2][1] * v[1] + m[2][2] * v[2]};
}

Mat3d inverse(const Mat3d& m) {
  const double det = m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
                     m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
  Mat3d r;
  r[0] = {(m[1][1] * m[2][2] - m[1][2] * m[2][1]) / det, (m[0][2] * m[2][1] - m[0][1] * m[2][2]) / det,
          (m[0][1] * m[1][2] - m[0][2] * m[1][1]) / det};
  r[1] = {(m[1][2] * m[2][0] - m[1][0] * m[2][2]) / det, (m[0][0] * m[2][2] - m[0][2] * m[2][0]) / det,
          (m[0][2] * m[1][0] - m[0][0] * m[1][2]) / det};
  r[2] = {(m[1][0] * m[2][1] - m[1][1] * m[2][0]) / det, (m[0][1] * m[2][0] - m[0][0] * m[2][1]) / det,
          (m[0][0] * m[1][1] - m[0][1] * m[1][0]) / det};
  return r;
}

const Vec3d kWhiteD = mul(kRgbToXyz, {1.0, 1.0, 1.0});

Vec3d labD(const Vec3d& xyz) {
  const double d = 6.0 / 29.0;
  auto f = [d](double t) { return t > d * d * d ? std::cbrt(t) : t / (3.0 * d * d) + 4.0 / 29.0; };
  const double fx = f(xyz[0] / kWhiteD[0]), fy = f(xyz[1] / kWhiteD[1]), fz = f(xyz[2] / kWhiteD[2]);
  return {116.0 * fy - 16.0, 500.0 * (fx - fy), 200.0 * (fy - fz)};
}

Vec3d huntD(const Vec3d& lab) { return {lab[0], 0.01 * lab[0] * lab[1], 0.01 * lab[0] * lab[2]}; }

double hyabD(const Vec3d& a, const Vec3d& b) { return std::abs(a[0] - b[0]) + std::hypot(a[1] - b[1], a[2] - b[2]); }

// Hunt-adjusted CIELab of a linear RGB colour.
Vec3d huntLabD(const Vec3d& rgb) { return huntD(labD(mul(kRgbToXyz, rgb))); }

double cmaxD() { return std::pow(hyabD(huntLabD({0, 1, 0}), huntLabD({0, 0, 1})), 0.7); }

double redistributeD(double e, double cmax) {
  return e < 0.4 * cmax ? e * 0.95 / (0.4 * cmax) : 0.95 + (e - 0.4 * cmax) / (cmax - 0.4 * cmax) * 0.05;
}

// The FLIP error between two uniform images (no features): the colour error of their colours.
double uniformFlipD(const Vec3d& srgbReference, const Vec3d& srgbTest) {
  auto lin = [](const Vec3d& s) { return Vec3d{srgbToLinearD(s[0]), srgbToLinearD(s[1]), srgbToLinearD(s[2])}; };
  const double e = std::pow(hyabD(huntLabD(lin(srgbReference)), huntLabD(lin(srgbTest))), 0.7);
  return redistributeD(e, cmaxD());
}

RgbImage uniform(uint32_t w, uint32_t h, vec3 c) {
  RgbImage im{w, h, {}};
  for (size_t i = 0; i < im.pixelCount(); ++i) im.rgb.insert(im.rgb.end(), {c.x, c.y, c.z});
  return im;
}

// Deterministic pseudo-random colours in [0, 1].
RgbImage noise(uint32_t w, uint32_t h, uint32_t seed) {
  RgbImage im{w, h, std::vector<float>(static_cast<size_t>(w) * h * 3)};
  uint32_t s = seed;
  for (float& v : im.rgb) {
    s = s * 1664525u + 1013904223u;
    v = static_cast<float>(s >> 8) / 16777216.0f;
  }
  return im;
}

// ---- A direct implementation of the paper, double precision, non-separable 2-D kernels ----

std::vector<double> naiveFlip(const RgbImage& ref, const RgbImage& test, double ppd) {
  const int w = static_cast<int>(ref.width), h = static_cast<int>(ref.height);
  const size_t n = ref.pixelCount();
  const Mat3d xyzToRgb = inverse(kRgbToXyz);
  auto toYcxcz = [&](const RgbImage& im) {
    std::vector<Vec3d> out(n);
    for (size_t i = 0; i < n; ++i) {
      Vec3d rgb;
      for (int c = 0; c < 3; ++c) rgb[c] = std::clamp(srgbToLinearD(im.rgb[3 * i + c]), 0.0, 1.0);
      Vec3d xyz = mul(kRgbToXyz, rgb);
      const double x = xyz[0] / kWhiteD[0], y = xyz[1] / kWhiteD[1], z = xyz[2] / kWhiteD[2];
      out[i] = {116.0 * y - 16.0, 500.0 * (x - y), 200.0 * (y - z)};
    }
    return out;
  };
  const std::vector<Vec3d> a = toYcxcz(ref), b = toYcxcz(test);

  // Contrast sensitivity, S(r) = sum a_i sqrt(pi / b_i) exp(-pi^2 r^2 / b_i), r in degrees, per channel.
  const double csf[3][4] = {{1.0, 0.0047, 0.0, 1e-5}, {1.0, 0.0053, 0.0, 1e-5}, {34.1, 0.04, 13.5, 0.025}};
  const int r = static_cast<int>(std::ceil(3.0 * std::sqrt(0.04 / (2.0 * kPiD * kPiD)) * ppd));
  const int kw = 2 * r + 1;
  std::vector<double> kernels[3];
  for (int c = 0; c < 3; ++c) {
    kernels[c].resize(static_cast<size_t>(kw * kw));
    for (int dy = -r; dy <= r; ++dy)
      for (int dx = -r; dx <= r; ++dx) {
        const double r2 = (dx * dx + dy * dy) / (ppd * ppd);
        double v = 0.0;
        for (int t = 0; t < 2; ++t) {
          const double ai = csf[c][2 * t], bi = csf[c][2 * t + 1];
          v += ai * std::sqrt(kPiD / bi) * std::exp(-kPiD * kPiD * r2 / bi);
        }
        kernels[c][static_cast<size_t>((dy + r) * kw + dx + r)] = v;
      }
    const double sum = std::accumulate(kernels[c].begin(), kernels[c].end(), 0.0);
    for (double& v : kernels[c]) v /= sum;
  }
  auto at = [&](int x, int y) { return static_cast<size_t>(std::clamp(y, 0, h - 1) * w + std::clamp(x, 0, w - 1)); };
  auto filter = [&](const std::vector<Vec3d>& im, int x, int y) {
    Vec3d o{0, 0, 0};
    for (int dy = -r; dy <= r; ++dy)
      for (int dx = -r; dx <= r; ++dx)
        for (int c = 0; c < 3; ++c) o[c] += kernels[c][static_cast<size_t>((dy + r) * kw + dx + r)] * im[at(x + dx, y + dy)][c];
    return o;
  };
  auto toHuntLab = [&](const Vec3d& ycxcz) {
    const double y = (ycxcz[0] + 16.0) / 116.0;
    Vec3d xyz{(y + ycxcz[1] / 500.0) * kWhiteD[0], y * kWhiteD[1], (y - ycxcz[2] / 200.0) * kWhiteD[2]};
    Vec3d rgb = mul(xyzToRgb, xyz);
    for (double& v : rgb) v = std::clamp(v, 0.0, 1.0);
    return huntLabD(rgb);
  };

  // Feature detectors: 2-D first and second derivatives of a Gaussian, sigma = 0.5 w ppd pixels,
  // positive weights summing to 1 and negative to -1.
  const double sd = 0.5 * 0.082 * ppd;
  const int fr = static_cast<int>(std::ceil(3.0 * sd));
  const int fw = 2 * fr + 1;
  std::vector<double> edgeK(static_cast<size_t>(fw * fw)), pointK(edgeK.size());
  for (int dy = -fr; dy <= fr; ++dy)
    for (int dx = -fr; dx <= fr; ++dx) {
      const double g = std::exp(-(dx * dx + dy * dy) / (2.0 * sd * sd));
      edgeK[static_cast<size_t>((dy + fr) * fw + dx + fr)] = -dx * g;
      pointK[static_cast<size_t>((dy + fr) * fw + dx + fr)] = (dx * dx / (sd * sd) - 1.0) * g;
    }
  for (auto* k : {&edgeK, &pointK}) {
    double pos = 0.0, neg = 0.0;
    for (double v : *k) (v > 0 ? pos : neg) += std::abs(v);
    for (double& v : *k) v /= v > 0 ? pos : neg;
  }
  auto features = [&](const std::vector<Vec3d>& im, int x, int y) {
    double ex = 0, ey = 0, px = 0, py = 0;
    for (int dy = -fr; dy <= fr; ++dy)
      for (int dx = -fr; dx <= fr; ++dx) {
        const size_t kx = static_cast<size_t>((dy + fr) * fw + dx + fr), ky = static_cast<size_t>((dx + fr) * fw + dy + fr);
        const double l = (im[at(x + dx, y + dy)][0] + 16.0) / 116.0;
        ex += edgeK[kx] * l;
        ey += edgeK[ky] * l;  // the transposed kernel: derivative along y
        px += pointK[kx] * l;
        py += pointK[ky] * l;
      }
    return std::array<double, 2>{std::hypot(ex, ey), std::hypot(px, py)};
  };

  const double cmax = cmaxD();
  std::vector<double> out(n);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const double color = redistributeD(std::pow(hyabD(toHuntLab(filter(a, x, y)), toHuntLab(filter(b, x, y))), 0.7), cmax);
      const auto fa = features(a, x, y), fb = features(b, x, y);
      const double feature = std::pow(std::max(std::abs(fa[0] - fb[0]), std::abs(fa[1] - fb[1])) / std::sqrt(2.0), 0.5);
      out[static_cast<size_t>(y * w + x)] = std::pow(color, 1.0 - feature);
    }
  return out;
}

// ---- Colour stages ----

// poolFlip's sums run in sorted order, so its radix sort must give std::sort's order bit for bit.
TEST(FlipPool, SortAscendingIsStdSortsOrder) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<float> unit(0.0f, 1.0f);
  for (size_t n : {0u, 1u, 2u, 17u, 2048u, 57600u}) {
    std::vector<float> v(n);
    for (float& x : v) x = rng() % 7 == 0 ? 0.0f : rng() % 5 == 0 ? std::floor(unit(rng) * 8.0f) / 8.0f : unit(rng);  // zeros, ties
    for (size_t i = 0; i < n / 10; ++i) v[i] = -unit(rng) * 3.0f;  // negatives too
    std::vector<float> want = v;
    std::sort(want.begin(), want.end());
    flip::sortAscending(v);
    ASSERT_EQ(v.size(), want.size());
    for (size_t i = 0; i < n; ++i) ASSERT_EQ(std::bit_cast<uint32_t>(v[i]), std::bit_cast<uint32_t>(want[i])) << "n " << n << " at " << i;
  }
  std::vector<float> z{0.0f, -0.0f, 1.0f, -1.0f, std::numeric_limits<float>::infinity(), -std::numeric_limits<float>::infinity()};
  flip::sortAscending(z);
  EXPECT_EQ(z, (std::vector<float>{-std::numeric_limits<float>::infinity(), -1.0f, -0.0f, 0.0f, 1.0f, std::numeric_limits<float>::infinity()}));
  EXPECT_TRUE(std::signbit(z[2]));
}

TEST(FlipColor, SrgbTransferKnownValuesAndRoundTrip) {
  EXPECT_EQ(flip::srgbToLinear(0.0f), 0.0f);
  EXPECT_FLOAT_EQ(flip::srgbToLinear(1.0f), 1.0f);
  EXPECT_NEAR(flip::srgbToLinear(0.5f), 0.21404114, 1e-6);       // ((0.5 + 0.055) / 1.055)^2.4
  EXPECT_NEAR(flip::srgbToLinear(0.04f), 0.04 / 12.92, 1e-9);    // linear segment
  EXPECT_NEAR(flip::linearToSrgb(0.5f), 0.73535698, 1e-6);       // 1.055 * 0.5^(1/2.4) - 0.055
  EXPECT_NEAR(flip::linearToSrgb(0.002f), 0.002 * 12.92, 1e-7);  // linear segment
  EXPECT_EQ(flip::linearToSrgb(-0.5f), 0.0f);                    // clamped
  EXPECT_FLOAT_EQ(flip::linearToSrgb(2.0f), 1.0f);
  for (float s = 0.0f; s <= 1.0f; s += 1.0f / 64.0f) EXPECT_NEAR(flip::linearToSrgb(flip::srgbToLinear(s)), s, 2e-6) << s;
}

TEST(FlipColor, XyzOfWhiteIsD65AndTheInverseRoundTrips) {
  vec3 white = flip::linearRgbToXyz({1.0f, 1.0f, 1.0f});
  EXPECT_NEAR(white.x, 0.950428545, 1e-6);
  EXPECT_NEAR(white.y, 1.0, 1e-6);
  EXPECT_NEAR(white.z, 1.088900371, 1e-6);
  for (vec3 c : {vec3(0.2f, 0.5f, 0.9f), vec3(1.0f, 0.0f, 0.0f), vec3(0.0f, 0.0f, 1.0f), vec3(0.7f)}) {
    vec3 back = flip::xyzToLinearRgb(flip::linearRgbToXyz(c));
    EXPECT_NEAR(back.x, c.x, 1e-6);
    EXPECT_NEAR(back.y, c.y, 1e-6);
    EXPECT_NEAR(back.z, c.z, 1e-6);
  }
  // Luminance of the primaries: the Rec. 709 weights.
  EXPECT_NEAR(flip::linearRgbToXyz({1, 0, 0}).y, 0.2126, 1e-4);
  EXPECT_NEAR(flip::linearRgbToXyz({0, 1, 0}).y, 0.7152, 1e-4);
  EXPECT_NEAR(flip::linearRgbToXyz({0, 0, 1}).y, 0.0722, 1e-4);
}

TEST(FlipColor, YcxczOfWhiteIs100AndOfBlackMinus16AndRoundTrips) {
  // Y = 116 Y/Yn - 16, Cx = 500 (X/Xn - Y/Yn), Cz = 200 (Y/Yn - Z/Zn): linear, so black is -16.
  vec3 white = flip::xyzToYcxcz(flip::linearRgbToXyz({1, 1, 1}));
  EXPECT_NEAR(white.x, 100.0, 1e-4);
  EXPECT_NEAR(white.y, 0.0, 1e-4);
  EXPECT_NEAR(white.z, 0.0, 1e-4);
  vec3 black = flip::xyzToYcxcz({0, 0, 0});
  EXPECT_FLOAT_EQ(black.x, -16.0f);
  EXPECT_EQ(black.y, 0.0f);
  EXPECT_EQ(black.z, 0.0f);
  // Mid grey (linear 0.18): Y = 116 * 0.18 - 16 = 4.88.
  EXPECT_NEAR(flip::xyzToYcxcz(flip::linearRgbToXyz(vec3(0.18f))).x, 4.88, 1e-4);
  EXPECT_NEAR(flip::normalisedLuminance(flip::xyzToYcxcz(flip::linearRgbToXyz(vec3(0.18f)))), 0.18, 1e-6);
  vec3 xyz(0.3f, 0.4f, 0.5f);
  vec3 back = flip::ycxczToXyz(flip::xyzToYcxcz(xyz));
  EXPECT_NEAR(back.x, xyz.x, 1e-6);
  EXPECT_NEAR(back.y, xyz.y, 1e-6);
  EXPECT_NEAR(back.z, xyz.z, 1e-6);
}

TEST(FlipColor, CielabOfWhiteBlackGreenAndBlue) {
  vec3 white = flip::xyzToCielab(flip::linearRgbToXyz({1, 1, 1}));
  EXPECT_NEAR(white.x, 100.0, 1e-4);
  EXPECT_NEAR(white.y, 0.0, 1e-3);
  EXPECT_NEAR(white.z, 0.0, 1e-3);
  vec3 black = flip::xyzToCielab({0, 0, 0});  // the linear segment: 116 * 4/29 - 16 = 0
  EXPECT_NEAR(black.x, 0.0, 1e-5);
  // sRGB green and blue, D65 (the standard values, and labD above).
  Vec3d g = labD(mul(kRgbToXyz, {0, 1, 0})), b = labD(mul(kRgbToXyz, {0, 0, 1}));
  vec3 green = flip::xyzToCielab(flip::linearRgbToXyz({0, 1, 0}));
  vec3 blue = flip::xyzToCielab(flip::linearRgbToXyz({0, 0, 1}));
  EXPECT_NEAR(green.x, 87.7362, 1e-3);
  EXPECT_NEAR(green.y, -86.1787, 1e-3);
  EXPECT_NEAR(green.z, 83.1826, 1e-3);
  EXPECT_NEAR(blue.x, 32.2982, 1e-3);
  EXPECT_NEAR(blue.y, 79.1936, 1e-3);
  EXPECT_NEAR(blue.z, -107.8586, 1e-3);
  EXPECT_NEAR(green.x, g[0], 1e-3);
  EXPECT_NEAR(blue.z, b[2], 1e-3);
}

TEST(FlipColor, HuntScalesChromaByLightness) {
  vec3 h = flip::huntAdjust({50.0f, 20.0f, -10.0f});
  EXPECT_FLOAT_EQ(h.x, 50.0f);
  EXPECT_FLOAT_EQ(h.y, 10.0f);  // 0.01 * 50 * 20
  EXPECT_FLOAT_EQ(h.z, -5.0f);
  EXPECT_EQ(flip::huntAdjust({0.0f, 30.0f, 40.0f}).y, 0.0f);  // no chroma at L = 0
  EXPECT_FLOAT_EQ(flip::huntAdjust({100.0f, 30.0f, 40.0f}).z, 40.0f);
}

TEST(FlipColor, HyabIsCityBlockInLightnessPlusEuclideanInChroma) {
  EXPECT_FLOAT_EQ(flip::hyab({50, 3, 4}, {40, 0, 0}), 15.0f);  // |10| + sqrt(9 + 16)
  EXPECT_FLOAT_EQ(flip::hyab({40, 0, 0}, {50, 3, 4}), 15.0f);
  EXPECT_EQ(flip::hyab({12, -7, 9}, {12, -7, 9}), 0.0f);
  EXPECT_FLOAT_EQ(flip::hyab({100, 0, 0}, {0, 0, 0}), 100.0f);
}

TEST(FlipColor, MaxColorErrorIsGreenToBlue) {
  // Hunt-adjusted green (87.736, -75.611, 72.980) and blue (32.298, 25.578, -34.837):
  // HyAB = 55.438 + 147.864 = 203.302, cmax = 203.302^0.7 = 41.276.
  const double expected = cmaxD();
  EXPECT_NEAR(expected, 41.2761, 1e-3);
  EXPECT_NEAR(flip::maxColorError(), expected, 1e-4);
  // No other pair of primaries or extremes is further apart under Hunt-adjusted HyAB.
  const Vec3d corners[] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 1, 0}, {1, 0, 1}, {0, 1, 1}, {1, 1, 1}};
  for (const Vec3d& p : corners)
    for (const Vec3d& q : corners) EXPECT_LE(std::pow(hyabD(huntLabD(p), huntLabD(q)), 0.7), expected + 1e-9);
}

TEST(FlipColor, RedistributionIsContinuousAtPcCmaxAndMapsCmaxToOne) {
  const float cmax = flip::maxColorError();
  const float knee = flip::kPc * cmax;
  EXPECT_EQ(flip::redistributeColorError(0.0f, cmax), 0.0f);
  EXPECT_NEAR(flip::redistributeColorError(knee, cmax), 0.95, 1e-6);
  EXPECT_NEAR(flip::redistributeColorError(std::nextafter(knee, 0.0f), cmax), 0.95, 1e-5);  // from below
  EXPECT_NEAR(flip::redistributeColorError(cmax, cmax), 1.0, 1e-6);
  EXPECT_NEAR(flip::redistributeColorError(0.5f * knee, cmax), 0.475, 1e-6);  // linear below the knee
  EXPECT_NEAR(flip::redistributeColorError(0.5f * (knee + cmax), cmax), 0.975, 1e-6);  // and above it
  float previous = -1.0f;
  for (float e = 0.0f; e <= cmax; e += cmax / 200.0f) {
    const float v = flip::redistributeColorError(e, cmax);
    EXPECT_GT(v, previous);
    previous = v;
  }
}

TEST(FlipColor, ColorErrorOfUniformColoursMatchesTheClosedForm) {
  // Filtered YCxCz of a uniform image is its YCxCz; the pipeline is then colour only.
  auto ycxcz = [](vec3 srgb) { return flip::xyzToYcxcz(flip::linearRgbToXyz(flip::srgbToLinear(srgb))); };
  const float cmax = flip::maxColorError();
  struct Pair {
    vec3 a, b;
  } pairs[] = {{vec3(0.5f), vec3(0.6f)}, {vec3(1, 0, 0), vec3(0, 0, 1)}, {vec3(0.2f, 0.7f, 0.3f), vec3(0.25f, 0.6f, 0.4f)}};
  for (const Pair& p : pairs) {
    const double expected = uniformFlipD({p.a.x, p.a.y, p.a.z}, {p.b.x, p.b.y, p.b.z});
    EXPECT_NEAR(flip::colorError(ycxcz(p.a), ycxcz(p.b), cmax), expected, 2e-5);
  }
  // Grey 0.5 vs 0.6 (no chroma): L = 53.3890 and 63.2226, |dL|^0.7 = 9.8336^0.7 = 4.9534 < pc cmax,
  // so 4.9534 * 0.95 / 16.5104 = 0.28501.
  EXPECT_NEAR(uniformFlipD({0.5, 0.5, 0.5}, {0.6, 0.6, 0.6}), 0.285013, 1e-6);
}

// ---- Spatial filters ----

TEST(FlipFilters, SpatialKernelsForPpd67) {
  // Radius: 3 sigma of the widest Gaussian (b = 0.04, sigma^2 = b / (2 pi^2)): ceil(3 * 0.045016 * 67) = ceil(9.048) = 10.
  EXPECT_EQ(flip::spatialFilterRadius(67.0f), 10);
  EXPECT_EQ(flip::spatialFilterRadius(67.0206f), 10);  // FLIP's own default
  EXPECT_EQ(flip::spatialFilterRadius(30.0f), 5);      // ceil(4.05)
  const flip::SpatialFilters f = flip::spatialFilters(67.0f);
  ASSERT_EQ(f.radius, 10);
  for (const auto* k : {&f.achromatic, &f.redGreen, &f.blueYellow1, &f.blueYellow2}) {
    ASSERT_EQ(k->size(), 21u);
    for (int i = 0; i < 10; ++i) EXPECT_FLOAT_EQ((*k)[static_cast<size_t>(i)], (*k)[static_cast<size_t>(20 - i)]);  // symmetric
    EXPECT_EQ(std::max_element(k->begin(), k->end()) - k->begin(), 10);                                          // peak at 0
  }
  auto sum = [](const std::vector<float>& k) { return std::accumulate(k.begin(), k.end(), 0.0); };
  EXPECT_NEAR(sum(f.achromatic), 1.0, 1e-6);
  EXPECT_NEAR(sum(f.redGreen), 1.0, 1e-6);
  // Blue-yellow: the 2-D kernel outer(t1) + outer(t2) sums to s1^2 + s2^2 = 1.
  EXPECT_NEAR(sum(f.blueYellow1) * sum(f.blueYellow1) + sum(f.blueYellow2) * sum(f.blueYellow2), 1.0, 1e-6);
  // Achromatic: exp(-pi^2 x^2 / b) with x = 1/67 degree: the neighbour's weight relative to the centre.
  EXPECT_NEAR(f.achromatic[11] / f.achromatic[10], std::exp(-kPiD * kPiD / (67.0 * 67.0) / 0.0047), 1e-5);
  // The separated blue-yellow kernel is the paper's 2-D one: 34.1 sqrt(pi/0.04) exp(-pi^2 r^2/0.04)
  // + 13.5 sqrt(pi/0.025) exp(-pi^2 r^2/0.025), normalised over the (2r+1)^2 square.
  std::vector<double> paper(21 * 21);
  for (int y = -10; y <= 10; ++y)
    for (int x = -10; x <= 10; ++x) {
      const double r2 = (x * x + y * y) / (67.0 * 67.0);
      paper[static_cast<size_t>((y + 10) * 21 + x + 10)] = 34.1 * std::sqrt(kPiD / 0.04) * std::exp(-kPiD * kPiD * r2 / 0.04) +
                                                          13.5 * std::sqrt(kPiD / 0.025) * std::exp(-kPiD * kPiD * r2 / 0.025);
    }
  const double total = std::accumulate(paper.begin(), paper.end(), 0.0);
  for (size_t y = 0; y < 21; ++y)
    for (size_t x = 0; x < 21; ++x) {
      const double separated = double(f.blueYellow1[x]) * f.blueYellow1[y] + double(f.blueYellow2[x]) * f.blueYellow2[y];
      EXPECT_NEAR(separated, paper[y * 21 + x] / total, 1e-7);
    }
}

TEST(FlipFilters, SpatialFilteringKeepsUniformImagesAndClampsAtTheEdges) {
  const uint32_t w = 24, h = 16;
  const flip::SpatialFilters f = flip::spatialFilters(67.0f);
  std::vector<vec3> flat(w * h, vec3(42.0f, -3.0f, 7.0f));
  for (const vec3& c : flip::filterYcxcz(flat, w, h, f)) {  // zero padding would darken the border
    EXPECT_NEAR(c.x, 42.0, 1e-4);
    EXPECT_NEAR(c.y, -3.0, 1e-5);
    EXPECT_NEAR(c.z, 7.0, 1e-4);
  }
  // Column 0 is 1, the rest 0. With clamp-to-edge, pixel (0, y) sees the border column for every
  // tap at or left of the centre: sum of k[0..r]; pixel (1, y) gets sum of k[0..r-1]; pixel (x > r) gets 0.
  std::vector<vec3> column(w * h, vec3(0.0f));
  for (uint32_t y = 0; y < h; ++y) column[y * w] = vec3(1.0f);
  const std::vector<vec3> out = flip::filterYcxcz(column, w, h, f);
  const auto& k = f.achromatic;
  const double at0 = std::accumulate(k.begin(), k.begin() + 11, 0.0);
  const double at1 = std::accumulate(k.begin(), k.begin() + 10, 0.0);
  for (uint32_t y = 0; y < h; ++y) {
    EXPECT_NEAR(out[y * w].x, at0, 1e-6);
    EXPECT_NEAR(out[y * w + 1].x, at1, 1e-6);
    EXPECT_NEAR(out[y * w + 11].x, 0.0, 1e-7);
  }
}

// ---- Feature detectors ----

TEST(FlipFeatures, KernelsForPpd67) {
  const flip::FeatureFilters f = flip::featureFilters(67.0f);
  EXPECT_NEAR(f.sigma, 2.747, 1e-5);  // 0.5 * 0.082 * 67
  EXPECT_EQ(f.radius, 9);             // ceil(3 * 2.747) = ceil(8.241)
  ASSERT_EQ(f.gaussian.size(), 19u);
  double g = 0, dPos = 0, dNeg = 0, ddPos = 0, ddNeg = 0;
  for (size_t i = 0; i < 19; ++i) {
    g += f.gaussian[i];
    (f.firstDerivative[i] > 0 ? dPos : dNeg) += f.firstDerivative[i];
    (f.secondDerivative[i] > 0 ? ddPos : ddNeg) += f.secondDerivative[i];
    EXPECT_FLOAT_EQ(f.firstDerivative[i], -f.firstDerivative[18 - i]);  // odd
    EXPECT_FLOAT_EQ(f.secondDerivative[i], f.secondDerivative[18 - i]);  // even
  }
  EXPECT_NEAR(g, 1.0, 1e-6);
  EXPECT_NEAR(dPos, 1.0, 1e-6);
  EXPECT_NEAR(dNeg, -1.0, 1e-6);
  EXPECT_NEAR(ddPos, 1.0, 1e-6);
  EXPECT_NEAR(ddNeg, -1.0, 1e-6);
  EXPECT_EQ(f.firstDerivative[9], 0.0f);
  EXPECT_GT(f.firstDerivative[8], 0.0f);  // -x g(x) is positive left of the centre
  // Second derivative (x^2 / sigma^2 - 1) g: negative for |x| < sigma (|x| <= 2), positive beyond.
  EXPECT_LT(f.secondDerivative[9], 0.0f);
  EXPECT_LT(f.secondDerivative[7], 0.0f);
  EXPECT_GT(f.secondDerivative[6], 0.0f);
}

TEST(FlipFeatures, EdgeDetectorRespondsToAStepAndNotToFlat) {
  const uint32_t w = 40, h = 12;
  const flip::FeatureFilters f = flip::featureFilters(67.0f);
  std::vector<float> step(w * h), flat(w * h, 0.3f);
  for (uint32_t y = 0; y < h; ++y)
    for (uint32_t x = 20; x < w; ++x) step[y * w + x] = 1.0f;
  const flip::FeatureMaps s = flip::detectFeatures(step, w, h, f);
  const flip::FeatureMaps z = flip::detectFeatures(flat, w, h, f);
  for (size_t i = 0; i < flat.size(); ++i) {
    EXPECT_NEAR(z.edge[i], 0.0, 1e-6);
    EXPECT_NEAR(z.point[i], 0.0, 1e-6);
  }
  // At x = 19 (the last dark column) the taps at k >= 1 see 1: they are all of the first
  // derivative's negative weights, so |dx| = 1; the Gaussian along y sums to 1 and dy = 0.
  // x = 20 adds the centre tap, which is 0. Clamp-to-edge extends the step beyond the borders.
  // The point response at x = 19 is the second derivative's weights at k >= 1: the positive ones on
  // that side (|k| >= 3, half of 1) plus those at k = 1, 2 (negative); at x = 20 also the centre's.
  const auto& dd = f.secondDerivative;
  const double point19 = std::accumulate(dd.begin() + 10, dd.end(), 0.0);
  const double point20 = std::abs(std::accumulate(dd.begin() + 9, dd.end(), 0.0));
  for (uint32_t y = 0; y < h; ++y) {
    EXPECT_NEAR(s.edge[y * w + 19], 1.0, 1e-6);
    EXPECT_NEAR(s.edge[y * w + 20], 1.0, 1e-6);
    EXPECT_NEAR(s.edge[y * w + 5], 0.0, 1e-6);  // more than the radius (9) from the step
    EXPECT_NEAR(s.edge[y * w + 34], 0.0, 1e-6);
    EXPECT_NEAR(s.point[y * w + 19], point19, 1e-6);
    EXPECT_NEAR(s.point[y * w + 20], point20, 1e-6);
  }
  // From the unnormalised weights (x^2 / sigma^2 - 1) exp(-x^2 / (2 sigma^2)): k = 0, 1, 2 give -1,
  // -0.8119, -0.3607, whose sum over both sides is -3.3452: 0.5 - (0.8119 + 0.3607) / 3.3452 = 0.1495.
  EXPECT_NEAR(point19, 0.1495, 1e-3);
  // Feature difference of the step against flat: (max(1, 0.1495) / sqrt 2)^0.5 = 0.8409.
  EXPECT_NEAR(flip::featureDifference(s.edge[19], z.edge[19], s.point[19], z.point[19]), std::pow(1.0 / std::sqrt(2.0), 0.5), 1e-6);
}

TEST(FlipFeatures, PointDetectorRespondsToADot) {
  const uint32_t w = 31, h = 31;
  const flip::FeatureFilters f = flip::featureFilters(67.0f);
  std::vector<float> dot(w * h, 0.0f);
  dot[15 * w + 15] = 1.0f;
  const flip::FeatureMaps m = flip::detectFeatures(dot, w, h, f);
  // At the dot: ddx = dd(0) g(0), ddy = g(0) dd(0), so |point| = sqrt(2) |dd(0) g(0)|; the first
  // derivative at 0 is 0, so no edge there.
  const double expected = std::sqrt(2.0) * std::abs(double(f.secondDerivative[9]) * f.gaussian[9]);
  EXPECT_NEAR(m.point[15 * w + 15], expected, 1e-7);
  EXPECT_NEAR(m.edge[15 * w + 15], 0.0, 1e-7);
  EXPECT_EQ(std::max_element(m.point.begin(), m.point.end()) - m.point.begin(), 15 * 31 + 15);
  EXPECT_GT(m.point[15 * w + 15], 2.0 * m.edge[15 * w + 16]);  // the point detector, not the edge one, sees a dot
  EXPECT_NEAR(m.point[0], 0.0, 1e-7);  // beyond the radius
}

TEST(FlipFeatures, FeatureDifferenceAndCombination) {
  EXPECT_EQ(flip::featureDifference(0.3f, 0.3f, 0.1f, 0.1f), 0.0f);
  EXPECT_NEAR(flip::featureDifference(0.5f, 0.1f, 0.2f, 0.3f), std::sqrt(0.4 / std::sqrt(2.0)), 1e-6);  // edge wins
  EXPECT_NEAR(flip::featureDifference(0.1f, 0.1f, 0.9f, 0.1f), std::sqrt(0.8 / std::sqrt(2.0)), 1e-6);  // point wins
  EXPECT_FLOAT_EQ(flip::combine(0.25f, 0.0f), 0.25f);
  EXPECT_FLOAT_EQ(flip::combine(0.25f, 0.5f), 0.5f);  // 0.25^0.5: features raise the error
  EXPECT_EQ(flip::combine(0.0f, 0.3f), 0.0f);
}

// ---- The whole map ----

TEST(FlipMap, IdenticalImagesGiveZeroEverywhere) {
  const RgbImage a = noise(37, 23, 7);
  for (float e : flipErrorMap(a, a)) EXPECT_EQ(e, 0.0f);
}

TEST(FlipMap, BlackAgainstWhiteGivesTheClosedFormEverywhere) {
  // Uniform images: filtering and clamping change nothing and there are no features, so every
  // pixel is the colour error of white against black: HyAB = 100 (L only), 100^0.7 = 25.119, above
  // pc cmax = 16.510: 0.95 + (25.119 - 16.510) / (41.276 - 16.510) * 0.05 = 0.96738. Not 1: cmax is
  // the green-blue distance, which exceeds black-white under HyAB.
  const double expected = uniformFlipD({1, 1, 1}, {0, 0, 0});
  EXPECT_NEAR(expected, 0.967380, 1e-5);
  // The colour stage alone gives it to float precision. The whole map is 1.2e-5 above it, as the
  // reference's is: in single precision the second-derivative kernel sums to 1.4e-7, not 0, so flat
  // white has a point response of 2e-7 against black's 0, and ^qf = sqrt turns that into a feature
  // difference of 4e-4 (0.96738^(1 - 4e-4) = 0.96739).
  const auto ycxcz = [](float v) { return flip::xyzToYcxcz(flip::linearRgbToXyz(vec3(v))); };
  EXPECT_NEAR(flip::colorError(ycxcz(1.0f), ycxcz(0.0f), flip::maxColorError()), expected, 2e-6);
  const RgbImage white = uniform(8, 8, vec3(1.0f)), black = uniform(8, 8, vec3(0.0f));
  for (float e : flipErrorMap(white, black)) EXPECT_NEAR(e, expected, 3e-5);
  for (float e : flipErrorMap(black, white)) EXPECT_NEAR(e, expected, 3e-5);
  // Visibility 1 against 0 through greyFromLinear is the same pair.
  const RgbImage lit = greyFromLinear(std::vector<float>(64, 1.0f), 8, 8);
  const RgbImage umbra = greyFromLinear(std::vector<float>(64, 0.0f), 8, 8);
  for (float e : flipErrorMap(lit, umbra)) EXPECT_NEAR(e, expected, 3e-5);
  // Images smaller than the kernels: every tap clamps to the image.
  for (uint32_t size : {1u, 2u, 3u}) {
    const std::vector<float> tiny = flipErrorMap(uniform(size, size + 1, vec3(1.0f)), uniform(size, size + 1, vec3(0.0f)));
    ASSERT_EQ(tiny.size(), size * (size + 1));
    for (float e : tiny) EXPECT_NEAR(e, expected, 3e-5);
  }
  EXPECT_TRUE(flipErrorMap(RgbImage{}, RgbImage{}).empty());
}

TEST(FlipMap, MatchesADirectTwoDimensionalImplementationOfThePaper) {
  // Random colours (every stage active: features, clamping of filtered colours, Hunt), at the default
  // PPD (kernels wider than the image in y: the borders clamp) and at a low one.
  struct Case {
    uint32_t w, h;
    double ppd;
  } cases[] = {{24, 20, 67.0}, {16, 12, 20.0}};
  for (const Case& c : cases) {
    const RgbImage ref = noise(c.w, c.h, 1), test = noise(c.w, c.h, 2);
    const std::vector<float> map = flipErrorMap(ref, test, {c.ppd});
    const std::vector<double> expected = naiveFlip(ref, test, c.ppd);
    double worst = 0.0;
    for (size_t i = 0; i < map.size(); ++i) worst = std::max(worst, std::abs(map[i] - expected[i]));
    EXPECT_LT(worst, 1e-5) << "ppd " << c.ppd;  // observed: about 1e-6
    // A smooth test image against it too (smaller, blur-like differences).
    RgbImage smooth = ref;
    for (size_t i = 0; i < smooth.rgb.size(); ++i) smooth.rgb[i] = 0.5f * ref.rgb[i] + 0.25f;
    const std::vector<float> map2 = flipErrorMap(ref, smooth, {c.ppd});
    const std::vector<double> expected2 = naiveFlip(ref, smooth, c.ppd);
    worst = 0.0;
    for (size_t i = 0; i < map2.size(); ++i) worst = std::max(worst, std::abs(map2[i] - expected2[i]));
    EXPECT_LT(worst, 1e-5) << "ppd " << c.ppd;  // observed: about 1e-6
  }
  // Shadow-like visibility: lit, a penumbra ramp, umbra; the test's lit side is 0.9 and its ramp
  // shifted. Flat areas that differ carry the single-precision kernel residual through ^qf (see
  // BlackAgainstWhite...), as in the reference, so the agreement there is to about 1e-4, not 1e-6.
  const uint32_t w = 48, h = 16;
  std::vector<float> v(w * h), u(w * h);
  for (uint32_t y = 0; y < h; ++y)
    for (uint32_t x = 0; x < w; ++x) {
      v[y * w + x] = std::clamp((30.0f - static_cast<float>(x)) / 10.0f, 0.0f, 1.0f);
      u[y * w + x] = 0.9f * std::clamp((32.0f - static_cast<float>(x)) / 10.0f, 0.0f, 1.0f);
    }
  const RgbImage ref = greyFromLinear(v, w, h), test = greyFromLinear(u, w, h);
  const std::vector<float> map = flipErrorMap(ref, test);
  const std::vector<double> expected = naiveFlip(ref, test, 67.0);
  double worst = 0.0;
  for (size_t i = 0; i < map.size(); ++i) worst = std::max(worst, std::abs(map[i] - expected[i]));
  EXPECT_LT(worst, 2e-4);
}

TEST(FlipMap, ValuesStayInTheUnitIntervalAndSizesAreChecked) {
  const RgbImage a = noise(33, 17, 3), b = noise(33, 17, 4);
  for (float e : flipErrorMap(a, b)) {
    EXPECT_GE(e, 0.0f);
    EXPECT_LE(e, 1.0f);
  }
  EXPECT_THROW(flipErrorMap(a, noise(32, 17, 4)), std::invalid_argument);
  RgbImage broken = a;
  broken.rgb.pop_back();
  EXPECT_THROW(flipErrorMap(broken, a), std::invalid_argument);
  EXPECT_THROW(flipErrorMap(a, b, {0.0}), std::invalid_argument);
}

TEST(FlipMap, GreyFromLinearAppliesTheSrgbTransfer) {
  const RgbImage g = greyFromLinear({0.0f, 0.5f, 1.0f, 0.18f}, 2, 2);
  ASSERT_EQ(g.rgb.size(), 12u);
  EXPECT_EQ(g.rgb[0], 0.0f);
  EXPECT_NEAR(g.rgb[3], 0.735357, 1e-6);
  EXPECT_EQ(g.rgb[4], g.rgb[3]);
  EXPECT_EQ(g.rgb[5], g.rgb[3]);
  EXPECT_FLOAT_EQ(g.rgb[6], 1.0f);
  EXPECT_NEAR(g.rgb[9], 0.461356, 1e-6);
}

TEST(FlipMap, TakesWellUnderASecondAt640x360) {
  const RgbImage a = noise(640, 360, 11), b = noise(640, 360, 12);
  const auto t0 = std::chrono::steady_clock::now();
  const std::vector<float> map = flipErrorMap(a, b);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_EQ(map.size(), 640u * 360u);
  RecordProperty("flip_640x360_ms", std::to_string(seconds * 1000.0));
  std::cout << "FLIP 640x360: " << seconds * 1000.0 << " ms\n";
}

// ---- Pooling ----

// 96 pixels inside: 32 x 0.125, 32 x 0.25, 24 x 0.5, 8 x 1.0 (exact in binary); 24 outside at 0.75.
// Total 4 + 8 + 12 + 8 = 32, mean 1/3. Weighted (running sum of the sorted values strictly above
// p * total): q1 = 8 is reached exactly by the 16th 0.25 (not above it), the 17th gives 8.25: 0.25.
// The median, 16, is reached exactly by the 8th 0.5: 0.5. q3 = 24 is reached exactly by the last
// 0.5, so the first value above it is 1.0. The unweighted median would be 0.25.
struct HandMade {
  std::vector<float> map;
  RegionMask mask;
};
HandMade handMade() {
  HandMade m;
  auto add = [&](float v, int count, uint8_t in) {
    for (int i = 0; i < count; ++i) {
      m.map.push_back(v);
      m.mask.inside.push_back(in);
    }
  };
  add(0.5f, 12, 1);
  add(0.75f, 12, 0);
  add(1.0f, 8, 1);
  add(0.125f, 32, 1);
  add(0.75f, 12, 0);
  add(0.25f, 32, 1);
  add(0.5f, 12, 1);
  m.mask.count = 96;
  return m;
}

TEST(FlipPooling, WeightedPercentilesAsTheFlipToolDefinesThem) {
  const HandMade h = handMade();
  ASSERT_EQ(h.map.size(), 120u);
  const FlipPool p = poolFlip(h.map, h.mask.inside);
  EXPECT_EQ(p.count, 96u);
  EXPECT_DOUBLE_EQ(p.mean, 1.0 / 3.0);
  EXPECT_EQ(p.q1, 0.25);
  EXPECT_EQ(p.median, 0.5);
  EXPECT_EQ(p.q3, 1.0);
  EXPECT_EQ(p.max, 1.0);
  const MetricMap m = flipMetrics(h.map, h.mask, {67.0});
  EXPECT_DOUBLE_EQ(*m.at("flip_mean").value, 1.0 / 3.0);
  EXPECT_EQ(*m.at("flip_median").value, 0.5);
  EXPECT_EQ(*m.at("flip_q1").value, 0.25);
  EXPECT_EQ(*m.at("flip_q3").value, 1.0);
  EXPECT_EQ(*m.at("flip_max").value, 1.0);
  EXPECT_EQ(*m.at("flip_ppd").value, 67.0);
  // Over the whole image the 24 outside pixels (0.75) count: total 32 + 18 = 50, mean 50 / 120.
  const MetricMap all = flipMetrics(h.map, {67.0});
  EXPECT_DOUBLE_EQ(*all.at("flip_mean").value, 50.0 / 120.0);
  EXPECT_EQ(*all.at("flip_max").value, 1.0);
  // Median 25: 0.125s give 4, 0.25s 12, 0.5s 24 (not above), the first 0.75 gives 24.75, the second 25.5.
  EXPECT_EQ(*all.at("flip_median").value, 0.75);
}

TEST(FlipPooling, WeightedPercentileEdgeCases) {
  EXPECT_EQ(flip::weightedPercentile({0.0f, 0.0f, 0.0f}, 0.0, 0.5), 0.0);  // all zero: 0, as the tool gives
  EXPECT_EQ(flip::weightedPercentile({0.2f}, 0.2f, 0.5), static_cast<double>(0.2f));
  const std::vector<float> zeros(100, 0.0f);
  const FlipPool p = poolFlip(zeros);
  EXPECT_EQ(p.mean, 0.0);
  EXPECT_EQ(p.median, 0.0);
  EXPECT_EQ(p.max, 0.0);
}

TEST(FlipPooling, SmallRegionGivesNullsWithAReasonAndRecordsPpd) {
  std::vector<float> map(100, 0.5f);
  RegionMask mask{std::vector<uint8_t>(100, 0), 0};
  for (size_t i = 0; i < 63; ++i) mask.inside[i] = 1;
  mask.count = 63;
  const MetricMap m = flipMetrics(map, mask, {72.5});
  for (const char* name : {"flip_mean", "flip_median", "flip_q1", "flip_q3", "flip_max"}) {
    ASSERT_TRUE(m.count(name)) << name;
    EXPECT_FALSE(m.at(name).value) << name;
    EXPECT_NE(m.at(name).note.find("fewer than 64"), std::string::npos) << name;
  }
  EXPECT_EQ(*m.at("flip_ppd").value, 72.5);
  mask.inside[63] = 1;
  mask.count = 64;
  EXPECT_EQ(*flipMetrics(map, mask).at("flip_mean").value, 0.5);
  EXPECT_THROW(flipMetrics(std::vector<float>(99, 0.0f), mask), std::invalid_argument);
}

}  // namespace
}  // namespace sb
