// The glTF loader against the assets the suites use (suites/assets) and small fixtures: counts,
// materials and alpha, instancing, skinning, node animation, and the refusals' exact diagnostics.
#include "shadowbench/vocabulary/diagnostics.h"
#include "shadowbench/scene/gltf.h"

#include <OpenImageIO/imageio.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <numeric>

namespace sb {
namespace {

namespace fs = std::filesystem;
using ::testing::ElementsAre;
using ::testing::HasSubstr;

const fs::path kAssets = fs::path(SHADOWBENCH_SOURCE_DIR) / "suites" / "assets";
const fs::path kData = fs::path(SCENE_TEST_DATA);

struct Loaded {
  Scene scene;
  const ScenePart& part() const { return scene.parts.front(); }
};

Loaded load(const fs::path& file, GltfOptions options = {}) {
  Loaded l;
  l.scene.parts.push_back(loadGltf(file, file.filename().string(), options, l.scene));
  return l;
}

// The diagnostic a call throws, as text ("" when it does not throw).
template <class F>
std::string errorOf(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

const Material& material(const Scene& s, const std::string& name) {
  for (const Material& m : s.materials) {
    if (m.name == name) return m;
  }
  throw std::runtime_error("no material " + name);
}

void expectNear(glm::vec3 a, glm::vec3 b, float tol) {
  EXPECT_NEAR(a.x, b.x, tol);
  EXPECT_NEAR(a.y, b.y, tol);
  EXPECT_NEAR(a.z, b.z, tol);
}

// ---- AlphaBlendModeTest ----

const fs::path kAlphaBlend = kAssets / "AlphaBlendModeTest" / "glTF" / "AlphaBlendModeTest.gltf";

TEST(GltfAlphaBlendModeTest, CountsAndBounds) {
  Loaded l = load(kAlphaBlend);
  FrameGeometry f = l.scene.at(0.0);
  EXPECT_EQ(l.part().meshes.size(), 9u);
  EXPECT_EQ(f.instances.size(), 9u);
  EXPECT_EQ(f.uniqueTriangleCount(), 61u);
  EXPECT_EQ(f.instancedTriangleCount(), 61u);
  Bounds b = f.bounds();
  // The accessors' min/max placed by the nodes' TRS: the five test quads span x = -4.3..4.3.
  expectNear(b.lo, {-4.3f, -0.1f, -0.75f}, 1e-3f);
  expectNear(b.hi, {4.3f, 2.2995f, 0.55f}, 1e-3f);
  EXPECT_FALSE(l.scene.animated());
}

TEST(GltfAlphaBlendModeTest, MaterialKindsAndCutoffs) {
  Loaded l = load(kAlphaBlend);
  const Scene& s = l.scene;
  ASSERT_EQ(s.materials.size(), 6u);
  EXPECT_EQ(material(s, "MatCutoff25").kind, MaterialKind::AlphaTested);
  EXPECT_FLOAT_EQ(material(s, "MatCutoff25").alphaCutoff, 0.25f);
  EXPECT_EQ(material(s, "MatCutoff75").kind, MaterialKind::AlphaTested);
  EXPECT_FLOAT_EQ(material(s, "MatCutoff75").alphaCutoff, 0.75f);
  EXPECT_EQ(material(s, "MatCutoffDefault").kind, MaterialKind::AlphaTested);
  EXPECT_FLOAT_EQ(material(s, "MatCutoffDefault").alphaCutoff, 0.5f);
  EXPECT_EQ(material(s, "MatBlend").kind, MaterialKind::Translucent);
  EXPECT_FLOAT_EQ(material(s, "MatBlend").alphaCutoff, 0.5f);  // no alphaCutoff in the file
  EXPECT_EQ(material(s, "MatOpaque").kind, MaterialKind::Opaque);
  EXPECT_EQ(material(s, "MatBed").kind, MaterialKind::Opaque);
  EXPECT_TRUE(material(s, "MatBlend").doubleSided);
  EXPECT_FALSE(material(s, "MatBed").doubleSided);
  int mask = 0, blend = 0;
  for (const Material& m : s.materials) {
    mask += m.kind == MaterialKind::AlphaTested;
    blend += m.kind == MaterialKind::Translucent;
  }
  EXPECT_EQ(mask, 3);
  EXPECT_EQ(blend, 1);
}

TEST(GltfAlphaBlendModeTest, LoadsOnlyTheTexturesAlphaNeedsOnce) {
  Loaded l = load(kAlphaBlend);
  const Scene& s = l.scene;
  // Four alpha materials share AlphaBlendLabels.png; the opaque ones' textures are not read.
  ASSERT_EQ(s.textures.size(), 1u);
  EXPECT_EQ(s.textures[0].name, "AlphaBlendLabels.png");
  EXPECT_EQ(s.textures[0].width, 1024);
  EXPECT_EQ(s.textures[0].height, 1024);
  for (const char* name : {"MatCutoff25", "MatCutoff75", "MatCutoffDefault", "MatBlend"}) {
    EXPECT_EQ(material(s, name).baseColorTexture, 0) << name;
  }
  EXPECT_EQ(material(s, "MatOpaque").baseColorTexture, -1);
  EXPECT_EQ(material(s, "MatBed").baseColorTexture, -1);

  GltfOptions all;
  all.loadAllTextures = true;
  Loaded every = load(kAlphaBlend, all);
  EXPECT_EQ(every.scene.textures.size(), 2u);  // plus MatBed_baseColor.jpg
  EXPECT_EQ(every.scene.textures.at(material(every.scene, "MatBed").baseColorTexture).name,
            "MatBed_baseColor.jpg");
}

TEST(GltfAlphaBlendModeTest, AlphaAtKnownTexels) {
  Loaded l = load(kAlphaBlend);
  const Texture& tex = l.scene.textures.at(0);
  // The file read on its own: row 0 is the top in OpenImageIO as in Texture, and colour as stored
  // (OpenImageIO would otherwise premultiply it by alpha).
  OIIO::ImageSpec config;
  config.attribute("oiio:UnassociatedAlpha", 1);
  auto in = OIIO::ImageInput::open((kAlphaBlend.parent_path() / "AlphaBlendLabels.png").string(), &config);
  ASSERT_TRUE(in);
  const OIIO::ImageSpec& spec = in->spec();
  ASSERT_EQ(spec.nchannels, 4);
  std::vector<uint8_t> px(size_t(spec.width) * size_t(spec.height) * 4);
  ASSERT_TRUE(in->read_image(0, 0, 0, 4, OIIO::TypeDesc::UINT8, px.data()));
  auto fileAlpha = [&](int x, int y) {
    return px[(size_t(y) * size_t(spec.width) + size_t(x)) * 4 + 3] / 255.0f;
  };
  auto uvOf = [&](int x, int y) {
    return glm::vec2((x + 0.5f) / float(tex.width), (y + 0.5f) / float(tex.height));
  };
  // (100, 100): clear space in the top-left; (960, 64): the solid block at the top right; (512, 512)
  // and (300, 700): the grey ramp the cutoff quads are read against.
  EXPECT_LT(fileAlpha(100, 100), 0.1f);
  EXPECT_GT(fileAlpha(960, 64), 0.9f);
  for (auto [x, y] : {std::pair{100, 100}, {960, 64}, {512, 512}, {300, 700}}) {
    EXPECT_FLOAT_EQ(tex.alphaAt(uvOf(x, y)), fileAlpha(x, y)) << x << "," << y;
    glm::vec4 t = tex.texel(x, y);
    const uint8_t* p = &px[(size_t(y) * size_t(spec.width) + size_t(x)) * 4];
    EXPECT_EQ(glm::vec4(p[0], p[1], p[2], p[3]) / 255.0f, t) << x << "," << y;
  }
  EXPECT_FLOAT_EQ(tex.alphaAt(uvOf(100, 100)), 0.0f);
  EXPECT_FLOAT_EQ(tex.alphaAt(uvOf(960, 64)), 1.0f);
}

// ---- Fox ----

const fs::path kFox = kAssets / "Fox" / "glTF" / "Fox.gltf";

TEST(GltfFox, NonIndexedGetsGeneratedIndices) {
  Loaded l = load(kFox);
  ASSERT_EQ(l.part().meshes.size(), 1u);
  const Mesh& m = *l.part().meshes[0];
  EXPECT_EQ(m.triangleCount(), 576u);
  ASSERT_EQ(m.positions.size(), 1728u);
  std::vector<uint32_t> expected(1728);
  std::iota(expected.begin(), expected.end(), 0u);
  EXPECT_EQ(m.indices, expected);
  EXPECT_EQ(m.uvs.size(), 1728u);
  EXPECT_EQ(m.joints.size(), 1728u);
  EXPECT_EQ(m.weights.size(), 1728u);
  EXPECT_TRUE(m.normals.empty());  // the file has none: renderers use the face normal
  EXPECT_FALSE(l.scene.animated());
  // The rest pose skinned is the bind pose: the POSITION accessor's min/max.
  Bounds b = m.bounds();
  expectNear(b.lo, {-12.5927f, -0.1217f, -88.095f}, 1e-2f);
  expectNear(b.hi, {12.5927f, 78.9072f, 66.6249f}, 1e-2f);
  EXPECT_EQ(gltfAnimationNames(kFox, "Fox.gltf"), (std::vector<std::string>{"Survey", "Walk", "Run"}));
}

TEST(GltfFox, WalkDeformsTheSkinDeterministically) {
  GltfOptions o;
  o.animation = "Walk";
  Loaded l = load(kFox, o);
  ASSERT_EQ(l.part().animations.size(), 1u);
  EXPECT_TRUE(l.part().animations[0]->deformsVertices());
  EXPECT_TRUE(l.scene.animated());

  FrameGeometry a = l.scene.at(0.0), b = l.scene.at(0.5), b2 = l.scene.at(0.5);
  ASSERT_EQ(a.meshes.size(), 1u);
  EXPECT_EQ(a.deformed, std::vector<uint8_t>{1});
  EXPECT_EQ(b.instances.at(0).worldFromObject, glm::mat4(1.0f));  // skinned vertices are in part space
  EXPECT_EQ(b.meshes[0]->positions, b2.meshes[0]->positions);
  EXPECT_EQ(b.meshes[0]->indices.size(), 1728u);
  float moved = 0.0f;
  for (size_t i = 0; i < a.meshes[0]->positions.size(); ++i) {
    moved = std::max(moved, glm::length(a.meshes[0]->positions[i] - b.meshes[0]->positions[i]));
  }
  EXPECT_GT(moved, 2.0f);  // a leg swings several units on a fox about 80 units tall
  for (double t : {0.0, 0.3, 0.5, 0.7}) {
    Bounds bb = l.scene.at(t).bounds();
    glm::vec3 e = bb.extent();
    EXPECT_GT(e.y, 60.0f) << t;
    EXPECT_LT(e.y, 100.0f) << t;
    EXPECT_GT(e.z, 120.0f) << t;
    EXPECT_LT(e.z, 200.0f) << t;
    EXPECT_LT(std::abs(bb.lo.y), 10.0f) << t;  // the paws stay near the ground
  }
  // The rest mesh is never touched; each frame starts from it.
  EXPECT_EQ(l.part().meshes[0]->positions.size(), 1728u);
  EXPECT_NE(l.part().meshes[0].get(), b.meshes[0].get());
}

TEST(GltfFox, SkinsTheMeshFoundInTheState) {
  GltfOptions o;
  o.animation = "1";  // Walk, by index
  Loaded l = load(kFox, o);
  // A level of detail replaced the mesh: fewer triangles, same vertices; skinning must start from it.
  auto lod = std::make_shared<Mesh>(*l.part().meshes[0]);
  lod->indices.resize(30);
  PartState state{{lod}, l.part().instances, {0}};
  l.part().animations[0]->apply(0.5, state);
  ASSERT_NE(state.meshes[0].get(), lod.get());
  EXPECT_EQ(state.meshes[0]->indices.size(), 30u);
  EXPECT_EQ(state.deformed[0], 1);
  EXPECT_EQ(state.meshes[0]->positions, l.scene.at(0.5).meshes[0]->positions);
}

TEST(GltfFox, UnknownAnimationListsTheClips) {
  GltfOptions o;
  o.animation = "Jump";
  EXPECT_EQ(
      errorOf([&] { load(kFox, o); }),
      "Fox.gltf: animations: no animation \"Jump\"; the file has \"Survey\" (0), \"Walk\" (1), \"Run\" (2)");
  o.animation = "3";
  EXPECT_THAT(errorOf([&] { load(kFox, o); }), HasSubstr("no animation \"3\""));
}

// ---- Sponza (Capsaicin, core-glTF variant) ----

TEST(GltfSponza, InstancingCountsMatchTheAssetNotes) {
  Loaded l = load(kAssets / "Sponza-Capsaicin" / "Sponza.core.gltf");
  // suites/assets/README.md: 44 meshes / 170 instances, 115,580 unique and 262,087 instanced triangles.
  // Each of the 44 glTF meshes has one primitive, so one Mesh each.
  EXPECT_EQ(l.part().meshes.size(), 44u);
  EXPECT_EQ(l.part().instances.size(), 170u);
  FrameGeometry f = l.scene.at(0.0);
  size_t unique = 0;
  for (const auto& m : l.part().meshes) unique += m->triangleCount();
  EXPECT_EQ(unique, 115580u);
  EXPECT_EQ(f.uniqueTriangleCount(), 115580u);
  EXPECT_EQ(f.instancedTriangleCount(), 262087u);

  std::vector<std::string> alphaTested;
  for (const Material& m : l.scene.materials) {
    EXPECT_NE(m.kind, MaterialKind::Translucent) << m.name;
    if (m.kind != MaterialKind::AlphaTested) continue;
    alphaTested.push_back(m.name);
    EXPECT_TRUE(m.doubleSided) << m.name;
    EXPECT_FLOAT_EQ(m.alphaCutoff, 0.5f) << m.name;
    EXPECT_GE(m.baseColorTexture, 0) << m.name;
  }
  EXPECT_THAT(alphaTested, ElementsAre("PotPlant1", "Chain", "Plants"));
  EXPECT_EQ(l.scene.textures.size(), 3u);
  EXPECT_TRUE(
      unsupportedRequiredExtensions(kAssets / "Sponza-Capsaicin" / "Sponza.core.gltf", "Sponza.core.gltf")
          .empty());
}

// ---- refusals ----

TEST(GltfRefusals, VendorRequiredExtension) {
  fs::path file = kData / "requires_vendor_extension.gltf";
  std::string expected =
      "requires_vendor_extension.gltf: extensionsRequired[0]: extension \"AMD_split_roughnessMetallic\" is "
      "required by the file but not supported";
  EXPECT_EQ(errorOf([&] { load(file); }), expected);
  try {
    load(file);
  } catch (const InputError& e) {
    ASSERT_EQ(e.diagnostics().items().size(), 1u);
    EXPECT_EQ(e.diagnostics().items()[0].file, "requires_vendor_extension.gltf");
    EXPECT_EQ(e.diagnostics().items()[0].path, "extensionsRequired[0]");
  }
  EXPECT_EQ(unsupportedRequiredExtensions(file, "requires_vendor_extension.gltf"),
            std::vector<std::string>{"AMD_split_roughnessMetallic"});
}

TEST(GltfRefusals, MissingBuffer) {
  EXPECT_THAT(errorOf([&] { load(kData / "missing_buffer.gltf"); }),
              HasSubstr("missing_buffer.gltf: buffers[0].uri: buffer file \"missing_buffer.bin\" not found"));
}

TEST(GltfRefusals, UnreadableAndInvalidFiles) {
  EXPECT_EQ(errorOf([&] { load(kData / "no_such_file.gltf"); }), "no_such_file.gltf: cannot open the file");
  EXPECT_THAT(errorOf([&] { gltfAnimationNames(kData / "no_such_file.gltf", "x.gltf"); }),
              HasSubstr("x.gltf"));
}

// ---- generated fixtures: node animation, modes, texture transform, image channels ----

std::string base64(const std::vector<uint8_t>& in) {
  static const char* k = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  for (size_t i = 0; i < in.size(); i += 3) {
    uint32_t v = uint32_t(in[i]) << 16 | (i + 1 < in.size() ? uint32_t(in[i + 1]) << 8 : 0) |
                 (i + 2 < in.size() ? uint32_t(in[i + 2]) : 0);
    out += k[v >> 18 & 63];
    out += k[v >> 12 & 63];
    out += i + 1 < in.size() ? k[v >> 6 & 63] : '=';
    out += i + 2 < in.size() ? k[v & 63] : '=';
  }
  return out;
}

// One triangle under a parent node, with clips moving it, built into a glTF with an embedded buffer.
class Fixture {
 public:
  Fixture() {
    mDir = fs::path(::testing::TempDir()) /
           ("sb_gltf_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::create_directories(mDir);
    mJson = nlohmann::json::parse(R"({
      "asset": {"version": "2.0"}, "scene": 0, "scenes": [{"nodes": [1]}],
      "nodes": [{"mesh": 0, "name": "Mover"}, {"name": "Root", "translation": [10, 0, 0], "children": [0]}],
      "meshes": [{"primitives": [{"attributes": {"POSITION": 0, "TEXCOORD_0": 1}}]}],
      "bufferViews": [], "accessors": []
    })");
    floats({0, 0, 0, 1, 0, 0, 0, 1, 0}, "VEC3", 3);  // accessor 0
    floats({0, 0, 1, 0, 0, 1}, "VEC2", 2);           // accessor 1
  }
  int floats(const std::vector<float>& v, const char* type, int components) {
    size_t offset = mBlob.size();
    mBlob.resize(offset + v.size() * 4);
    std::memcpy(mBlob.data() + offset, v.data(), v.size() * 4);
    mJson["bufferViews"].push_back({{"buffer", 0}, {"byteOffset", offset}, {"byteLength", v.size() * 4}});
    mJson["accessors"].push_back({{"bufferView", mJson["bufferViews"].size() - 1},
                                  {"componentType", 5126},
                                  {"count", v.size() / size_t(components)},
                                  {"type", type}});
    return int(mJson["accessors"].size() - 1);
  }
  int view(const std::vector<uint8_t>& bytes) {
    size_t offset = mBlob.size();
    mBlob.insert(mBlob.end(), bytes.begin(), bytes.end());
    mBlob.resize((mBlob.size() + 3) / 4 * 4);  // keep later float views aligned
    mJson["bufferViews"].push_back({{"buffer", 0}, {"byteOffset", offset}, {"byteLength", bytes.size()}});
    return int(mJson["bufferViews"].size() - 1);
  }
  // A translation clip on the triangle's node: keys at t = 0, 1, 2.
  void addClip(const std::string& name, const std::string& interpolation, const std::vector<float>& values) {
    int in = floats({0, 1, 2}, "SCALAR", 1);
    int out = floats(values, "VEC3", 3);
    nlohmann::json clip = nlohmann::json::parse(
        R"({"channels": [{"sampler": 0, "target": {"node": 0, "path": "translation"}}], "samplers": [{}]})");
    clip["name"] = name;
    clip["samplers"][0] = {{"input", in}, {"output", out}, {"interpolation", interpolation}};
    mJson["animations"].push_back(clip);
  }
  nlohmann::json& json() { return mJson; }
  const fs::path& dir() const { return mDir; }
  fs::path write() {
    nlohmann::json buffer = {{"byteLength", mBlob.size()},
                             {"uri", "data:application/octet-stream;base64," + base64(mBlob)}};
    mJson["buffers"] = nlohmann::json::array({buffer});
    fs::path file = mDir / "fixture.gltf";
    std::ofstream(file) << mJson.dump();
    return file;
  }

 private:
  fs::path mDir;
  nlohmann::json mJson;
  std::vector<uint8_t> mBlob;
};

glm::vec3 translationAt(const Loaded& l, double t) {
  return glm::vec3(l.scene.at(t).instances.at(0).worldFromObject[3]);
}

TEST(GltfNodeAnimation, InterpolationLoopAndSpeed) {
  Fixture fx;
  fx.addClip("Slide", "LINEAR", {0, 0, 0, 2, 0, 0, 2, 4, 0});
  fx.addClip("Hop", "STEP", {0, 0, 0, 2, 0, 0, 2, 4, 0});
  // CUBICSPLINE: in-tangent, value, out-tangent per key; zero tangents ease in and out.
  fx.addClip("Ease", "CUBICSPLINE",
             {0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 2, 0, 0, 0, 0, 0, 0, 0, 0, 2, 4, 0, 0, 0, 0});
  fs::path file = fx.write();
  GltfOptions o;
  o.animation = "Slide";
  Loaded slide = load(file, o);
  EXPECT_FALSE(slide.part().animations[0]->deformsVertices());
  expectNear(translationAt(slide, 0.5), {11, 0, 0}, 1e-5f);  // parent's translation composed
  expectNear(translationAt(slide, 1.5), {12, 2, 0}, 1e-5f);
  expectNear(translationAt(slide, 2.5), {11, 0, 0}, 1e-5f);  // wrapped by the 2 s clip
  o.loop = false;
  expectNear(translationAt(load(file, o), 2.5), {12, 4, 0}, 1e-5f);  // holds the last key
  o.loop = true;
  o.speed = 2.0f;
  expectNear(translationAt(load(file, o), 0.25), {11, 0, 0}, 1e-5f);
  o.speed = 1.0f;
  o.animation = "1";  // Hop, by index
  Loaded hop = load(file, o);
  expectNear(translationAt(hop, 0.5), {10, 0, 0}, 1e-5f);
  expectNear(translationAt(hop, 1.2), {12, 0, 0}, 1e-5f);
  o.animation = "Ease";
  Loaded ease = load(file, o);
  expectNear(translationAt(ease, 0.5), {11, 0, 0}, 1e-5f);                     // Hermite midpoint
  expectNear(translationAt(ease, 0.25), {10.0f + 2 * 0.15625f, 0, 0}, 1e-5f);  // 3s^2 - 2s^3 at s = 1/4
  // Without a clip the part is static, at the rest transform.
  Loaded rest = load(file);
  EXPECT_TRUE(rest.part().animations.empty());
  expectNear(translationAt(rest, 1.0), {10, 0, 0}, 1e-6f);
}

TEST(GltfRefusals, NonTriangleModeNamesThePrimitive) {
  Fixture fx;
  fx.json()["meshes"][0]["primitives"][0]["mode"] = 1;  // LINES
  fs::path file = fx.write();
  EXPECT_EQ(
      errorOf([&] { load(file); }),
      "fixture.gltf: meshes[0].primitives[0].mode: only triangle lists (mode 4) are supported, found mode 1");
}

TEST(GltfRefusals, SupportedRequiredExtensionsLoad) {
  Fixture fx;
  fx.json()["extensionsRequired"] =
      nlohmann::json::array({"KHR_texture_transform", "KHR_draco_mesh_compression"});
  fs::path file = fx.write();
  EXPECT_EQ(unsupportedRequiredExtensions(file, "f.gltf"),
            std::vector<std::string>{"KHR_draco_mesh_compression"});
  EXPECT_EQ(
      errorOf([&] { load(file); }),
      "fixture.gltf: extensionsRequired[1]: extension \"KHR_draco_mesh_compression\" is required by the file "
      "but not supported");
}

TEST(GltfTextures, TextureTransformAndChannelConversion) {
  Fixture fx;
  // A 2x2 grey + alpha image: grey 10, 20, 30, 40 and alpha 0, 85, 170, 255, row 0 on top.
  fs::path png = fx.dir() / "grey alpha.png";
  {
    auto out = OIIO::ImageOutput::create(png.string());
    ASSERT_TRUE(out);
    OIIO::ImageSpec spec(2, 2, 2, OIIO::TypeDesc::UINT8);
    spec.attribute("oiio:UnassociatedAlpha", 1);  // store the grey as given, not divided by alpha
    ASSERT_TRUE(out->open(png.string(), spec));
    const uint8_t pixels[] = {10, 0, 20, 85, 30, 170, 40, 255};
    ASSERT_TRUE(out->write_image(OIIO::TypeDesc::UINT8, pixels));
    out->close();
  }
  fx.json()["images"] = nlohmann::json::parse(R"([{"uri": "grey%20alpha.png"}])");
  fx.json()["textures"] = nlohmann::json::parse(R"([{"source": 0}])");
  // The spec's example transform (the lower-left quadrant, rotated); both materials share the one image.
  fx.json()["materials"] = nlohmann::json::parse(R"([
    {"name": "Cut", "alphaMode": "MASK", "alphaCutoff": 0.3, "pbrMetallicRoughness": {"baseColorTexture": {"index": 0,
      "extensions": {"KHR_texture_transform": {"offset": [0, 1], "rotation": 1.57079632679, "scale": [0.5, 0.5]}}}}},
    {"name": "Pane", "alphaMode": "BLEND", "pbrMetallicRoughness": {"baseColorTexture": {"index": 0}}}
  ])");
  fx.json()["meshes"][0]["primitives"][0]["material"] = 0;
  Loaded l = load(fx.write());
  ASSERT_EQ(l.scene.textures.size(), 1u);
  const Texture& t = l.scene.textures[0];
  EXPECT_EQ(t.name, "grey alpha.png");
  EXPECT_EQ(t.rgba, (std::vector<uint8_t>{10, 10, 10, 0, 20, 20, 20, 85, 30, 30, 30, 170, 40, 40, 40, 255}));
  EXPECT_FLOAT_EQ(material(l.scene, "Cut").alphaCutoff, 0.3f);
  EXPECT_EQ(material(l.scene, "Pane").kind, MaterialKind::Translucent);
  const Mesh& m = *l.part().meshes[0];
  ASSERT_EQ(m.uvs.size(), 3u);
  // (u, v) -> (v / 2, 1 - u / 2): every corner lands in u in [0, 0.5], v in [0.5, 1].
  const glm::vec2 expected[] = {{0.0f, 1.0f}, {0.0f, 0.5f}, {0.5f, 1.0f}};
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(m.uvs[i].x, expected[i].x, 1e-6f) << i;
    EXPECT_NEAR(m.uvs[i].y, expected[i].y, 1e-6f) << i;
  }
}

// A PNG written by OpenImageIO, as bytes.
std::vector<uint8_t> pngBytes(const fs::path& file, int channels, const std::vector<uint8_t>& pixels) {
  auto out = OIIO::ImageOutput::create(file.string());
  OIIO::ImageSpec spec(int(pixels.size()) / channels, 1, channels, OIIO::TypeDesc::UINT8);
  spec.attribute("oiio:UnassociatedAlpha", 1);
  EXPECT_TRUE(out && out->open(file.string(), spec) &&
              out->write_image(OIIO::TypeDesc::UINT8, pixels.data()));
  out->close();
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

TEST(GltfTextures, EmbeddedImagesDecode) {
  Fixture fx;
  std::vector<uint8_t> rgb = pngBytes(fx.dir() / "rgb.png", 3, {1, 2, 3, 4, 5, 6});
  std::vector<uint8_t> grey = pngBytes(fx.dir() / "grey.png", 1, {7, 200});
  fx.json()["images"] =
      nlohmann::json::array({{{"uri", "data:image/png;base64," + base64(rgb)}},
                             {{"bufferView", fx.view(grey)}, {"mimeType", "image/png"}, {"name", "packed"}}});
  fx.json()["textures"] = nlohmann::json::parse(R"([{"source": 0}, {"source": 1}])");
  fx.json()["materials"] = nlohmann::json::parse(R"([
    {"alphaMode": "MASK", "pbrMetallicRoughness": {"baseColorTexture": {"index": 0}}},
    {"alphaMode": "MASK", "pbrMetallicRoughness": {"baseColorTexture": {"index": 1}}}])");
  Loaded l = load(fx.write());
  ASSERT_EQ(l.scene.textures.size(), 2u);
  EXPECT_EQ(l.scene.textures[0].name, "images[0]");
  EXPECT_EQ(l.scene.textures[0].rgba, (std::vector<uint8_t>{1, 2, 3, 255, 4, 5, 6, 255}));
  EXPECT_EQ(l.scene.textures[1].name, "images[1] (packed)");
  EXPECT_EQ(l.scene.textures[1].rgba, (std::vector<uint8_t>{7, 7, 7, 255, 200, 200, 200, 255}));
}

TEST(GltfTextures, MissingImageNamesTheField) {
  Fixture fx;
  fx.json()["images"] = nlohmann::json::parse(R"([{"uri": "absent.png"}])");
  fx.json()["textures"] = nlohmann::json::parse(R"([{"source": 0}])");
  fx.json()["materials"] = nlohmann::json::parse(
      R"([{"alphaMode": "MASK", "pbrMetallicRoughness": {"baseColorTexture": {"index": 0}}}])");
  fs::path file = fx.write();
  EXPECT_THAT(errorOf([&] { load(file); }),
              HasSubstr("fixture.gltf: images[0].uri: image file \"absent.png\" not found"));
}

}  // namespace
}  // namespace sb
