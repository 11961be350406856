#include "shadowbench/reports/junit.h"

#include <cstdio>
#include <map>
#include <sstream>

namespace sb {

std::string xmlEscape(std::string_view s) {
  std::string out;
  out.reserve(s.size());
  for (char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&apos;"; break;
      default:
        // XML 1.0 forbids most control characters even escaped.
        if (static_cast<unsigned char>(c) < 0x20 && c != '\n' && c != '\t' && c != '\r') out += ' ';
        else out += c;
    }
  }
  return out;
}

namespace {

struct Case {
  std::string classname, name;
  double seconds = 0.0;
  std::string kind;  // "", "failure", "error", "skipped"
  std::string message, detail;
};

std::string num(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.6g", v);
  return b;
}

// Seconds as the Jenkins/Ant schema's `time` pattern allows: digits and a decimal point, never an
// exponent (%g would write 1e-05, which the schema rejects) and never negative.
std::string seconds(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.3f", v > 0.0 ? v : 0.0);
  return b;
}

std::string gateDetail(const GateResult& g) {
  return "metric " + g.metric + ": value " + (g.value.value ? num(*g.value.value) : "null (" + g.value.note + ")") + ", " +
         g.comparison + " " + num(g.threshold) + "\n" + g.reason;
}

Case gateCase(const std::string& cls, const std::string& prefix, const GateResult& g) {
  Case c{cls, prefix + g.name, 0.0, "", "", ""};
  if (g.verdict == Verdict::Fail) c.kind = "failure";
  if (g.verdict == Verdict::Inconclusive || g.verdict == Verdict::Skipped) c.kind = "skipped";
  c.message = g.reason;
  c.detail = gateDetail(g);
  return c;
}

}  // namespace

std::string junitXml(const std::vector<ScenarioResult>& results) {
  std::map<std::string, std::vector<Case>> suites;
  std::vector<std::string> order;
  for (const ScenarioResult& r : results) {
    if (!suites.count(r.suite)) order.push_back(r.suite);
    std::vector<Case>& cases = suites[r.suite];
    std::string cls = r.suite + "." + r.name;
    Case sc{cls, "scenario", r.seconds, "", "", ""};
    if (r.status == Status::Error) sc = {cls, "scenario", r.seconds, "error", r.error, r.error};
    else if (r.status == Status::Fail) sc = {cls, "scenario", r.seconds, "failure", "a gate failed or a control passed", ""};
    else if (r.status == Status::Inconclusive) sc = {cls, "scenario", r.seconds, "skipped", "inconclusive after reruns", ""};
    cases.push_back(sc);
    for (const GateResult& g : r.gates) cases.push_back(gateCase(cls, "gate ", g));
    for (const ControlResult& k : r.controls) {
      Case c{cls, "control " + k.name, 0.0, "", "", ""};
      if (k.verdict == ControlVerdict::Passed) {
        c.kind = "failure";
        c.message = "control " + k.name + " passed its gates: the gate lost its power (" + k.description + ")";
      } else if (k.verdict == ControlVerdict::Error) {
        c.kind = "error";
        c.message = k.error;
      } else if (k.verdict == ControlVerdict::Inconclusive) {
        c.kind = "skipped";
        c.message = "control inconclusive";
      }
      for (const GateResult& g : k.gates) c.detail += gateDetail(g) + "\n";
      cases.push_back(c);
    }
  }
  std::ostringstream os;
  size_t total = 0, failures = 0, errors = 0;
  double time = 0.0;
  for (const auto& [name, cases] : suites) {
    for (const Case& c : cases) {
      ++total;
      failures += c.kind == "failure";
      errors += c.kind == "error";
      time += c.seconds;
    }
  }
  // <testsuites> has no `skipped` in the Jenkins/Ant schema (reports/tests/data/junit-jenkins.xsd);
  // each <testsuite> carries its own.
  os << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  os << "<testsuites name=\"shadowbench\" tests=\"" << total << "\" failures=\"" << failures << "\" errors=\"" << errors
     << "\" time=\"" << seconds(time) << "\">\n";
  for (const std::string& name : order) {
    const std::vector<Case>& cases = suites[name];
    size_t f = 0, e = 0, s = 0;
    double t = 0.0;
    for (const Case& c : cases) {
      f += c.kind == "failure";
      e += c.kind == "error";
      s += c.kind == "skipped";
      t += c.seconds;
    }
    os << "  <testsuite name=\"" << xmlEscape(name) << "\" tests=\"" << cases.size() << "\" failures=\"" << f << "\" errors=\"" << e
       << "\" skipped=\"" << s << "\" time=\"" << seconds(t) << "\">\n";
    for (const Case& c : cases) {
      os << "    <testcase classname=\"" << xmlEscape(c.classname) << "\" name=\"" << xmlEscape(c.name) << "\" time=\"" << seconds(c.seconds)
         << "\"";
      if (c.kind.empty()) {
        os << "/>\n";
        continue;
      }
      os << ">\n      <" << c.kind << " message=\"" << xmlEscape(c.message) << "\"";
      if (c.kind == "skipped") os << "/>\n";
      else os << ">" << xmlEscape(c.detail) << "</" << c.kind << ">\n";
      os << "    </testcase>\n";
    }
    os << "  </testsuite>\n";
  }
  os << "</testsuites>\n";
  return os.str();
}

}  // namespace sb
