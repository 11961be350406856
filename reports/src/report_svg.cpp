#include "report_svg.h"

#include "html_text.h"

#include <algorithm>
#include <cmath>
#include <iterator>

namespace sb::svg {

namespace {

using html::esc;
using html::num;

// The renderer's passes in pipeline order (the vocabulary's order); others follow alphabetically.
int passOrder(const std::string& name) {
  const std::optional<Pass> p = findPass(name);
  return p ? static_cast<int>(*p) : static_cast<int>(passTable().size());
}

// Colour-blind-safe series colours (Okabe and Ito).
const char* seriesColour(size_t i) {
  static const char* kColours[] = {"#0072b2", "#e69f00", "#009e73", "#cc79a7", "#56b4e9", "#d55e00", "#f0e442", "#000000"};
  return kColours[i % std::size(kColours)];
}

std::string tickLabel(double v) { return num(std::abs(v) < 1e-12 ? 0.0 : v, "%.6g"); }

}  // namespace

std::vector<double> niceTicks(double lo, double hi, int target) {
  if (!(hi > lo)) hi = lo + (lo == 0.0 ? 1.0 : std::abs(lo));
  double raw = (hi - lo) / std::max(target, 1);
  double mag = std::pow(10.0, std::floor(std::log10(raw)));
  double step = mag;
  for (double m : {1.0, 2.0, 5.0, 10.0}) {
    step = m * mag;
    if (step >= raw) break;
  }
  std::vector<double> out;
  for (double t = std::floor(lo / step) * step; t <= hi + step * 1e-9; t += step) out.push_back(t);
  if (out.back() < hi) out.push_back(out.back() + step);
  return out;
}

std::string costBars(const std::map<std::string, PassStats>& passes, const std::map<std::string, double>& baselineMs) {
  std::vector<std::string> names;
  for (const auto& [name, p] : passes) names.push_back(name);
  std::stable_sort(names.begin(), names.end(), [](const std::string& a, const std::string& b) { return passOrder(a) < passOrder(b); });
  double top = 0.0;
  for (const auto& [name, p] : passes) {
    top = std::max(top, p.medianMs);
    for (double s : p.samplesMs) top = std::max(top, s);
    if (auto b = baselineMs.find(name); b != baselineMs.end()) top = std::max(top, b->second);
  }
  std::vector<double> ticks = niceTicks(0.0, top > 0.0 ? top : 1.0, 4);
  double scaleMax = ticks.back();
  const int labelW = 130, barW = 300, textW = 250, rowH = 26, top0 = 8;
  const int width = labelW + barW + textW, height = top0 + rowH * static_cast<int>(names.size()) + 44;
  auto x = [&](double ms) { return labelW + barW * ms / scaleMax; };
  std::string s = "<svg class=\"costs\" xmlns=\"http://www.w3.org/2000/svg\" width=\"" + std::to_string(width) + "\" height=\"" +
                  std::to_string(height) + "\" viewBox=\"0 0 " + std::to_string(width) + " " + std::to_string(height) +
                  "\" role=\"img\" aria-label=\"median milliseconds per pass\">\n";
  int axisY = top0 + rowH * static_cast<int>(names.size());
  for (double t : ticks) {
    s += "<line class=\"grid\" x1=\"" + num(x(t)) + "\" x2=\"" + num(x(t)) + "\" y1=\"" + std::to_string(top0 - 4) + "\" y2=\"" +
         std::to_string(axisY) + "\"/>";
    s += "<text x=\"" + num(x(t)) + "\" y=\"" + std::to_string(axisY + 14) + "\" font-size=\"11\" fill=\"#5d6678\" text-anchor=\"middle\">" +
         tickLabel(t) + "</text>\n";
  }
  s += "<text x=\"" + num(x(scaleMax / 2)) + "\" y=\"" + std::to_string(axisY + 30) +
       "\" font-size=\"11\" fill=\"#5d6678\" text-anchor=\"middle\">milliseconds per frame</text>\n";
  for (size_t i = 0; i < names.size(); ++i) {
    const PassStats& p = passes.at(names[i]);
    int y = top0 + rowH * static_cast<int>(i);
    double cy = y + rowH / 2.0;
    s += "<g><title>" + esc(names[i]) + ": median " + num(p.medianMs) + " ms over " + std::to_string(p.samplesMs.size()) + " frames</title>";
    s += "<text x=\"" + std::to_string(labelW - 8) + "\" y=\"" + num(cy + 4) + "\" font-size=\"12\" fill=\"#1d2330\" text-anchor=\"end\">" +
         esc(names[i]) + "</text>";
    s += "<rect x=\"" + std::to_string(labelW) + "\" y=\"" + num(cy - 7) + "\" width=\"" + num(std::max(0.5, x(p.medianMs) - labelW)) +
         "\" height=\"14\" rx=\"2\" fill=\"#2f5bd3\"/>";
    if (!p.samplesMs.empty()) {
      auto [lo, hi] = std::minmax_element(p.samplesMs.begin(), p.samplesMs.end());
      s += "<line x1=\"" + num(x(*lo)) + "\" x2=\"" + num(x(*hi)) + "\" y1=\"" + num(cy) + "\" y2=\"" + num(cy) +
           "\" stroke=\"#1d2330\" stroke-width=\"1.2\"/>";
      for (double e : {*lo, *hi})
        s += "<line x1=\"" + num(x(e)) + "\" x2=\"" + num(x(e)) + "\" y1=\"" + num(cy - 4) + "\" y2=\"" + num(cy + 4) +
             "\" stroke=\"#1d2330\" stroke-width=\"1.2\"/>";
    }
    std::string text = num(p.medianMs, "%.3g") + " ms";
    if (auto b = baselineMs.find(names[i]); b != baselineMs.end()) {
      s += "<line x1=\"" + num(x(b->second)) + "\" x2=\"" + num(x(b->second)) + "\" y1=\"" + num(cy - 10) + "\" y2=\"" + num(cy + 10) +
           "\" stroke=\"#e69f00\" stroke-width=\"2.5\" stroke-dasharray=\"3 2\"/>";
      text += "  (baseline " + num(b->second, "%.3g") + " ms";
      if (b->second > 0.0) text += ", " + num(100.0 * (p.medianMs - b->second) / b->second, "%+.1f") + "%";
      text += ")";
    }
    s += "<text x=\"" + std::to_string(labelW + barW + 10) + "\" y=\"" + num(cy + 4) + "\" font-size=\"12\" fill=\"#1d2330\">" + esc(text) +
         "</text></g>\n";
  }
  s += "</svg>";
  return s;
}

std::string lineChart(const Curve& c) {
  double x0 = INFINITY, x1 = -INFINITY, y0 = INFINITY, y1 = -INFINITY;
  for (const CurveSeries& se : c.series)
    for (auto [px, py] : se.points) {
      x0 = std::min(x0, px), x1 = std::max(x1, px);
      y0 = std::min(y0, py), y1 = std::max(y1, py);
    }
  if (!std::isfinite(x0)) return "<p class=\"note\">" + esc(c.name) + ": no points</p>";
  // A quantity that is never negative reads best from zero.
  if (y0 >= 0.0) y0 = 0.0;
  std::vector<double> xt = niceTicks(x0, x1, 6), yt = niceTicks(y0, y1, 5);
  x0 = xt.front(), x1 = xt.back(), y0 = yt.front(), y1 = yt.back();
  const int left = 64, right = 16, topM = 28, bottom = 46, plotW = 480, plotH = 220;
  const int legendH = 18 * static_cast<int>(c.series.size());
  const int width = left + plotW + right, height = topM + plotH + bottom + legendH;
  auto X = [&](double v) { return left + plotW * (v - x0) / (x1 - x0); };
  auto Y = [&](double v) { return topM + plotH * (1.0 - (v - y0) / (y1 - y0)); };
  std::string s = "<svg class=\"curve\" xmlns=\"http://www.w3.org/2000/svg\" width=\"" + std::to_string(width) + "\" height=\"" +
                  std::to_string(height) + "\" viewBox=\"0 0 " + std::to_string(width) + " " + std::to_string(height) +
                  "\" role=\"img\" aria-label=\"" + esc(c.name) + "\">\n";
  s += "<text x=\"" + std::to_string(left) + "\" y=\"16\" font-size=\"13\" font-weight=\"600\" fill=\"#1d2330\">" + esc(c.name) + "</text>\n";
  for (double t : xt) {
    s += "<line class=\"grid\" x1=\"" + num(X(t)) + "\" x2=\"" + num(X(t)) + "\" y1=\"" + std::to_string(topM) + "\" y2=\"" +
         std::to_string(topM + plotH) + "\"/>";
    s += "<text x=\"" + num(X(t)) + "\" y=\"" + std::to_string(topM + plotH + 15) + "\" font-size=\"11\" fill=\"#5d6678\" text-anchor=\"middle\">" +
         tickLabel(t) + "</text>\n";
  }
  for (double t : yt) {
    s += "<line class=\"grid\" x1=\"" + std::to_string(left) + "\" x2=\"" + std::to_string(left + plotW) + "\" y1=\"" + num(Y(t)) +
         "\" y2=\"" + num(Y(t)) + "\"/>";
    s += "<text x=\"" + std::to_string(left - 6) + "\" y=\"" + num(Y(t) + 4) + "\" font-size=\"11\" fill=\"#5d6678\" text-anchor=\"end\">" +
         tickLabel(t) + "</text>\n";
  }
  s += "<line class=\"axis\" x1=\"" + std::to_string(left) + "\" x2=\"" + std::to_string(left) + "\" y1=\"" + std::to_string(topM) +
       "\" y2=\"" + std::to_string(topM + plotH) + "\"/>";
  s += "<line class=\"axis\" x1=\"" + std::to_string(left) + "\" x2=\"" + std::to_string(left + plotW) + "\" y1=\"" +
       std::to_string(topM + plotH) + "\" y2=\"" + std::to_string(topM + plotH) + "\"/>\n";
  s += "<text x=\"" + std::to_string(left + plotW / 2) + "\" y=\"" + std::to_string(topM + plotH + 32) +
       "\" font-size=\"12\" fill=\"#1d2330\" text-anchor=\"middle\">" + esc(c.xLabel) + "</text>\n";
  s += "<text transform=\"translate(14 " + std::to_string(topM + plotH / 2) + ") rotate(-90)\" font-size=\"12\" fill=\"#1d2330\" text-anchor=\"middle\">" +
       esc(c.yLabel) + "</text>\n";
  for (size_t i = 0; i < c.series.size(); ++i) {
    const CurveSeries& se = c.series[i];
    std::vector<std::pair<double, double>> pts = se.points;
    std::stable_sort(pts.begin(), pts.end());
    std::string points;
    for (auto [px, py] : pts) points += num(X(px)) + "," + num(Y(py)) + " ";
    s += "<g class=\"series\"><title>" + esc(se.label) + "</title><polyline fill=\"none\" stroke=\"" + seriesColour(i) +
         "\" stroke-width=\"2\" points=\"" + points + "\"/>";
    for (auto [px, py] : pts)
      s += "<circle cx=\"" + num(X(px)) + "\" cy=\"" + num(Y(py)) + "\" r=\"3\" fill=\"" + seriesColour(i) + "\"><title>" + esc(se.label) +
           ": " + num(px) + ", " + num(py) + "</title></circle>";
    int ly = topM + plotH + bottom + 18 * static_cast<int>(i);
    s += "<rect x=\"" + std::to_string(left) + "\" y=\"" + std::to_string(ly - 4) + "\" width=\"14\" height=\"3\" fill=\"" + seriesColour(i) +
         "\"/><text x=\"" + std::to_string(left + 20) + "\" y=\"" + std::to_string(ly) + "\" font-size=\"12\" fill=\"#1d2330\">" +
         esc(se.label) + "</text></g>\n";
  }
  s += "</svg>";
  return s;
}

}  // namespace sb::svg
