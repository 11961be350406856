#pragma once
// Typed reading of suite JSON with every error collected, not just the first.
//
// A Node is a field seen through layers: a known_bad patch over a scenario over the suite's
// defaults. Objects merge key by key down the layers; any other value comes from the top layer that
// has it. Each error names the path of the layer that supplied the offending value, so a mistake in
// `defaults` is reported there and not once per scenario.
#include "shadowbench/vocabulary/diagnostics.h"
#include "shadowbench/vocabulary/names.h"
#include "shadowbench/scene/math.h"

#include <nlohmann/json.hpp>

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace sb::detail {

using Json = nlohmann::ordered_json;

struct Layer {
  const Json* value;
  std::string path;
};

class Node {
 public:
  Node() = default;
  explicit Node(std::vector<Layer> layers) : mLayers(std::move(layers)) {}
  static Node single(const Json& v, std::string path) { return Node({{&v, std::move(path)}}); }
  // A key no layer holds, known by the path it would have, so an error about it (a rule between
  // fields whose default broke it) still names a field.
  static Node absent(std::string path) {
    Node n;
    n.mAbsentPath = std::move(path);
    return n;
  }

  bool missing() const { return mLayers.empty(); }
  const Json& value() const { return *mLayers.front().value; }
  const std::string& path() const { return mLayers.empty() ? mAbsentPath : mLayers.front().path; }
  bool isObject() const { return !missing() && value().is_object(); }
  const std::vector<Layer>& layers() const { return mLayers; }

  Node child(std::string_view key) const;
  Node element(size_t index) const;  // arrays never merge: the top layer's element
  bool has(std::string_view key) const { return !child(key).missing(); }

 private:
  std::vector<Layer> mLayers;
  std::string mAbsentPath;  // where a missing node would be
};

std::string childPath(const std::string& parent, std::string_view key);
std::string describe(const Json& v);  // a short rendering of a value for messages
glm::vec3 unitLength(glm::vec3 v);
glm::vec3 orthogonalTo(glm::vec3 v, glm::vec3 axis);  // v made perpendicular to the unit axis

using sb::EnumName;  // shadowbench/vocabulary/names.h

class Reader {
 public:
  Reader(Diagnostics& diagnostics, std::string file) : mDiag(diagnostics), mFile(std::move(file)) {}

  const std::string& file() const { return mFile; }
  Diagnostics& diagnostics() { return mDiag; }
  void error(const std::string& path, std::string message) { mDiag.error(mFile, path, std::move(message)); }
  void error(const Node& n, std::string message) { error(n.path(), std::move(message)); }

  // Checks the node is an object whose keys (in every layer) are all in `allowed` (a suiteKeys() kind's).
  bool object(const Node& n, const std::vector<std::string_view>& allowed);
  bool array(const Node& n, size_t minSize, size_t maxSize);

  // Field readers: a missing field gives the default (or an error when `required`), a bad one an
  // error and the default.
  double number(const Node& parent, std::string_view key, double def, double lo, double hi, bool required = false);
  uint32_t integer(const Node& parent, std::string_view key, uint32_t def, uint32_t lo, uint32_t hi,
                   bool required = false);
  int64_t signedInteger(const Node& parent, std::string_view key, int64_t def, int64_t lo, int64_t hi);
  bool boolean(const Node& parent, std::string_view key, bool def);
  std::string string(const Node& parent, std::string_view key, std::string def, bool required = false);
  glm::vec3 vec3(const Node& parent, std::string_view key, glm::vec3 def, bool required = false);
  // A unit direction: the vector must not be zero; it is normalised.
  glm::vec3 direction(const Node& parent, std::string_view key, glm::vec3 def, bool required = false);
  std::vector<double> numbers(const Node& n, size_t minSize, size_t maxSize, double lo, double hi);

  // `names`: a range of EnumName<E> (an array here, or a vocabulary table).
  template <class E, class Names>
  E enumeration(const Node& parent, std::string_view key, E def, const Names& names) {
    Node n = parent.child(key);
    if (n.missing()) return def;
    if (n.value().is_string()) {
      auto s = n.value().template get<std::string>();
      for (const auto& e : names)
        if (e.name == s) return e.value;
    }
    std::string expected;
    for (const auto& e : names) expected += (expected.empty() ? "\"" : ", \"") + std::string(e.name) + "\"";
    error(n, "expected one of " + expected + ", got " + describe(n.value()));
    return def;
  }

  bool finiteNumber(const Node& n, double lo, double hi, double& out);

 private:
  Diagnostics& mDiag;
  std::string mFile;
};

}  // namespace sb::detail
