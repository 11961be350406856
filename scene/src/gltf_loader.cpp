// glTF 2.0 loading through tinygltf: one Mesh per triangle primitive, the default scene's node
// hierarchy as instances (a glTF mesh used by several nodes is one shared Mesh), materials with their
// alpha modes, base colour textures decoded by OpenImageIO, and skins and clips (gltf_animation.cpp).
//
// Not read, because shadows do not depend on them: tangents, vertex colours (so COLOR_0 alpha does not
// enter the alpha test), the other PBR textures, cameras, lights, morph targets, and the sampler's wrap
// and filter modes (both renderers sample nearest with repeat wrap, see Texture).
#include "shadowbench/scene/gltf.h"

#include "gltf_animation.h"
#include "shadowbench/vocabulary/diagnostics.h"

#include "shadowbench/scene/texture_io.h"
#include <nlohmann/json.hpp>

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <fstream>
#include <map>
#include <numeric>
#include <set>

namespace sb {

namespace {

namespace fs = std::filesystem;
using gltf::Source;

// Required extensions a file may list and still load. A required extension means the file is wrong
// without it, so everything else is refused (Draco, meshopt, basisu, DDS, and vendor extensions such
// as AMD_split_roughnessMetallic in Capsaicin's Sponza.gltf):
// - KHR_texture_transform: applied to the base colour UVs at load, the only texture shadowbench reads;
// - KHR_mesh_quantization: integer positions, normals and UVs, which the accessor reader converts;
// - KHR_materials_emissive_strength: shading only, it changes nothing about visibility.
constexpr std::array<std::string_view, 3> kSupportedRequiredExtensions = {
    "KHR_texture_transform", "KHR_mesh_quantization", "KHR_materials_emissive_strength"};

std::string at(const char* array, size_t i) { return std::string(array) + "[" + std::to_string(i) + "]"; }

std::vector<uint8_t> readFile(const fs::path& file, const std::string& displayName) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(displayName, "", "cannot open the file");
  std::vector<uint8_t> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) throw InputError(displayName, "", "cannot read the file");
  return bytes;
}

bool isGlb(const std::vector<uint8_t>& bytes) {
  return bytes.size() >= 4 && std::equal(bytes.begin(), bytes.begin() + 4, "glTF");
}

uint32_t le32(const std::vector<uint8_t>& b, size_t at) {
  return uint32_t(b[at]) | uint32_t(b[at + 1]) << 8 | uint32_t(b[at + 2]) << 16 | uint32_t(b[at + 3]) << 24;
}

// The JSON text: the whole of a .gltf, the first chunk of a .glb.
std::string jsonText(const std::vector<uint8_t>& bytes, const std::string& displayName) {
  if (!isGlb(bytes)) return std::string(bytes.begin(), bytes.end());
  constexpr uint32_t kJsonChunk = 0x4E4F534A;  // "JSON"
  if (bytes.size() < 20 || le32(bytes, 16) != kJsonChunk || 20 + size_t(le32(bytes, 12)) > bytes.size()) {
    throw InputError(displayName, "", "not a valid binary glTF (.glb): no JSON chunk after the header");
  }
  return std::string(bytes.begin() + 20, bytes.begin() + 20 + le32(bytes, 12));
}

nlohmann::json parseJson(const std::string& text, const std::string& displayName) {
  nlohmann::json j = nlohmann::json::parse(text, nullptr, false);
  if (j.is_discarded() || !j.is_object())
    throw InputError(displayName, "", "not a glTF file: the JSON does not parse");
  return j;
}

nlohmann::json readJson(const fs::path& file, const std::string& displayName) {
  return parseJson(jsonText(readFile(file, displayName), displayName), displayName);
}

// URIs in glTF are percent-encoded ("my%20texture.png").
std::string decodeUri(const std::string& uri) {
  std::string out;
  for (size_t i = 0; i < uri.size(); ++i) {
    if (uri[i] == '%' && i + 2 < uri.size() && std::isxdigit(uint8_t(uri[i + 1])) &&
        std::isxdigit(uint8_t(uri[i + 2]))) {
      out += static_cast<char>(std::stoi(uri.substr(i + 1, 2), nullptr, 16));
      i += 2;
    } else {
      out += uri[i];
    }
  }
  return out;
}

bool isDataUri(const std::string& uri) { return uri.rfind("data:", 0) == 0; }

// (index in extensionsRequired, name) of each required extension shadowbench does not support.
std::vector<std::pair<size_t, std::string>> unsupportedRequired(const nlohmann::json& j,
                                                                const std::string& displayName) {
  std::vector<std::pair<size_t, std::string>> out;
  if (!j.contains("extensionsRequired")) return out;
  const nlohmann::json& required = j["extensionsRequired"];
  if (!required.is_array()) throw InputError(displayName, "extensionsRequired", "expected an array of names");
  for (size_t i = 0; i < required.size(); ++i) {
    if (!required[i].is_string())
      throw InputError(displayName, at("extensionsRequired", i), "expected a name");
    std::string name = required[i].get<std::string>();
    if (std::find(kSupportedRequiredExtensions.begin(), kSupportedRequiredExtensions.end(), name) ==
        kSupportedRequiredExtensions.end()) {
      out.emplace_back(i, name);
    }
  }
  return out;
}

// ---- images and materials ----

// What tinygltf's callbacks share: the image files it must not read (OpenImageIO reads the ones a
// material needs), and embedded images (data: URIs, bufferViews) kept encoded for OpenImageIO.
struct ImageContext {
  std::set<std::string> imageFiles;
  std::map<int, std::vector<uint8_t>> embedded;
};

// tinygltf 2.7 hands an image in a bufferView to this callback without checking that the view lies
// within its buffer: the bytes may run past the buffer's end (a heap over-read found by fuzzing,
// docs/reliability.md). Those are left here and copied from the model once their view is checked
// (copyImagesInViews); the bytes of a data: URI are tinygltf's own decoded copy.
bool recordImage(tinygltf::Image* image, const int index, std::string*, std::string*, int, int,
                 const unsigned char* bytes, int size, void* user) {
  auto* ctx = static_cast<ImageContext*>(user);
  if (image->bufferView < 0 && image->uri.empty() && bytes && size > 0) ctx->embedded[index].assign(bytes, bytes + size);
  return true;
}

void copyImagesInViews(const tinygltf::Model& model, const std::string& displayName, ImageContext& images) {
  for (size_t i = 0; i < model.images.size(); ++i) {
    const int view = model.images[i].bufferView;
    if (view < 0) continue;
    if (static_cast<size_t>(view) >= model.bufferViews.size()) {
      throw InputError(displayName, at("images", i) + ".bufferView", "bufferView " + std::to_string(view) + " does not exist");
    }
    const tinygltf::BufferView& bv = model.bufferViews[view];
    if (bv.buffer < 0 || static_cast<size_t>(bv.buffer) >= model.buffers.size() ||
        !gltf::within(bv.byteOffset, bv.byteLength, model.buffers[bv.buffer].data.size())) {
      throw InputError(displayName, at("bufferViews", size_t(view)), "lies outside its buffer");
    }
    const auto begin = model.buffers[bv.buffer].data.begin() + static_cast<ptrdiff_t>(bv.byteOffset);
    images.embedded[static_cast<int>(i)].assign(begin, begin + static_cast<ptrdiff_t>(bv.byteLength));
  }
}

// Never throws: a path the file names may be too long for the file system, or unreadable, and that is
// "not found", not an exception thrown through tinygltf.
bool isFile(const fs::path& path) {
  std::error_code ec;
  return fs::is_regular_file(path, ec);
}

bool fileExists(const std::string& path, void*) { return isFile(path); }
std::string expandPath(const std::string& path, void*) { return path; }  // tinygltf's would run wordexp

bool readWholeFile(std::vector<unsigned char>* out, std::string* err, const std::string& path, void* user) {
  auto* ctx = static_cast<ImageContext*>(user);
  if (ctx->imageFiles.count(fs::path(path).lexically_normal().string())) {
    out->assign(1, 0);  // tinygltf refuses empty image data; the byte is never decoded
    return true;
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    if (err) *err += "cannot read \"" + path + "\"\n";
    return false;
  }
  out->assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  return true;
}

bool writeWholeFile(std::string*, const std::string&, const std::vector<unsigned char>&, void*) {
  return false;
}

std::string extensionForMime(const std::string& mime, const std::vector<uint8_t>& b) {
  if (mime == "image/png" || (b.size() > 4 && b[0] == 0x89 && b[1] == 'P')) return ".png";
  if (mime == "image/jpeg" || (b.size() > 2 && b[0] == 0xFF && b[1] == 0xD8)) return ".jpg";
  if (mime == "image/webp") return ".webp";
  return ".png";
}

// Decodes image `index` to RGBA8, row 0 at the top (OpenImageIO's order, and glTF's v = 0).
Texture loadImage(const Source& src, const fs::path& dir, int index, const ImageContext& ctx) {
  const tinygltf::Image& image = src.model.images[index];
  std::string path = at("images", index);
  auto embedded = ctx.embedded.find(index);
  try {
    if (!image.uri.empty() && !isDataUri(image.uri)) {
      fs::path relative = fs::path(decodeUri(image.uri)).lexically_normal();
      fs::path file = dir / relative;
      path += ".uri";
      if (!isFile(file)) {
        throw InputError(src.displayName, path,
                         "image file \"" + relative.generic_string() + "\" not found (looked for " + file.string() + ")");
      }
      return loadTexture(file, relative.generic_string());
    }
    if (embedded != ctx.embedded.end()) {
      return decodeTexture(embedded->second, extensionForMime(image.mimeType, embedded->second),
                           image.name.empty() ? path : path + " (" + image.name + ")");
    }
  } catch (const InputError& e) {
    if (e.diagnostics().items().front().file == src.displayName) throw;
    throw InputError(src.displayName, path, "cannot decode the image: " + e.diagnostics().items().front().message);
  }
  throw InputError(src.displayName, path, "the image has no data");
}

// Which UV set the base colour texture reads, and its KHR_texture_transform, baked into the mesh's UVs
// (the base colour texture is the only one shadowbench samples, so the bake is exact).
struct UvChoice {
  int set = 0;
  bool transformed = false;
  glm::vec2 offset{0.0f}, scale{1.0f};
  float rotation = 0.0f;

  glm::vec2 apply(glm::vec2 uv) const {
    if (!transformed) return uv;
    // KHR_texture_transform: translation * rotation * scale, rotation counter-clockwise in UV space.
    glm::vec2 s = uv * scale;
    float c = std::cos(rotation), r = std::sin(rotation);
    return offset + glm::vec2(c * s.x + r * s.y, -r * s.x + c * s.y);
  }
};

UvChoice uvChoice(const tinygltf::TextureInfo& info) {
  UvChoice uv;
  uv.set = info.texCoord;
  auto ext = info.extensions.find("KHR_texture_transform");
  if (ext == info.extensions.end() || !ext->second.IsObject()) return uv;
  const tinygltf::Value& t = ext->second;
  auto vec2 = [&](const char* key, glm::vec2 fallback) {
    if (!t.Has(key) || !t.Get(key).IsArray() || t.Get(key).ArrayLen() != 2) return fallback;
    return glm::vec2(t.Get(key).Get(0).GetNumberAsDouble(), t.Get(key).Get(1).GetNumberAsDouble());
  };
  uv.transformed = true;
  uv.offset = vec2("offset", glm::vec2(0.0f));
  uv.scale = vec2("scale", glm::vec2(1.0f));
  if (t.Has("rotation") && t.Get("rotation").IsNumber())
    uv.rotation = static_cast<float>(t.Get("rotation").GetNumberAsDouble());
  if (t.Has("texCoord") && t.Get("texCoord").IsNumber()) uv.set = t.Get("texCoord").GetNumberAsInt();
  return uv;
}

MaterialKind materialKind(const Source& src, size_t i) {
  const std::string& mode = src.model.materials[i].alphaMode;
  if (mode.empty() || mode == "OPAQUE") return MaterialKind::Opaque;
  if (mode == "MASK") return MaterialKind::AlphaTested;
  if (mode == "BLEND") return MaterialKind::Translucent;
  throw InputError(src.displayName, at("materials", i) + ".alphaMode",
                   "expected OPAQUE, MASK or BLEND, found \"" + mode + "\"");
}

// ---- meshes ----

std::string countMismatch(size_t found, size_t positions) {
  return "has " + std::to_string(found) + " elements for " + std::to_string(positions) + " positions";
}

// Attribute `accessor` (none when negative) into `dst`; `expected` elements unless 0.
template <int N>
void readVectors(const Source& src, int accessor, const std::string& where, size_t expected,
                 std::vector<glm::vec<N, float>>& dst) {
  if (accessor < 0) return;
  std::vector<float> v = gltf::readFloats(src, accessor, N, where);
  if (expected != 0 && v.size() / N != expected)
    throw InputError(src.displayName, where, countMismatch(v.size() / N, expected));
  dst.resize(v.size() / N);
  for (size_t i = 0; i < dst.size(); ++i) {
    for (int c = 0; c < N; ++c) dst[i][c] = v[i * N + c];
  }
}

Mesh loadPrimitive(const Source& src, size_t m, size_t p, const UvChoice& uv, uint32_t material) {
  const tinygltf::Mesh& mesh = src.model.meshes[m];
  const tinygltf::Primitive& prim = mesh.primitives[p];
  std::string path = at("meshes", m) + "." + at("primitives", p);
  if (prim.mode != TINYGLTF_MODE_TRIANGLES) {
    throw InputError(src.displayName, path + ".mode",
                     "only triangle lists (mode 4) are supported, found mode " + std::to_string(prim.mode));
  }
  Mesh out;
  out.name = mesh.name.empty() ? at("meshes", m) : mesh.name;
  if (mesh.primitives.size() > 1) out.name += "#" + std::to_string(p);
  out.material = material;
  auto attribute = [&](const std::string& name) {
    auto it = prim.attributes.find(name);
    return it == prim.attributes.end() ? -1 : it->second;
  };
  if (attribute("POSITION") < 0) throw InputError(src.displayName, path + ".attributes", "has no POSITION");
  auto where = [&](const std::string& name) { return path + ".attributes." + name; };
  readVectors(src, attribute("POSITION"), where("POSITION"), 0, out.positions);
  size_t n = out.positions.size();
  readVectors(src, attribute("NORMAL"), where("NORMAL"), n, out.normals);
  std::string texcoord = "TEXCOORD_" + std::to_string(uv.set);
  readVectors(src, attribute(texcoord), where(texcoord), n, out.uvs);
  for (glm::vec2& t : out.uvs) t = uv.apply(t);
  readVectors(src, attribute("WEIGHTS_0"), where("WEIGHTS_0"), n, out.weights);
  if (int j = attribute("JOINTS_0"); j >= 0) {
    std::vector<uint32_t> v = gltf::readUints(src, j, 4, where("JOINTS_0"));
    if (v.size() / 4 != n)
      throw InputError(src.displayName, where("JOINTS_0"), countMismatch(v.size() / 4, n));
    out.joints.resize(n);
    for (size_t i = 0; i < n; ++i) out.joints[i] = {v[4 * i], v[4 * i + 1], v[4 * i + 2], v[4 * i + 3]};
  }
  if (prim.indices >= 0) {
    std::string indicesPath = path + ".indices";
    out.indices = gltf::readUints(src, prim.indices, 1, indicesPath);
    for (uint32_t i : out.indices) {
      if (i >= out.positions.size()) {
        throw InputError(src.displayName, indicesPath,
                         "index " + std::to_string(i) + " is past the " +
                             std::to_string(out.positions.size()) + " vertices");
      }
    }
  } else {
    out.indices.resize(out.positions.size());
    std::iota(out.indices.begin(), out.indices.end(), 0u);
  }
  if (out.indices.size() % 3 != 0) {
    throw InputError(src.displayName, prim.indices >= 0 ? path + ".indices" : path + ".attributes.POSITION",
                     std::to_string(out.indices.size()) + " vertices do not make whole triangles");
  }
  return out;
}

// Adds the file's materials to the scene, in file order, loading the base colour texture where it decides
// visibility (or when asked); returns the UV set and transform each material's texture reads.
std::vector<UvChoice> addMaterials(const Source& src, const fs::path& dir, const GltfOptions& options,
                                   const ImageContext& images, Scene& scene) {
  std::vector<UvChoice> uvs(src.model.materials.size());
  std::map<int, uint32_t> textureOfImage;  // each image decoded once
  for (size_t i = 0; i < src.model.materials.size(); ++i) {
    const tinygltf::Material& in = src.model.materials[i];
    Material m;
    m.name = in.name.empty() ? at("materials", i) : in.name;
    m.kind = materialKind(src, i);
    // tinygltf gives alphaCutoff's default 0.5 where the file has none. glTF ignores the cutoff for BLEND,
    // but the talk's TranslucentAnyHit counts a translucent layer where alpha >= the threshold, so a
    // BLEND material keeps the cutoff the file gives, else the same 0.5.
    m.alphaCutoff = static_cast<float>(in.alphaCutoff);
    const std::vector<double>& f = in.pbrMetallicRoughness.baseColorFactor;
    if (f.size() == 4) m.baseColorFactor = glm::vec4(f[0], f[1], f[2], f[3]);
    m.doubleSided = in.doubleSided;
    const tinygltf::TextureInfo& info = in.pbrMetallicRoughness.baseColorTexture;
    uvs[i] = uvChoice(info);
    if (info.index >= 0 && (m.kind != MaterialKind::Opaque || options.loadAllTextures)) {
      std::string path = at("materials", i) + ".pbrMetallicRoughness.baseColorTexture.index";
      if (static_cast<size_t>(info.index) >= src.model.textures.size()) {
        throw InputError(src.displayName, path, "texture " + std::to_string(info.index) + " does not exist");
      }
      // A texture with no core source (only an extension's, e.g. KHR_texture_basisu) has no image to
      // decode, so the material keeps its factor alone; a file requiring such an extension is refused.
      int image = src.model.textures[info.index].source;
      if (image >= 0 && static_cast<size_t>(image) < src.model.images.size()) {
        auto found = textureOfImage.find(image);
        if (found == textureOfImage.end()) {
          found = textureOfImage.emplace(image, scene.addTexture(loadImage(src, dir, image, images))).first;
        }
        m.baseColorTexture = static_cast<int>(found->second);
      }
    }
    scene.addMaterial(std::move(m));
  }
  return uvs;
}

int resolveClip(const Source& src, const std::string& wanted) {
  const auto& clips = src.model.animations;
  for (size_t i = 0; i < clips.size(); ++i) {
    if (clips[i].name == wanted) return static_cast<int>(i);
  }
  if (!wanted.empty() &&
      std::all_of(wanted.begin(), wanted.end(), [](char c) { return c >= '0' && c <= '9'; }) &&
      wanted.size() < 10 && static_cast<size_t>(std::stoul(wanted)) < clips.size()) {
    return std::stoi(wanted);
  }
  std::string available;
  for (size_t i = 0; i < clips.size(); ++i) {
    available += (i ? ", " : "") +
                 (clips[i].name.empty() ? std::string("(unnamed)") : "\"" + clips[i].name + "\"") + " (" +
                 std::to_string(i) + ")";
  }
  throw InputError(src.displayName, "animations",
                   "no animation \"" + wanted + "\"; " +
                       (clips.empty() ? std::string("the file has none") : "the file has " + available));
}

}  // namespace

std::vector<std::string> unsupportedRequiredExtensions(const fs::path& file, const std::string& displayName) {
  std::vector<std::string> out;
  for (auto& [index, name] : unsupportedRequired(readJson(file, displayName), displayName))
    out.push_back(name);
  return out;
}

std::vector<std::string> gltfAnimationNames(const fs::path& file, const std::string& displayName) {
  // Clip i's name is entry i, empty where the clip has none (a suite then names it by index).
  nlohmann::json j = readJson(file, displayName);
  std::vector<std::string> names;
  if (!j.contains("animations") || !j["animations"].is_array()) return names;
  for (const nlohmann::json& a : j["animations"]) {
    names.push_back(
        a.is_object() && a.contains("name") && a["name"].is_string() ? a["name"].get<std::string>() : "");
  }
  return names;
}

namespace {

void refuseUnsupportedExtensions(const nlohmann::json& json, const std::string& displayName) {
  Diagnostics refused;
  for (auto& [index, name] : unsupportedRequired(json, displayName)) {
    refused.error(displayName, at("extensionsRequired", index),
                  "extension \"" + name + "\" is required by the file but not supported");
  }
  if (!refused.empty()) throw InputError(refused);
}

// Missing buffers are reported here, with their field, rather than as tinygltf's bare message; the
// image files are recorded, to be read through OpenImageIO when a material needs one.
ImageContext externalFiles(const nlohmann::json& json, const fs::path& dir, const std::string& displayName) {
  ImageContext images;
  for (const char* key : {"buffers", "images"}) {
    const nlohmann::json list = json.value(key, nlohmann::json::array());
    for (size_t i = 0; i < list.size(); ++i) {
      if (!list[i].is_object() || !list[i].contains("uri") || !list[i]["uri"].is_string()) continue;
      std::string uri = list[i]["uri"].get<std::string>();
      // tinygltf decodes base64 data: URIs of a few media types and takes any other for a file name.
      if (isDataUri(uri) && !tinygltf::IsDataURI(uri) && std::string(key) == "buffers") {
        throw InputError(displayName, at("buffers", i) + ".uri",
                         "a data: URI must be base64 of application/octet-stream or application/gltf-buffer");
      }
      if (isDataUri(uri)) continue;
      fs::path target = (dir / decodeUri(uri)).lexically_normal();
      if (std::string(key) == "images") {
        images.imageFiles.insert(target.string());
      } else if (!isFile(target)) {
        throw InputError(
            displayName, at("buffers", i) + ".uri",
            "buffer file \"" + decodeUri(uri) + "\" not found (looked for " + target.string() + ")");
      }
    }
  }
  return images;
}

tinygltf::Model parseModel(const std::vector<uint8_t>& bytes, const fs::path& dir, const std::string& displayName,
                           ImageContext& images) {
  tinygltf::Model model;
  tinygltf::TinyGLTF reader;
  reader.SetImageLoader(recordImage, &images);  // images go through OpenImageIO, and only those needed
  reader.SetFsCallbacks({fileExists, expandPath, readWholeFile, writeWholeFile, &images});
  std::string err, warn;
  std::string base = dir.empty() ? std::string(".") : dir.string();
  bool ok = isGlb(bytes)
                ? reader.LoadBinaryFromMemory(&model, &err, &warn, bytes.data(),
                                              static_cast<unsigned>(bytes.size()), base)
                : reader.LoadASCIIFromString(&model, &err, &warn, reinterpret_cast<const char*>(bytes.data()),
                                             static_cast<unsigned>(bytes.size()), base);
  if (!ok) {
    while (!err.empty() && (err.back() == '\n' || err.back() == '\r')) err.pop_back();
    throw InputError(
        displayName, "",
        "not a valid glTF file: " + (err.empty() ? std::string("tinygltf gave no reason") : err));
  }
  return model;
}

// Builds a part from the nodes of a parsed file: one mesh per primitive, shared by every rigid node
// that uses it; a skinned node gets its own copy to deform.
class PartBuilder {
 public:
  PartBuilder(const Source& src, const fs::path& dir, const GltfOptions& options, ImageContext& images, Scene& scene)
      : mSrc(src),
        mModel(src.model),
        mName(src.displayName),
        mScene(scene),
        mMaterialBase(static_cast<uint32_t>(scene.materials.size())),
        mUvs(addMaterials(src, dir, options, images, scene)),
        mRig(std::make_shared<gltf::Rig>(gltf::buildRig(src))),
        mWorld(gltf::worldMatrices(*mRig, gltf::restTransforms(*mRig))) {
    mPart.name = mName;
  }

  // The default scene (else scene 0; with no scenes, every root node), depth first in file order.
  void addNodes() {
    std::vector<int> stack;
    mSceneIndex = mModel.defaultScene >= 0 ? mModel.defaultScene : (mModel.scenes.empty() ? -1 : 0);
    if (mSceneIndex >= static_cast<int>(mModel.scenes.size())) {
      throw InputError(mName, "scene", "scene " + std::to_string(mSceneIndex) + " does not exist");
    }
    if (mSceneIndex >= 0) {
      stack.assign(mModel.scenes[mSceneIndex].nodes.rbegin(), mModel.scenes[mSceneIndex].nodes.rend());
    } else {
      for (auto it = mRig->order.rbegin(); it != mRig->order.rend(); ++it) {
        if (mRig->nodes[*it].parent < 0) stack.push_back(*it);
      }
    }
    std::vector<uint8_t> visited(mModel.nodes.size(), 0);
    while (!stack.empty()) {
      int n = stack.back();
      stack.pop_back();
      std::string scenePath = at("scenes", size_t(std::max(mSceneIndex, 0))) + ".nodes";
      if (n < 0 || static_cast<size_t>(n) >= mModel.nodes.size()) {
        throw InputError(mName, scenePath, "node " + std::to_string(n) + " does not exist");
      }
      if (visited[n]) throw InputError(mName, scenePath, "node " + std::to_string(n) + " is listed twice");
      visited[n] = 1;
      const tinygltf::Node& node = mModel.nodes[n];
      stack.insert(stack.end(), node.children.rbegin(), node.children.rend());
      if (node.mesh >= 0) addNode(n);
    }
  }

  // Clip `clip` of the file (-1: none), or else the rest pose of the skinned meshes.
  ScenePart finish(const GltfOptions& options, int clip) {
    if (clip >= 0) {
      gltf::Clip c = gltf::buildClip(mSrc, clip, *mRig);
      mPart.animations.push_back(gltf::makeGltfAnimation(mRig, std::move(c), options.speed, options.loop));
    } else if (!mRig->skinned.empty()) {
      PartState state{mPart.meshes, mPart.instances, std::vector<uint8_t>(mPart.meshes.size(), 0)};
      gltf::poseAtRest(*mRig, state);
      mPart.meshes = std::move(state.meshes);
    }
    return std::move(mPart);
  }

 private:
  void addNode(int n) {
    const tinygltf::Node& node = mModel.nodes[n];
    std::string nodePath = at("nodes", size_t(n));
    if (static_cast<size_t>(node.mesh) >= mModel.meshes.size()) {
      throw InputError(mName, nodePath + ".mesh", "mesh " + std::to_string(node.mesh) + " does not exist");
    }
    if (node.skin >= static_cast<int>(mRig->skins.size())) {
      throw InputError(mName, nodePath + ".skin", "skin " + std::to_string(node.skin) + " does not exist");
    }
    for (size_t p = 0; p < mModel.meshes[node.mesh].primitives.size(); ++p) {
      std::shared_ptr<const Mesh> mesh = primitiveMesh(size_t(node.mesh), p);
      auto instance = static_cast<uint32_t>(mPart.instances.size());
      if (node.skin >= 0) {
        addSkinned(mesh, node, nodePath, p);
      } else {
        auto [it, added] = mRigidIndex.try_emplace({size_t(node.mesh), p}, static_cast<uint32_t>(mPart.meshes.size()));
        if (added) mPart.meshes.push_back(mesh);
        mRig->rigid.push_back({instance, n});
        mPart.instances.push_back({it->second, mWorld[n]});
      }
    }
  }

  // Each skinned node deforms its own copy, so it gets its own mesh slot (sharing the rest data).
  void addSkinned(const std::shared_ptr<const Mesh>& mesh, const tinygltf::Node& node, const std::string& nodePath, size_t p) {
    size_t joints = mRig->skins[node.skin].joints.size();
    bool bound = !mesh->joints.empty() && mesh->weights.size() == mesh->joints.size() &&
                 std::all_of(mesh->joints.begin(), mesh->joints.end(), [&](const glm::uvec4& j) {
                   return j.x < joints && j.y < joints && j.z < joints && j.w < joints;
                 });
    if (!bound) {
      throw InputError(mName, at("meshes", size_t(node.mesh)) + "." + at("primitives", p) + ".attributes",
                       "skinned by " + nodePath + " but JOINTS_0/WEIGHTS_0 are missing or name joints the skin lacks");
    }
    auto slot = static_cast<uint32_t>(mPart.meshes.size());
    mPart.meshes.push_back(mesh);
    mRig->skinned.push_back({slot, node.skin});
    mPart.instances.push_back({slot, glm::mat4(1.0f)});  // skinned vertices are in part space already
  }

  std::shared_ptr<const Mesh> primitiveMesh(size_t m, size_t p) {
    auto& slot = mBuilt[{m, p}];
    if (slot) return slot;
    int mat = mModel.meshes[m].primitives[p].material;
    if (mat >= static_cast<int>(mModel.materials.size())) {
      throw InputError(mName, at("meshes", m) + "." + at("primitives", p) + ".material",
                       "material " + std::to_string(mat) + " does not exist");
    }
    if (mat < 0 && mDefaultMaterial < 0) {
      Material fallback;
      fallback.name = mName + " default material";
      mDefaultMaterial = static_cast<int>(mScene.addMaterial(std::move(fallback)));
    }
    uint32_t sceneMat = mat >= 0 ? mMaterialBase + static_cast<uint32_t>(mat) : static_cast<uint32_t>(mDefaultMaterial);
    slot = std::make_shared<const Mesh>(loadPrimitive(mSrc, m, p, mat >= 0 ? mUvs[mat] : UvChoice{}, sceneMat));
    return slot;
  }

  const Source& mSrc;
  const tinygltf::Model& mModel;
  const std::string& mName;
  Scene& mScene;
  uint32_t mMaterialBase;
  std::vector<UvChoice> mUvs;
  int mDefaultMaterial = -1;  // for primitives without one, added only if some primitive needs it
  std::shared_ptr<gltf::Rig> mRig;
  std::vector<glm::mat4> mWorld;
  int mSceneIndex = -1;
  ScenePart mPart;
  std::map<std::pair<size_t, size_t>, std::shared_ptr<const Mesh>> mBuilt;  // (mesh, primitive)
  std::map<std::pair<size_t, size_t>, uint32_t> mRigidIndex;                // shared by every rigid user
};

}  // namespace

ScenePart loadGltf(const fs::path& file, const std::string& displayName, const GltfOptions& options, Scene& scene) {
  std::vector<uint8_t> bytes = readFile(file, displayName);
  nlohmann::json json = parseJson(jsonText(bytes, displayName), displayName);
  fs::path dir = file.parent_path();
  refuseUnsupportedExtensions(json, displayName);
  ImageContext images = externalFiles(json, dir, displayName);
  tinygltf::Model model = parseModel(bytes, dir, displayName, images);
  copyImagesInViews(model, displayName, images);
  Source src{model, displayName};
  // Resolved before the materials and meshes are read, so a clip that is not there is the error reported.
  int clip = options.animation.empty() ? -1 : resolveClip(src, options.animation);
  PartBuilder builder(src, dir, options, images, scene);
  builder.addNodes();
  return builder.finish(options, clip);
}

}  // namespace sb
