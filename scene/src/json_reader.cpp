#include "json_reader.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace sb::detail {

std::string childPath(const std::string& parent, std::string_view key) {
  return parent.empty() ? std::string(key) : parent + "." + std::string(key);
}

Node Node::child(std::string_view key) const {
  std::vector<Layer> out;
  for (const Layer& l : mLayers) {
    if (!l.value->is_object()) break;
    auto it = l.value->find(key);
    if (it == l.value->end()) continue;
    if (!it->is_object()) {
      // A non-object value hides whatever the layers below hold; below an object it is hidden.
      if (out.empty()) out.push_back({&*it, childPath(l.path, key)});
      break;
    }
    out.push_back({&*it, childPath(l.path, key)});
  }
  if (out.empty()) return absent(childPath(path(), key));
  return Node(std::move(out));
}

Node Node::element(size_t index) const {
  if (missing() || !value().is_array() || index >= value().size()) return absent(path() + "[" + std::to_string(index) + "]");
  return Node::single(value()[index], path() + "[" + std::to_string(index) + "]");
}

std::string describe(const Json& v) {
  std::string s;
  switch (v.type()) {
    case Json::value_t::object: return "an object";
    case Json::value_t::array: return "an array of " + std::to_string(v.size());
    case Json::value_t::null: return "null";
    default: s = v.dump(); break;
  }
  if (s.size() > 40) s = s.substr(0, 37) + "...";
  return s;
}

static std::string fmt(double v) {
  std::ostringstream os;
  os << v;
  return os.str();
}

static size_t editDistance(std::string_view a, std::string_view b) {
  std::vector<size_t> row(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (size_t i = 1; i <= a.size(); ++i) {
    size_t diag = row[0];
    row[0] = i;
    for (size_t j = 1; j <= b.size(); ++j) {
      size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diag = up;
    }
  }
  return row[b.size()];
}

bool Reader::object(const Node& n, const std::vector<std::string_view>& allowed) {
  if (n.missing()) return false;
  if (!n.value().is_object()) {
    error(n, "expected an object, got " + describe(n.value()));
    return false;
  }
  for (const Layer& l : n.layers()) {
    for (const auto& item : l.value->items()) {
      const std::string& key = item.key();  // not a structured binding: clang 14 cannot capture one
      if (std::find(allowed.begin(), allowed.end(), key) != allowed.end()) continue;
      std::string msg = "unknown key \"" + key + "\"";
      auto best = std::min_element(allowed.begin(), allowed.end(), [&](std::string_view a, std::string_view b) {
        return editDistance(key, a) < editDistance(key, b);
      });
      if (best != allowed.end() && editDistance(key, *best) <= 2) msg += " (did you mean \"" + std::string(*best) + "\"?)";
      std::string expected;
      for (std::string_view a : allowed) expected += (expected.empty() ? "" : ", ") + std::string(a);
      error(childPath(l.path, key), msg + "; expected one of: " + expected);
    }
  }
  return true;
}

bool Reader::array(const Node& n, size_t minSize, size_t maxSize) {
  if (n.missing()) return false;
  if (!n.value().is_array()) {
    error(n, "expected an array, got " + describe(n.value()));
    return false;
  }
  size_t size = n.value().size();
  if (size < minSize || size > maxSize) {
    std::string want = minSize == maxSize ? std::to_string(minSize)
                       : maxSize == SIZE_MAX ? "at least " + std::to_string(minSize)
                                            : std::to_string(minSize) + " to " + std::to_string(maxSize);
    error(n, "expected an array of " + want + " elements, got " + std::to_string(size));
    return false;
  }
  return true;
}

bool Reader::finiteNumber(const Node& n, double lo, double hi, double& out) {
  const Json& v = n.value();
  if (!v.is_number()) {
    error(n, "expected a number in [" + fmt(lo) + ", " + fmt(hi) + "], got " + describe(v));
    return false;
  }
  double d = v.get<double>();
  if (!std::isfinite(d) || d < lo || d > hi) {
    error(n, "expected a number in [" + fmt(lo) + ", " + fmt(hi) + "], got " + (std::isfinite(d) ? fmt(d) : "a non-finite number"));
    return false;
  }
  out = d;
  return true;
}

double Reader::number(const Node& parent, std::string_view key, double def, double lo, double hi, bool required) {
  Node n = parent.child(key);
  if (n.missing()) {
    if (required) error(childPath(parent.path(), key), "missing required number");
    return def;
  }
  double out = def;
  finiteNumber(n, lo, hi, out);
  return out;
}

uint32_t Reader::integer(const Node& parent, std::string_view key, uint32_t def, uint32_t lo, uint32_t hi,
                         bool required) {
  Node n = parent.child(key);
  if (n.missing()) {
    if (required) error(childPath(parent.path(), key), "missing required integer");
    return def;
  }
  const Json& v = n.value();
  bool isInt = v.is_number_integer() || (v.is_number_float() && std::isfinite(v.get<double>()) &&
                                         std::floor(v.get<double>()) == v.get<double>());
  double d = v.is_number() ? v.get<double>() : 0.0;
  if (!isInt || d < lo || d > hi) {
    error(n, "expected an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "], got " + describe(v));
    return def;
  }
  return static_cast<uint32_t>(d);
}

int64_t Reader::signedInteger(const Node& parent, std::string_view key, int64_t def, int64_t lo, int64_t hi) {
  Node n = parent.child(key);
  if (n.missing()) return def;
  const Json& v = n.value();
  if (!v.is_number_integer() || v.get<int64_t>() < lo || v.get<int64_t>() > hi) {
    error(n, "expected an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "], got " + describe(v));
    return def;
  }
  return v.get<int64_t>();
}

bool Reader::boolean(const Node& parent, std::string_view key, bool def) {
  Node n = parent.child(key);
  if (n.missing()) return def;
  if (!n.value().is_boolean()) {
    error(n, "expected true or false, got " + describe(n.value()));
    return def;
  }
  return n.value().get<bool>();
}

std::string Reader::string(const Node& parent, std::string_view key, std::string def, bool required) {
  Node n = parent.child(key);
  if (n.missing()) {
    if (required) error(childPath(parent.path(), key), "missing required string");
    return def;
  }
  if (!n.value().is_string()) {
    error(n, "expected a string, got " + describe(n.value()));
    return def;
  }
  auto s = n.value().get<std::string>();
  if (required && s.empty()) error(n, "expected a non-empty string");
  return s;
}

std::vector<double> Reader::numbers(const Node& n, size_t minSize, size_t maxSize, double lo, double hi) {
  std::vector<double> out;
  if (!array(n, minSize, maxSize)) return out;
  bool ok = true;
  for (size_t i = 0; i < n.value().size(); ++i) {
    double d = 0.0;
    ok = finiteNumber(n.element(i), lo, hi, d) && ok;
    out.push_back(d);
  }
  if (!ok) out.clear();
  return out;
}

glm::vec3 Reader::vec3(const Node& parent, std::string_view key, glm::vec3 def, bool required) {
  Node n = parent.child(key);
  if (n.missing()) {
    if (required) error(childPath(parent.path(), key), "missing required [x, y, z]");
    return def;
  }
  constexpr double kLimit = 1e9;  // larger coordinates lose all float precision
  std::vector<double> v = numbers(n, 3, 3, -kLimit, kLimit);
  if (v.size() != 3) return def;
  return {static_cast<float>(v[0]), static_cast<float>(v[1]), static_cast<float>(v[2])};
}

glm::vec3 Reader::direction(const Node& parent, std::string_view key, glm::vec3 def, bool required) {
  size_t before = mDiag.items().size();
  glm::vec3 v = vec3(parent, key, def, required);
  if (mDiag.items().size() != before) return def;
  if (glm::length(v) < 1e-6f) {
    error(parent.child(key), "expected a non-zero direction");
    return def;
  }
  return unitLength(v);
}

// Already-unit vectors are kept bit for bit, so a resolved scenario written back parses to itself.
glm::vec3 unitLength(glm::vec3 v) {
  float len = glm::length(v);
  return std::abs(len - 1.0f) <= 1e-6f ? v : v / len;
}

glm::vec3 orthogonalTo(glm::vec3 v, glm::vec3 axis) {
  float d = glm::dot(v, axis);
  return std::abs(d) <= 1e-6f ? v : unitLength(v - d * axis);
}

}  // namespace sb::detail
