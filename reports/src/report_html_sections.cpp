#include "report_html_sections.h"

#include "html_text.h"
#include "report_svg.h"

#include "shadowbench/image/magma.h"

#include <algorithm>
#include <cstdlib>

namespace sb::html {

namespace {

std::string image(const std::string& src, const std::string& alt, const std::string& cls = "") {
  return "<img" + (cls.empty() ? "" : " class=\"" + cls + "\"") + " src=\"" + esc(src) + "\" alt=\"" + esc(alt) + "\" loading=\"eager\">";
}

std::string figure(const std::string& src, const std::string& caption) {
  return "<figure>" + image(src, caption) + "<figcaption>" + caption + "</figcaption></figure>\n";
}

const std::string* imageOf(const ScenarioResult& r, const std::string& role) {
  auto it = r.images.find(role);
  return it == r.images.end() ? nullptr : &it->second;
}

// The baseline's value of a gate's metric, when the scenario had a baseline with one.
std::optional<double> baselineValue(const ScenarioResult& r, const GateResult& g) {
  if (!r.baseline) return std::nullopt;
  auto it = r.baseline->metrics.find(g.metric);
  if (it == r.baseline->metrics.end()) return std::nullopt;
  return it->second.value;
}

std::string withChange(double v, double base) {
  std::string s = num(base);
  if (base != 0.0) s += " <span class=\"note\">(" + num(100.0 * (v - base) / std::abs(base), "%+.1f") + "%)</span>";
  return s;
}

std::string gatesTable(const ScenarioResult& r) {
  if (r.gates.empty()) return "<p class=\"note\">No gates.</p>\n";
  std::string s = "<table class=\"gates\"><thead><tr><th>gate</th><th>metric</th><th>test</th><th>value</th><th>baseline</th><th>verdict</th><th>reason</th></tr></thead><tbody>\n";
  for (const GateResult& g : r.gates) {
    std::optional<double> base = baselineValue(r, g);
    std::string baseCell = base && g.value.value ? withChange(*g.value.value, *base) : base ? num(*base) : "<span class=\"note\">—</span>";
    std::string test = g.comparison == "baseline" ? "vs baseline, tolerance " + num(g.threshold) : esc(g.comparison) + " " + num(g.threshold);
    s += std::string("<tr") + (g.verdict == Verdict::Fail ? " class=\"row-fail\"" : "") + "><td>" + esc(g.name) + "</td><td class=\"mono\">" +
         esc(g.metric) + "</td><td class=\"num\">" + test + "</td><td class=\"num\">" + value(g.value) + "</td><td class=\"num\">" + baseCell +
         "</td><td>" + badge(verdictClass(g.verdict), toString(g.verdict)) + "</td><td>" + esc(g.reason) + "</td></tr>\n";
  }
  return s + "</tbody></table>\n";
}

std::string controlsTable(const ScenarioResult& r) {
  if (r.controls.empty()) return "";
  std::string s = "<h3>Controls (known-bad variants: each must fail its gates)</h3>\n<table class=\"controls\"><thead><tr><th>control</th><th>what it breaks</th><th>verdict</th><th>gates</th></tr></thead><tbody>\n";
  for (const ControlResult& c : r.controls) {
    auto [cls, words] = controlBadge(c);
    std::string gates;
    for (const GateResult& g : c.gates) {
      // A control's baseline gates compare with this run's healthy scenario: show its value.
      auto healthy = r.metrics.find(g.metric);
      gates += "<div class=\"gate-line\">" + badge(verdictClass(g.verdict), toString(g.verdict)) + " " + esc(g.name) + ": <span class=\"mono\">" +
               value(g.value) + " " + (g.comparison == "baseline" ? "vs healthy run" : esc(g.comparison) + " " + num(g.threshold)) + "</span>" +
               (healthy != r.metrics.end() ? " <span class=\"note\">(healthy run " + value(healthy->second) + ")</span>" : "") + "</div>";
    }
    if (!c.error.empty()) gates += "<div class=\"error-box\">" + esc(c.error) + "</div>";
    s += std::string("<tr") + (std::string(cls) == "pass" ? "" : " class=\"row-fail\"") + "><td>" + esc(c.name) + "</td><td>" + esc(c.description) +
         "</td><td>" + badge(cls, words) + "</td><td>" + gates + "</td></tr>\n";
  }
  return s + "</tbody></table>\n";
}

std::string flipControl(const std::string& renderer, const std::string& reference) {
  return "<figure class=\"flip\" data-showing=\"renderer\">"
         "<div class=\"flip-frame\" tabindex=\"0\" role=\"button\" aria-label=\"flip between renderer and reference\">" +
         image(renderer, "renderer", "flip-a") + image(reference, "reference", "flip-b") +
         "<div class=\"flip-edge\"></div></div>"
         "<input class=\"flip-wipe\" type=\"range\" min=\"0\" max=\"100\" value=\"0\" aria-label=\"wipe from renderer to reference\">"
         "<figcaption><b>Flip</b>: showing <span class=\"flip-label\">renderer</span>. Click the image (or press space) to flip to the reference in the same frame; drag the slider to wipe.</figcaption></figure>\n";
}

std::string legend(double top, const std::string& what) {
  std::string ticks;
  for (int i = 0; i <= 4; ++i) ticks += "<span>" + num(top * i / 4.0, "%.4g") + "</span>";
  return "<div class=\"legend\"><div class=\"ramp\" style=\"background: " + magmaGradient() + "\"></div><div class=\"ticks\">" + ticks +
         "</div><div class=\"what\">" + what + "</div></div>";
}

double scaleOf(const ScenarioResult& r, const std::string& role, double fallback) {
  auto it = r.imageScales.find(role);
  return it == r.imageScales.end() ? fallback : it->second;
}

std::string imagesBlock(const ScenarioResult& r) {
  const std::string* renderer = imageOf(r, "renderer");
  const std::string* reference = imageOf(r, "reference");
  const std::string* difference = imageOf(r, "difference");
  if (!renderer && !reference) return "";
  std::string s = "<h3>Renderer, reference, difference (visibility of light 0)</h3>\n<div class=\"gallery\">\n";
  if (renderer) s += figure(*renderer, "Renderer (Vulkan): one ray per pixel");
  if (reference) s += figure(*reference, "Reference (Embree): ground truth");
  if (difference) s += figure(*difference, "|renderer − reference|, grey, 0 black to 1 white");
  if (renderer && reference) s += flipControl(*renderer, *reference);
  s += "</div>\n";
  std::string heat;
  if (const std::string* flip = imageOf(r, "flip")) {
    double top = scaleOf(r, "flip", 1.0);
    heat += "<figure>" + image(*flip, "FLIP error map") + legend(top, "LDR-FLIP error per pixel, magma, absolute scale 0 to " + num(top) +
                                                               " (not normalised per image)") + "</figure>\n";
  }
  if (const std::string* tstd = imageOf(r, "temporal_std")) {
    double top = scaleOf(r, "temporal_std", 0.5);
    heat += "<figure>" + image(*tstd, "temporal standard deviation") +
            legend(top, "standard deviation of V over the timed frames, in units of V (the fraction of the light seen, 0 to 1); magma, absolute scale 0 to " +
                            num(top) + ", the largest any V in [0, 1] can have") + "</figure>\n";
  }
  if (!heat.empty()) s += "<h3>Heat maps</h3>\n<div class=\"gallery\">\n" + heat + "</div>\n";
  return s;
}

// The talk's comparison where a scenario renders both techniques: the shadow maps' image beside the
// rays', and each technique's error per region (light 0) side by side.
std::string shadowMapBlock(const ScenarioResult& r) {
  const std::string* map = imageOf(r, "shadowmap");
  if (!map) return "";
  std::string s = "<h3>Shadow maps beside ray tracing (light 0)</h3>\n<div class=\"gallery\">\n";
  s += figure(*map, "Shadow maps (cascades, perspective or cube; PCSS)");
  if (const std::string* d = imageOf(r, "shadowmap_difference")) s += figure(*d, "|shadow maps − reference|, grey, 0 black to 1 white");
  s += "</div>\n";
  // Per-frame rays are noisy at one ray a pixel; their mean over a still view's frames (accumulated)
  // is the rays' own error without the noise, where the scenario has it. With the hybrid, visibility is
  // the blend and the rays have their own buffer.
  const bool hybrid = r.metrics.count("rmse/raytraced/all/light0") > 0;
  std::vector<std::pair<std::string, std::string>> columns;
  if (hybrid) columns = {{"visibility", "hybrid, per frame"}, {"raytraced", "ray traced, per frame"}};
  else columns = {{"visibility", "ray traced, per frame"}};
  if (r.metrics.count("rmse/accumulated/all/light0")) columns.push_back({"accumulated", hybrid ? "hybrid, mean of the frames" : "ray traced, mean of the frames"});
  columns.push_back({"shadowmap", "shadow maps"});
  std::vector<std::string> regions = {"all", "lit", "umbra", "penumbra", "depth_edge", "contact"};
  if (hybrid) regions.insert(regions.end(), {"before_blend", "blend", "after_blend"});
  std::string head = "<tr><th>region</th>";
  for (const auto& [buffer, label] : columns) head += "<th>RMSE: " + esc(label) + "</th>";
  if (hybrid) head += "<th>hybrid against the rays</th><th>hybrid against the maps</th>";
  s += "<table class=\"compare\"><thead>" + head + "</tr></thead><tbody>\n";
  auto cell = [&](const std::string& key) {
    auto it = r.metrics.find(key);
    return "<td class=\"num\">" + (it == r.metrics.end() ? std::string("—") : value(it->second)) + "</td>";
  };
  for (const std::string& region : regions) {
    s += "<tr><td>" + region + "</td>";
    for (const auto& [buffer, label] : columns) s += cell("rmse/" + buffer + "/" + region + "/light0");
    if (hybrid) s += cell("rmse/visibility-against-raytraced/" + region + "/light0") + cell("rmse/visibility-against-shadowmap/" + region + "/light0");
    s += "</tr>\n";
  }
  s += "</tbody></table>\n";
  if (hybrid) {
    auto seam = r.metrics.find("blend_seam/visibility/all/light0");
    s += "<p class=\"note\">The hybrid: the rays' visibility before the blend band, the maps' beyond it. blend_seam, the largest change of "
         "the maps' share between neighbouring eighths of the band (1/8 for a linear blend, 1 for a switch at one depth): " +
         (seam == r.metrics.end() ? std::string("—") : value(seam->second)) + ".</p>\n";
  }
  return s + "<p class=\"note\">Pass costs on lavapipe are a software raster against a software BVH: they say "
             "nothing about either technique's cost on a GPU.</p>\n";
}

std::string frameStrip(const ScenarioResult& r) {
  std::vector<std::pair<int, std::string>> frames;
  for (const auto& [role, path] : r.images)
    if (role.rfind("frame_", 0) == 0) frames.emplace_back(std::atoi(role.c_str() + 6), path);
  if (frames.empty()) return "";
  std::sort(frames.begin(), frames.end());
  std::string s = "<h3>Frame strip (renderer's visibility, timed frames)</h3>\n<div class=\"strip\">\n";
  for (const auto& [k, path] : frames) {
    std::string caption = "frame " + std::to_string(k);
    double total = 0.0;
    bool any = false;
    for (const auto& [name, p] : r.passes)
      if (static_cast<size_t>(k) < p.samplesMs.size()) total += p.samplesMs[static_cast<size_t>(k)], any = true;
    if (any) caption += " · " + num(total, "%.3g") + " ms on the GPU";
    s += figure(path, caption);
  }
  return s + "</div>\n";
}

std::string costs(const ScenarioResult& r) {
  if (r.passes.empty()) return "";
  std::map<std::string, double> base;
  if (r.baseline) base = r.baseline->passMedianMs;
  size_t frames = r.passes.begin()->second.samplesMs.size();
  return "<h3>Cost per pass</h3>\n" + svg::costBars(r.passes, base) + "\n<p class=\"note\">Bar: median over " + std::to_string(frames) +
         " timed frames; whisker: fastest to slowest frame" + (base.empty() ? "" : "; dashed orange mark: the baseline's median") + ".</p>\n";
}

std::string baselineNote(const ScenarioResult& r) {
  if (!r.baseline) return "<p class=\"note\">No baseline for this scenario: gates that compare with one are skipped until a run is blessed (their controls are still judged).</p>\n";
  const BaselineValues& b = *r.baseline;
  if (b.fromHistory)
    return "<p class=\"note\">Baseline: the median of the last " + std::to_string(b.historyRuns) +
           " comparable runs in the store (this branch, device and CPU model), the newest <span class=\"mono\">" + esc(b.runId) + "</span>" +
           (b.commit.empty() ? "" : " at commit <span class=\"mono\">" + esc(b.commit.substr(0, 12)) + "</span>") + ".</p>\n";
  return "<p class=\"note\">Baseline blessed by " + esc(b.by.empty() ? "unknown" : b.by) + (b.at.empty() ? "" : " at " + esc(b.at)) +
         (b.commit.empty() ? "" : ", commit <span class=\"mono\">" + esc(b.commit.substr(0, 12)) + "</span>") +
         (b.why.empty() ? "" : ": “" + esc(b.why) + "”") + ".</p>\n";
}

}  // namespace

std::string magmaGradient() {
  std::string s = "linear-gradient(to right";
  for (int i = 0; i <= 16; ++i) {
    std::array<uint8_t, 3> c = magma(static_cast<float>(i) / 16.0f);
    char b[32];
    std::snprintf(b, sizeof b, ", #%02x%02x%02x %d%%", c[0], c[1], c[2], i * 100 / 16);
    s += b;
  }
  return s + ")";
}

bool hasFlip(const ScenarioResult& r) { return r.images.count("renderer") && r.images.count("reference"); }

std::string scenarioSection(const ScenarioResult& r, const HtmlOptions& o) {
  const char* st = toString(r.status);
  std::string s = "<section class=\"card scenario " + std::string(st) + "\" id=\"" + anchor(r) + "\">\n<div class=\"scenario-head\"><h2>" +
                  esc(r.suite) + " / " + esc(r.name) + "</h2>" + badge(st, st) + "<span class=\"note\">" + num(r.seconds, "%.1f") +
                  " s</span><div class=\"desc\">" + esc(r.description) + "</div></div>\n";
  s += "<div class=\"cmd\"><span class=\"note\">rerun</span><code>" + esc(rerunCommand(r, o)) + "</code><button class=\"copy\" type=\"button\">copy</button></div>\n";
  if (r.status != Status::Error)
    s += "<div class=\"cmd\"><span class=\"note\">bless</span><code>" + esc(blessCommand(r, o)) + "</code><button class=\"copy\" type=\"button\">copy</button></div>\n";
  if (r.status == Status::Error) return s + "<h3>Error</h3>\n<div class=\"error-box\">" + esc(r.error) + "</div>\n</section>\n";
  s += "<h3>Gates</h3>\n" + gatesTable(r) + baselineNote(r) + controlsTable(r) + imagesBlock(r) + shadowMapBlock(r) + frameStrip(r) + costs(r);
  if (!r.curves.empty()) {
    s += "<h3>Curves</h3>\n<div class=\"gallery\">\n";
    for (const Curve& c : r.curves) s += svg::lineChart(c) + "\n";
    s += "</div>\n";
  }
  return s + "</section>\n";
}

}  // namespace sb::html
