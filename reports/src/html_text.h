#pragma once
// Small text helpers the HTML report's pieces share: escaping, number formatting, shell quoting.
#include "shadowbench/harness/scenario_result.h"
#include "shadowbench/reports/junit.h"

#include <cstdio>
#include <string>
#include <string_view>

namespace sb::html {

// Text and attribute values: the XML escapes are valid HTML5 too.
inline std::string esc(std::string_view s) { return xmlEscape(s); }

// Four significant digits: enough to tell a value from its threshold, short enough to scan.
inline std::string num(double v, const char* format = "%.4g") {
  char b[48];
  std::snprintf(b, sizeof b, format, v);
  return b;
}

inline std::string value(const MetricValue& v) { return v.value ? num(*v.value) : "null"; }

// A word a POSIX shell passes through unchanged: bare when it is safe, else in single quotes.
inline std::string shellWord(std::string_view s) {
  bool safe = !s.empty();
  for (char c : s) safe &= (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || std::string_view("-_./=:,+@%").find(c) != std::string_view::npos;
  if (safe) return std::string(s);
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

inline std::string badge(std::string_view cls, std::string_view text) {
  return "<span class=\"badge " + std::string(cls) + "\">" + esc(text) + "</span>";
}

inline const char* verdictClass(Verdict v) {
  switch (v) {
    case Verdict::Pass: return "pass";
    case Verdict::Fail: return "fail";
    case Verdict::Skipped: return "skipped";
    case Verdict::Inconclusive: break;
  }
  return "inconclusive";
}

// The CSS class and the words for a control's verdict, from the suite's point of view: a control
// that fails its gates is the gate working (pass); one that passes is a failure of the suite.
inline std::pair<const char*, std::string> controlBadge(const ControlResult& c) {
  switch (c.verdict) {
    case ControlVerdict::FailsAsExpected: return {"pass", "fails as it should"};
    case ControlVerdict::Passed: return {"fail", "passed: gate lost its power"};
    case ControlVerdict::Error: return {"error", "error"};
    case ControlVerdict::Inconclusive: break;
  }
  return {"inconclusive", toString(c.verdict)};
}

// An id for an HTML anchor from a suite and scenario name.
inline std::string anchor(const ScenarioResult& r) {
  std::string out = "s-";
  for (char c : r.suite + "-" + r.name) out += ((c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '-') ? c : '_';
  return out;
}

}  // namespace sb::html
