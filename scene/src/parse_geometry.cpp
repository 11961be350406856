// The `geometry` array of a scenario: procedural generators or glTF files, placed, instanced,
// animated, with an optional material override.
#include "shadowbench/scene/gltf.h"
#include "shadowbench/scene/lod.h"
#include "shadowbench/scene/suite_keys.h"
#include "suite_parse_internal.h"

#include <algorithm>
#include <system_error>

namespace sb::detail {

namespace fs = std::filesystem;

const EnumName<MaterialKind> kMaterialKinds[3] = {
    {"opaque", MaterialKind::Opaque}, {"alpha_tested", MaterialKind::AlphaTested}, {"translucent", MaterialKind::Translucent}};

namespace {
constexpr double kMaxCoordinate = 1e7;
constexpr size_t kMaxInstances = 100000;
}  // namespace

Transform parseTransform(ParseContext& c, const Node& n, std::string_view kind) {
  Transform t;
  if (n.missing()) return t;
  const KeyList& keys = suiteKeys(kind);
  if (!n.value().is_object()) {
    c.r.error(n, "expected a transform object, got " + describe(n.value()));
    return t;
  }
  for (const auto& [key, v] : n.value().items()) {
    if (std::find(keys.begin(), keys.end(), key) == keys.end()) {
      c.r.error(childPath(n.path(), key), "unknown key \"" + key + "\"; expected one of: translation, rotation_deg, rotation_quat, scale");
    }
  }
  t.translation = c.r.vec3(n, "translation", t.translation);
  if (n.has("rotation_deg") && n.has("rotation_quat")) {
    c.r.error(n.child("rotation_quat"), "give rotation_deg or rotation_quat, not both");
  }
  if (Node e = n.child("rotation_deg"); !e.missing()) {
    std::vector<double> a = c.r.numbers(e, 3, 3, -360.0, 360.0);
    // Rotations about x, then y, then z (extrinsic), in degrees.
    if (a.size() == 3) t.rotation = glm::quat(glm::radians(glm::vec3(a[0], a[1], a[2])));
  }
  if (Node q = n.child("rotation_quat"); !q.missing()) {
    std::vector<double> a = c.r.numbers(q, 4, 4, -1.0, 1.0);
    if (a.size() == 4) {
      glm::quat r(static_cast<float>(a[3]), static_cast<float>(a[0]), static_cast<float>(a[1]), static_cast<float>(a[2]));
      if (glm::length(r) < 0.99f || glm::length(r) > 1.01f) c.r.error(q, "expected a unit quaternion [x, y, z, w]");
      else t.rotation = r;
    }
  }
  if (Node s = n.child("scale"); !s.missing()) {
    if (s.value().is_number()) {
      double d = 1.0;
      if (c.r.finiteNumber(s, 1e-6, 1e6, d)) t.scale = glm::vec3(static_cast<float>(d));
    } else {
      std::vector<double> a = c.r.numbers(s, 3, 3, 1e-6, 1e6);
      if (a.size() == 3) t.scale = {a[0], a[1], a[2]};
    }
  }
  if (glm::any(glm::greaterThan(glm::abs(t.translation), glm::vec3(kMaxCoordinate)))) {
    c.r.error(n.child("translation"), "translation beyond 1e7 m loses all float precision");
  }
  return t;
}

fs::path resolveAsset(ParseContext& c, const Node& n, const std::string& written) {
  if (written.empty()) {
    c.r.error(n, "expected a path to a file, got an empty string");
    return {};
  }
  fs::path p = fs::path(written).is_absolute() ? fs::path(written) : c.directory / written;
  std::error_code ec;
  fs::path canonical = fs::weakly_canonical(p, ec);
  if (ec) canonical = p.lexically_normal();
  fs::path rel = canonical.lexically_relative(c.root);
  if (rel.empty() || *rel.begin() == "..") {
    c.r.error(n, "path \"" + written + "\" leaves the suite folder " + c.root.string() +
                     " (assets must live inside it, e.g. in suites/assets/)");
    return {};
  }
  if (!fs::is_regular_file(canonical, ec)) {
    c.r.error(n, "file \"" + written + "\" does not exist (looked for " + canonical.string() + ")");
    return {};
  }
  return canonical;
}

namespace {

void parseParams(ParseContext& c, const Node& item, GeometrySpec& g) {
  const GeneratorInfo* info = findGenerator(g.procedural);
  Node gen = item.child("procedural");
  if (!info) {
    std::string names;
    for (const GeneratorInfo& gi : proceduralGenerators()) names += (names.empty() ? "" : ", ") + gi.name;
    c.r.error(gen, "unknown procedural generator \"" + g.procedural + "\"; expected one of: " + names);
    return;
  }
  g.params = defaultParams(*info);
  Node params = item.child("params");
  if (params.missing()) return;
  if (!params.value().is_object()) {
    c.r.error(params, "expected an object of generator parameters, got " + describe(params.value()));
    return;
  }
  for (const auto& item : params.value().items()) {
    const std::string& key = item.key();  // not a structured binding: clang 14 cannot capture one
    auto spec = std::find_if(info->params.begin(), info->params.end(), [&](const ParamSpec& p) { return p.name == key; });
    Node pn = params.child(key);
    if (spec == info->params.end()) {
      std::string names;
      for (const ParamSpec& p : info->params) names += (names.empty() ? "" : ", ") + p.name;
      c.r.error(pn, "unknown parameter \"" + key + "\" of generator " + info->name + "; expected one of: " + names);
      continue;
    }
    double d = spec->defaultValue;
    if (!c.r.finiteNumber(pn, spec->min, spec->max, d)) continue;
    if (spec->integer && d != std::floor(d)) {
      c.r.error(pn, "expected an integer, got " + describe(pn.value()));
      continue;
    }
    g.params[key] = d;
  }
}

MaterialOverride parseMaterial(ParseContext& c, const Node& n) {
  MaterialOverride m;
  c.r.object(n, suiteKeys("geometry.material"));
  if (n.has("kind")) m.kind = c.r.enumeration(n, "kind", MaterialKind::Opaque, kMaterialKinds);
  if (n.has("alpha_cutoff")) m.alphaCutoff = static_cast<float>(c.r.number(n, "alpha_cutoff", 0.5, 0.0, 1.0));
  if (Node bc = n.child("base_color"); !bc.missing()) {
    std::vector<double> v = c.r.numbers(bc, 3, 4, 0.0, 1.0);
    if (v.size() >= 3) m.baseColor = glm::vec4(v[0], v[1], v[2], v.size() == 4 ? v[3] : 1.0);
  }
  if (n.has("texture")) {
    m.texture = c.r.string(n, "texture", "");
    m.textureResolved = resolveAsset(c, n.child("texture"), m.texture);
  }
  return m;
}

AnimationSpec parseAnimation(ParseContext& c, const Node& n, bool isGltf) {
  AnimationSpec a;
  c.r.object(n, suiteKeys("geometry.animation"));
  if (Node rigid = n.child("rigid"); !rigid.missing() && c.r.array(rigid, 2, 10000)) {
    double lastT = -1.0;
    for (size_t i = 0; i < rigid.value().size(); ++i) {
      Node k = rigid.element(i);
      if (!k.isObject()) {
        c.r.error(k, "expected a keyframe object, got " + describe(k.value()));
        continue;
      }
      RigidKey key{c.r.number(k, "t", 0.0, 0.0, 1e6, true), parseTransform(c, k, "geometry.animation.rigid")};
      if (i > 0 && key.t <= lastT) c.r.error(k.child("t"), "keyframe times must increase");
      lastT = key.t;
      a.rigid.push_back(key);
    }
  }
  if (Node w = n.child("vertex_wave"); !w.missing() && c.r.object(w, suiteKeys("geometry.animation.vertex_wave"))) {
    VertexWave wave;
    wave.amplitude = static_cast<float>(c.r.number(w, "amplitude", 0.1, 0.0, 1e3));
    wave.wavelength = static_cast<float>(c.r.number(w, "wavelength", 1.0, 1e-4, 1e6));
    wave.speed = static_cast<float>(c.r.number(w, "speed", 1.0, -1e3, 1e3));
    wave.axis = c.r.direction(w, "axis", wave.axis);
    wave.direction = c.r.direction(w, "direction", wave.direction);
    a.vertexWave = wave;
  }
  if (Node clip = n.child("clip"); !clip.missing()) {
    if (!isGltf) {
      c.r.error(clip, "a clip animates a glTF file's nodes and skins; this item is procedural");
    } else if (c.r.object(clip, suiteKeys("geometry.animation.clip"))) {
      GltfClipSpec s;
      s.clip = c.r.string(clip, "name", "", true);
      s.speed = static_cast<float>(c.r.number(clip, "speed", 1.0, -100.0, 100.0));
      s.loop = c.r.boolean(clip, "loop", true);
      a.gltf = s;
    }
  }
  return a;
}

void checkGltf(ParseContext& c, const Node& item, GeometrySpec& g) {
  if (g.gltfResolved.empty()) return;
  try {
    std::vector<std::string> unsupported = unsupportedRequiredExtensions(g.gltfResolved, g.gltf);
    for (const std::string& ext : unsupported) {
      c.r.error(item.child("gltf"), "\"" + g.gltf + "\" requires extension \"" + ext + "\", which shadowbench does not support");
    }
    if (g.animation.gltf) {
      std::vector<std::string> names = gltfAnimationNames(g.gltfResolved, g.gltf);
      const std::string& want = g.animation.gltf->clip;
      bool found = std::find(names.begin(), names.end(), want) != names.end();
      // At most 9 digits, as loadGltf reads an index: std::stoul throws past 2^64.
      bool isIndex = !want.empty() && want.size() < 10 &&
                     std::all_of(want.begin(), want.end(), [](char ch) { return ch >= '0' && ch <= '9'; }) &&
                     std::stoul(want) < names.size();
      if (!found && !isIndex) {
        std::string list;
        for (const std::string& s : names) list += (list.empty() ? "" : ", ") + s;
        c.r.error(item.child("animation").child("clip").child("name"),
                  "\"" + g.gltf + "\" has no animation \"" + want + "\"; it has: " + (list.empty() ? "none" : list));
      }
    }
  } catch (const InputError& e) {
    for (const Diagnostic& d : e.diagnostics().items()) {
      c.r.error(item.child("gltf"), d.str());
    }
  }
}

}  // namespace

std::vector<GeometrySpec> parseGeometry(ParseContext& c, const Node& n) {
  std::vector<GeometrySpec> out;
  if (!c.r.array(n, 1, 4096)) return out;
  for (size_t i = 0; i < n.value().size(); ++i) {
    Node item = n.element(i);
    if (!c.r.object(item, suiteKeys("geometry"))) continue;
    GeometrySpec g;
    g.where = {c.r.file(), item.path()};
    bool isProcedural = item.has("procedural");
    bool isGltf = item.has("gltf");
    if (isProcedural == isGltf) {
      c.r.error(item, isGltf ? "give \"procedural\" or \"gltf\", not both" : "missing \"procedural\" (a generator name) or \"gltf\" (a file)");
      continue;
    }
    if (isProcedural) {
      g.procedural = c.r.string(item, "procedural", "", true);
      if (!g.procedural.empty()) parseParams(c, item, g);
    } else {
      if (item.has("params")) c.r.error(item.child("params"), "params belong to procedural generators; this item is a glTF file");
      g.gltf = c.r.string(item, "gltf", "", true);
      if (item.child("gltf").value().is_string()) g.gltfResolved = resolveAsset(c, item.child("gltf"), g.gltf);
    }
    g.transform = parseTransform(c, item.child("transform"));
    if (Node inst = item.child("instances"); !inst.missing() && c.r.array(inst, 1, kMaxInstances)) {
      for (size_t k = 0; k < inst.value().size(); ++k) g.instances.push_back(parseTransform(c, inst.element(k)));
    }
    g.lod = c.r.integer(item, "lod", 0, 0, kMaxLod);
    if (Node m = item.child("material"); !m.missing()) g.material = parseMaterial(c, m);
    if (Node a = item.child("animation"); !a.missing()) g.animation = parseAnimation(c, a, isGltf);
    if (isGltf) checkGltf(c, item, g);
    out.push_back(std::move(g));
  }
  return out;
}

}  // namespace sb::detail
