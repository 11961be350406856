// The reference cache key: the result-changing parts of the scenario, the bytes of its assets, and
// the hash of the reference's code, hashed together; in matched mode also the frame, the renderer's normal offset and
// the bytes of the G-buffer.
#include "shadowbench/reference/reference_cache.h"

#include "content_hash.h"

#include "shadowbench/vocabulary/diagnostics.h"
#include "shadowbench/scene/suite_parser.h"

#include <cstring>
#include <set>

namespace sb::reference {

namespace fs = std::filesystem;

namespace {

// glTF URIs are percent-encoded (glTF 2.0, 2.8).
std::string decodeUri(const std::string& uri) {
  std::string out;
  for (size_t i = 0; i < uri.size(); ++i) {
    if (uri[i] == '%' && i + 2 < uri.size()) {
      out += static_cast<char>(std::stoi(uri.substr(i + 1, 2), nullptr, 16));
      i += 2;
    } else {
      out += uri[i];
    }
  }
  return out;
}

// The JSON of a .gltf, or of a .glb's first chunk (header 12 bytes, then chunk length and type).
nlohmann::json gltfJson(const fs::path& file, const std::string& bytes) {
  if (bytes.size() >= 20 && bytes.compare(0, 4, "glTF") == 0) {
    uint32_t length = 0;
    std::memcpy(&length, bytes.data() + 12, sizeof length);
    if (20 + static_cast<size_t>(length) > bytes.size()) throw InputError(file.string(), "", "truncated GLB file");
    return nlohmann::json::parse(bytes.substr(20, length));
  }
  return nlohmann::json::parse(bytes);
}

// The files a glTF reads besides itself: buffers and images given by URI (data: URIs are in its bytes).
std::set<fs::path> gltfDependencies(const fs::path& file, const std::string& bytes) {
  std::set<fs::path> out;
  nlohmann::json j;
  try {
    j = gltfJson(file, bytes);
  } catch (const nlohmann::json::exception& e) {
    throw InputError(file.string(), "", std::string("not a glTF file: ") + e.what());
  }
  for (const char* section : {"buffers", "images"}) {
    if (!j.contains(section) || !j[section].is_array()) continue;
    for (const auto& item : j[section]) {
      if (!item.contains("uri") || !item["uri"].is_string()) continue;
      const std::string uri = item["uri"].get<std::string>();
      if (uri.rfind("data:", 0) == 0) continue;
      out.insert(file.parent_path() / decodeUri(uri));
    }
  }
  return out;
}

void addFile(nlohmann::ordered_json& assets, const fs::path& file) {
  assets.push_back({{"file", file.filename().string()}, {"hash", hashFile(file)}});
}

}  // namespace

std::string referenceKey(const Scenario& scenario) {
  const nlohmann::ordered_json all = toJson(scenario);
  nlohmann::ordered_json key;
  key["reference_code"] = std::string(referenceCodeHash());
  for (const char* field : {"resolution", "camera", "lights", "geometry", "reference"}) key[field] = all.at(field);
  nlohmann::ordered_json times = nlohmann::ordered_json::array();
  for (uint32_t k : referenceFrames(scenario)) times.push_back({k, scenario.timeOfFrame(k)});
  key["frame_times"] = times;
  // Assets by content, in the order the geometry lists them, so a changed byte anywhere changes the key.
  nlohmann::ordered_json assets = nlohmann::ordered_json::array();
  for (const GeometrySpec& g : scenario.geometry) {
    if (!g.gltfResolved.empty()) {
      const std::string bytes = readFileBytes(g.gltfResolved);
      assets.push_back({{"file", g.gltfResolved.filename().string()}, {"hash", hashBytes(bytes)}});
      for (const fs::path& dependency : gltfDependencies(g.gltfResolved, bytes)) addFile(assets, dependency);
    }
    if (g.material && !g.material->textureResolved.empty()) addFile(assets, g.material->textureResolved);
  }
  key["assets"] = assets;
  return hashBytes(key.dump());
}

namespace {

template <class T>
void appendBytes(std::string& bytes, const std::vector<T>& values) {
  bytes.append(reinterpret_cast<const char*>(values.data()), values.size() * sizeof(T));
}

}  // namespace

std::string matchedReferenceKey(const Scenario& scenario, uint32_t frame, const MatchedGBuffer& gbuffer) {
  // Every byte, not a rounded summary: a G-buffer one ulp away gives other origins.
  std::string bytes = std::to_string(gbuffer.width) + "x" + std::to_string(gbuffer.height) + ";";
  appendBytes(bytes, gbuffer.coverage);
  appendBytes(bytes, gbuffer.depth);
  appendBytes(bytes, gbuffer.position);
  appendBytes(bytes, gbuffer.normal);
  nlohmann::ordered_json key;
  key["scenario"] = referenceKey(scenario);
  key["frame"] = frame;
  key["normal_offset"] = scenario.renderer.normalOffset;  // matched mode's origins use it
  key["gbuffer"] = hashBytes(bytes);
  return hashBytes(key.dump());
}

}  // namespace sb::reference
