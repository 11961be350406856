// report.html from the sample results: what a person must find in it, and that it fetches nothing.
// (The browser test, reports/tests/browser_report_test.sh, checks that it renders and flips.)
#include "sample_results.h"

#include "shadowbench/reports/report_html.h"

#include <gtest/gtest.h>

#include <regex>

namespace sb {
namespace {

std::string html(std::vector<ScenarioResult> results = sampleResults(), const HtmlOptions& o = {"out/smoke", "shadowbench", ""}) {
  return reportHtml(sampleRun(), results, o);
}

size_t count(const std::string& s, const std::string& what) {
  size_t n = 0;
  for (size_t at = s.find(what); at != std::string::npos; at = s.find(what, at + 1)) ++n;
  return n;
}

TEST(ReportHtml, SummaryComesFirstAndFailuresBeforePasses) {
  std::string h = html();
  size_t summary = h.find("id=\"summary\""), weak = h.find("id=\"s-smoke-weak-control\""), err = h.find("id=\"s-smoke-broken-asset\""),
         pass = h.find("id=\"s-smoke-jitter-flicker\"");
  ASSERT_NE(summary, std::string::npos);
  ASSERT_NE(pass, std::string::npos);
  EXPECT_LT(summary, weak);
  EXPECT_LT(weak, err);
  EXPECT_LT(err, pass);
  EXPECT_NE(h.find("<title>shadowbench: 2 of 3 scenarios need a look</title>"), std::string::npos);
}

TEST(ReportHtml, FailingGatesShowValueAndThreshold) {
  auto results = sampleResults();
  results[1].gates[0].verdict = Verdict::Fail;
  results[1].gates[0].value = MetricValue::of(0.04);
  std::string h = html(results);
  EXPECT_NE(h.find("<b>flicker</b>: <span class=\"mono\">0.04, needs &lt;= 0.01</span>"), std::string::npos);
  EXPECT_NE(h.find("passed: gate lost its power"), std::string::npos);
  EXPECT_NE(h.find("fails as it should"), std::string::npos);
}

TEST(ReportHtml, PrintsTheCommandsThatRerunAndBless) {
  std::string h = html();
  EXPECT_NE(h.find("<code>shadowbench run suites/smoke.json --scenario jitter-flicker</code>"), std::string::npos);
  EXPECT_NE(h.find("<code>shadowbench bless out/smoke --scenario jitter-flicker --why &apos;REASON&apos;</code>"), std::string::npos);
  // Nothing was measured in an errored scenario: nothing to bless.
  EXPECT_EQ(h.find("--scenario broken-asset --why"), std::string::npos);
  ScenarioResult odd = sampleResults()[0];
  odd.name = "it's spaced";
  EXPECT_EQ(blessCommand(odd, {"out/my run", "build/shadowbench", "base lines"}),
            "build/shadowbench bless 'out/my run' --scenario 'it'\\''s spaced' --baseline 'base lines' --why 'REASON'");
  EXPECT_EQ(rerunCommand(odd, {"out", "shadowbench", ""}), "shadowbench run suites/smoke.json --scenario 'it'\\''s spaced'");
}

TEST(ReportHtml, ShowsTheBaselineBesideTheRun) {
  std::string h = html();
  // Gate value 0.002 against the baseline's 0.0025.
  EXPECT_NE(h.find("<td class=\"num\">0.002</td><td class=\"num\">0.0025 <span class=\"note\">(-20.0%)</span></td>"), std::string::npos);
  EXPECT_NE(h.find("(baseline 1.4 ms, +7.1%)"), std::string::npos);  // cost bars: median 1.5 against 1.4
  EXPECT_NE(h.find("Baseline blessed by ci-bot at 2026-12-12T10:00:00Z"), std::string::npos);
  EXPECT_NE(h.find("No baseline for this scenario"), std::string::npos);  // weak-control has none
}

TEST(ReportHtml, ImagesFlipControlAndHeatMapLegend) {
  std::string h = html();
  EXPECT_NE(h.find("<img class=\"flip-a\" src=\"smoke/jitter-flicker/renderer.png\""), std::string::npos);
  EXPECT_NE(h.find("<img class=\"flip-b\" src=\"smoke/jitter-flicker/reference.png\""), std::string::npos);
  EXPECT_NE(h.find("data-expect-flips=\"2\""), std::string::npos);  // the two measured scenarios
  EXPECT_NE(h.find("absolute scale 0 to 1 (not normalised per image)"), std::string::npos);
  EXPECT_NE(h.find("#000004 0%"), std::string::npos);    // magma's first entry
  EXPECT_NE(h.find("#fcfdbf 100%"), std::string::npos);  // and its last
}

TEST(ReportHtml, ShadowMapsSideBySideWithTheRaysPerRegion) {
  std::vector<ScenarioResult> results = sampleResults();
  EXPECT_EQ(html(results).find("Shadow maps beside ray tracing"), std::string::npos);  // none renders them
  ScenarioResult& r = results[0];
  r.images["shadowmap"] = "smoke/jitter-flicker/shadowmap.png";
  r.images["shadowmap_difference"] = "smoke/jitter-flicker/shadowmap_difference.png";
  r.metrics["rmse/shadowmap/penumbra/light0"] = MetricValue::of(0.0731);
  r.metrics["rmse/visibility/penumbra/light0"] = MetricValue::of(0.31);
  std::string h = html(results);
  EXPECT_NE(h.find("Shadow maps beside ray tracing (light 0)"), std::string::npos);
  EXPECT_NE(h.find("src=\"smoke/jitter-flicker/shadowmap_difference.png\""), std::string::npos);
  EXPECT_NE(h.find("<tr><td>penumbra</td><td class=\"num\">0.31</td><td class=\"num\">0.0731</td></tr>"), std::string::npos);
  EXPECT_NE(h.find("<th>RMSE: shadow maps</th>"), std::string::npos);
}

// With the hybrid, visibility is the blend: the rays get their own column, the band's regions their
// rows, and the hybrid is compared with each technique.
TEST(ReportHtml, TheHybridBesideBothTechniquesInTheBandsRegions) {
  std::vector<ScenarioResult> results = sampleResults();
  ScenarioResult& r = results[0];
  r.images["shadowmap"] = "smoke/jitter-flicker/shadowmap.png";
  r.metrics["rmse/raytraced/all/light0"] = MetricValue::of(0.2);
  r.metrics["rmse/visibility/before_blend/light0"] = MetricValue::of(0.21);
  r.metrics["rmse/raytraced/before_blend/light0"] = MetricValue::of(0.21);
  r.metrics["rmse/shadowmap/before_blend/light0"] = MetricValue::of(0.35);
  r.metrics["rmse/visibility-against-raytraced/before_blend/light0"] = MetricValue::of(0.0);
  r.metrics["rmse/visibility-against-shadowmap/before_blend/light0"] = MetricValue::of(0.13);
  r.metrics["blend_seam/visibility/all/light0"] = MetricValue::of(0.142);
  std::string h = html(results);
  EXPECT_NE(h.find("<th>RMSE: hybrid, per frame</th><th>RMSE: ray traced, per frame</th>"), std::string::npos);
  EXPECT_NE(h.find("<tr><td>before_blend</td><td class=\"num\">0.21</td><td class=\"num\">0.21</td><td class=\"num\">0.35</td>"
                   "<td class=\"num\">0</td><td class=\"num\">0.13</td></tr>"),
            std::string::npos);
  EXPECT_NE(h.find("between neighbouring eighths of the band (1/8 for a linear blend, 1 for a switch at one depth): 0.142"), std::string::npos);
}

TEST(ReportHtml, CurvesRenderAsLineChartsOnlyWhereAScenarioHasThem) {
  std::string h = html();
  EXPECT_EQ(count(h, "<svg class=\"curve\""), 1u);
  std::string curve = h.substr(h.find("<svg class=\"curve\""));
  curve = curve.substr(0, curve.find("</svg>"));
  EXPECT_EQ(count(curve, "<polyline"), 2u);
  EXPECT_EQ(count(curve, "<circle"), 6u);
  EXPECT_NE(curve.find(">rays per pixel</text>"), std::string::npos);
  EXPECT_NE(curve.find(">adaptive</text>"), std::string::npos);
}

TEST(ReportHtml, SelfContainedWithNothingFetched) {
  std::string h = html();
  EXPECT_EQ(h.find("{{"), std::string::npos);
  EXPECT_EQ(h.find("<link"), std::string::npos);
  EXPECT_EQ(h.find("@import"), std::string::npos);
  EXPECT_EQ(h.find("url("), std::string::npos);
  // The only absolute URL is the SVG namespace, which is a name, not a fetch.
  std::regex absolute(R"((src|href)\s*=\s*["']?(https?:|//))");
  EXPECT_FALSE(std::regex_search(h, absolute));
  EXPECT_NE(h.find("<style>"), std::string::npos);
  EXPECT_NE(h.find("function sbSelfTest"), std::string::npos);
}

TEST(ReportHtml, ErrorsAreEscaped) {
  std::string h = html();
  EXPECT_NE(h.find("cannot read &lt;file&gt; &amp; &quot;quotes&quot;"), std::string::npos);
  EXPECT_EQ(h.find("<file>"), std::string::npos);
}

TEST(ReportHtml, TemplateFillingRefusesUnknownAndUnusedNames) {
  EXPECT_EQ(fillTemplate("a {{x}} b {{y}}", {{"x", "1"}, {"y", "{{z}}"}}), "a 1 b {{z}}");
  EXPECT_THROW(fillTemplate("a {{x}}", {}), std::invalid_argument);
  EXPECT_THROW(fillTemplate("a", {{"x", "1"}}), std::invalid_argument);
  EXPECT_THROW(fillTemplate("a {{x", {{"x", "1"}}), std::invalid_argument);
}

TEST(ReportHtml, AnEmptyRunStillRenders) {
  std::string h = reportHtml(sampleRun(), {});
  EXPECT_NE(h.find("No scenario has finished yet."), std::string::npos);
}

}  // namespace
}  // namespace sb
