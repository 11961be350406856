// What glTF animation reads, and its evaluation at a time t: accessors (shared with the loader), the node
// hierarchy, skins and clips.
#include "gltf_animation.h"

#include "shadowbench/vocabulary/diagnostics.h"

#include <glm/gtc/type_ptr.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>

namespace sb::gltf {

bool within(size_t offset, size_t length, size_t size) { return offset <= size && length <= size - offset; }

namespace {

std::string at(const char* array, size_t i) { return std::string(array) + "[" + std::to_string(i) + "]"; }

// ---- accessors ----

// Every accessor's element count is at most this: an accessor without a bufferView (all zeros) has no
// data to bound its count, and a few bytes of JSON could ask for terabytes. Sponza's largest accessor
// has 43k elements; 2^24 float positions are 192 MiB.
constexpr size_t kMaxAccessorElements = size_t(1) << 24;

const uint8_t* viewSpan(const Source& src, int view, size_t offset, size_t stride, size_t count,
                        size_t elemSize, const std::string& path) {
  const tinygltf::Model& model = src.model;
  if (view < 0 || static_cast<size_t>(view) >= model.bufferViews.size()) {
    throw InputError(src.displayName, path, "bufferView " + std::to_string(view) + " does not exist");
  }
  const tinygltf::BufferView& bv = model.bufferViews[view];
  if (bv.buffer < 0 || static_cast<size_t>(bv.buffer) >= model.buffers.size() ||
      !within(bv.byteOffset, bv.byteLength, model.buffers[bv.buffer].data.size())) {
    throw InputError(src.displayName, at("bufferViews", view), "lies outside its buffer");
  }
  // The last of `count` elements starts `stride * (count - 1)` bytes in and must be whole.
  size_t last = 0, end = 0;
  if (count > 0 && (__builtin_mul_overflow(stride, count - 1, &last) || __builtin_add_overflow(last, elemSize, &end) ||
                    !within(offset, end, bv.byteLength))) {
    throw InputError(src.displayName, path, "reads past the end of bufferView " + std::to_string(view));
  }
  return model.buffers[bv.buffer].data.data() + bv.byteOffset + offset;
}

template <class T>
T load(const uint8_t* p) {
  T v;
  std::memcpy(&v, p, sizeof(T));
  return v;
}

float componentAsFloat(const uint8_t* p, int type, bool normalized) {
  switch (type) {
    case TINYGLTF_COMPONENT_TYPE_FLOAT:
      return load<float>(p);
    case TINYGLTF_COMPONENT_TYPE_BYTE:
      return normalized ? std::max(load<int8_t>(p) / 127.0f, -1.0f) : load<int8_t>(p);
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
      return normalized ? load<uint8_t>(p) / 255.0f : load<uint8_t>(p);
    case TINYGLTF_COMPONENT_TYPE_SHORT:
      return normalized ? std::max(load<int16_t>(p) / 32767.0f, -1.0f) : load<int16_t>(p);
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT:
      return normalized ? load<uint16_t>(p) / 65535.0f : load<uint16_t>(p);
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
      return static_cast<float>(load<uint32_t>(p));
    default:
      return 0.0f;
  }
}

uint32_t componentAsUint(const uint8_t* p, int type) {
  switch (type) {
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
      return load<uint8_t>(p);
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT:
      return load<uint16_t>(p);
    default:
      return load<uint32_t>(p);
  }
}

bool isUnsignedInteger(int type) {
  return type == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE || type == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT ||
         type == TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT;
}

template <class T, class Convert>
std::vector<T> readAccessor(const Source& src, int index, int components, const std::string& path,
                            Convert convert) {
  if (index < 0 || static_cast<size_t>(index) >= src.model.accessors.size()) {
    throw InputError(src.displayName, path, "accessor " + std::to_string(index) + " does not exist");
  }
  const tinygltf::Accessor& a = src.model.accessors[index];
  std::string where = at("accessors", index);
  int nc = tinygltf::GetNumComponentsInType(static_cast<uint32_t>(a.type));
  if (nc != components) {
    throw InputError(src.displayName, path,
                     "accessor " + std::to_string(index) + " has " + std::to_string(nc) +
                         " components per element, expected " + std::to_string(components));
  }
  int cs = tinygltf::GetComponentSizeInBytes(static_cast<uint32_t>(a.componentType));
  if (cs <= 0 || a.componentType == TINYGLTF_COMPONENT_TYPE_DOUBLE ||
      a.componentType == TINYGLTF_COMPONENT_TYPE_INT) {
    throw InputError(src.displayName, where + ".componentType",
                     "unsupported component type " + std::to_string(a.componentType));
  }
  size_t elem = size_t(cs) * size_t(nc);
  if (a.count > kMaxAccessorElements) {
    throw InputError(src.displayName, where + ".count",
                     std::to_string(a.count) + " elements, more than the " + std::to_string(kMaxAccessorElements) +
                         " an accessor may have");
  }
  const uint8_t* p = nullptr;
  size_t stride = elem;
  if (a.bufferView >= 0) {
    if (src.model.bufferViews.size() > size_t(a.bufferView) && src.model.bufferViews[a.bufferView].byteStride)
      stride = src.model.bufferViews[a.bufferView].byteStride;
    p = viewSpan(src, a.bufferView, a.byteOffset, stride, a.count, elem, where);
  }
  std::vector<T> out(a.count * size_t(nc), T(0));  // an accessor without a bufferView is all zeros
  if (p) {
    for (size_t i = 0; i < a.count; ++i) {
      for (int c = 0; c < nc; ++c)
        out[i * nc + c] = convert(p + i * stride + size_t(c) * cs, a.componentType, a.normalized);
    }
  }
  if (a.sparse.isSparse) {
    if (a.sparse.count < 0 || static_cast<size_t>(a.sparse.count) > a.count) {
      throw InputError(src.displayName, where + ".sparse.count",
                       std::to_string(a.sparse.count) + " substitutions for " + std::to_string(a.count) + " elements");
    }
    auto n = static_cast<size_t>(a.sparse.count);
    int indexType = a.sparse.indices.componentType;
    int is = tinygltf::GetComponentSizeInBytes(static_cast<uint32_t>(indexType));
    if (!isUnsignedInteger(indexType)) {
      throw InputError(src.displayName, where + ".sparse.indices.componentType",
                       "must be an unsigned integer type");
    }
    const uint8_t* ip = viewSpan(src, a.sparse.indices.bufferView, size_t(a.sparse.indices.byteOffset),
                                 size_t(is), n, size_t(is), where + ".sparse.indices");
    const uint8_t* vp = viewSpan(src, a.sparse.values.bufferView, size_t(a.sparse.values.byteOffset), elem, n,
                                 elem, where + ".sparse.values");
    for (size_t k = 0; k < n; ++k) {
      uint32_t i = componentAsUint(ip + k * is, indexType);
      if (i >= a.count)
        throw InputError(src.displayName, where + ".sparse.indices",
                         "index " + std::to_string(i) + " is out of range");
      for (int c = 0; c < nc; ++c)
        out[i * nc + c] = convert(vp + k * elem + size_t(c) * cs, a.componentType, a.normalized);
    }
  }
  return out;
}

// ---- hierarchy and clips ----

Transform nodeTransform(const tinygltf::Node& n) {
  Transform t;
  if (n.translation.size() == 3) t.translation = {n.translation[0], n.translation[1], n.translation[2]};
  // glTF stores quaternions as x, y, z, w; glm's constructor takes w first.
  if (n.rotation.size() == 4) {
    t.rotation =
        glm::normalize(glm::quat(static_cast<float>(n.rotation[3]), static_cast<float>(n.rotation[0]),
                                 static_cast<float>(n.rotation[1]), static_cast<float>(n.rotation[2])));
  }
  if (n.scale.size() == 3) t.scale = {n.scale[0], n.scale[1], n.scale[2]};
  return t;
}

// The cofactor matrix of m's upper 3x3, det times its inverse transpose (how normals transform): cheaper
// than an inverse and defined for a singular blend. The caller corrects the sign and renormalises.
glm::mat3 cofactor(const glm::mat4& m) {
  glm::vec3 a(m[0]), b(m[1]), c(m[2]);
  return glm::mat3(glm::cross(b, c), glm::cross(c, a), glm::cross(a, b));
}

glm::vec4 sampleChannel(const Channel& ch, float t) {
  const std::vector<float>& times = ch.times;
  bool cubic = ch.interpolation == Interpolation::CubicSpline;
  auto value = [&](size_t k) { return cubic ? ch.values[3 * k + 1] : ch.values[k]; };
  if (t <= times.front()) return value(0);
  if (t >= times.back()) return value(times.size() - 1);
  size_t i = static_cast<size_t>(std::upper_bound(times.begin(), times.end(), t) - times.begin()) - 1;
  float dt = times[i + 1] - times[i];
  float s = dt > 0.0f ? (t - times[i]) / dt : 0.0f;
  switch (ch.interpolation) {
    case Interpolation::Step:
      return value(i);
    case Interpolation::Linear:
      if (ch.path == TargetPath::Rotation) {
        glm::quat a(ch.values[i].w, ch.values[i].x, ch.values[i].y, ch.values[i].z);
        glm::quat b(ch.values[i + 1].w, ch.values[i + 1].x, ch.values[i + 1].y, ch.values[i + 1].z);
        glm::quat q = glm::slerp(a, b, s);  // glTF asks for the shortest path; glm's slerp takes it
        return {q.x, q.y, q.z, q.w};
      }
      return glm::mix(ch.values[i], ch.values[i + 1], s);
    case Interpolation::CubicSpline: {
      // Hermite spline as the glTF spec gives it; tangents are scaled by the key interval.
      glm::vec4 p0 = ch.values[3 * i + 1], m0 = dt * ch.values[3 * i + 2];
      glm::vec4 p1 = ch.values[3 * (i + 1) + 1], m1 = dt * ch.values[3 * (i + 1)];
      float s2 = s * s, s3 = s2 * s;
      return (2 * s3 - 3 * s2 + 1) * p0 + (s3 - 2 * s2 + s) * m0 + (-2 * s3 + 3 * s2) * p1 + (s3 - s2) * m1;
    }
  }
  return value(i);
}

std::vector<std::vector<glm::mat4>> jointMatrices(const Rig& rig, const std::vector<glm::mat4>& world) {
  std::vector<std::vector<glm::mat4>> out(rig.skins.size());
  for (size_t s = 0; s < rig.skins.size(); ++s) {
    const Skin& skin = rig.skins[s];
    out[s].resize(skin.joints.size());
    for (size_t j = 0; j < skin.joints.size(); ++j) out[s][j] = world[skin.joints[j]] * skin.inverseBind[j];
  }
  return out;
}

// Skinned vertices are in part space already (glTF ignores the skinned node's own transform), so the
// state's skinned meshes are replaced and their instances stay at identity.
void skinAll(const Rig& rig, const std::vector<glm::mat4>& world, PartState& state) {
  if (rig.skinned.empty()) return;
  std::vector<std::vector<glm::mat4>> joints = jointMatrices(rig, world);
  for (const SkinnedMesh& sm : rig.skinned) {
    if (sm.mesh >= state.meshes.size() || !state.meshes[sm.mesh]) continue;
    state.meshes[sm.mesh] = std::make_shared<const Mesh>(skinMesh(*state.meshes[sm.mesh], joints[sm.skin]));
    if (sm.mesh < state.deformed.size()) state.deformed[sm.mesh] = 1;
  }
}

class GltfAnimation final : public Animation {
 public:
  GltfAnimation(std::shared_ptr<const Rig> rig, Clip clip, float speed, bool loop)
      : mRig(std::move(rig)), mClip(std::move(clip)), mSpeed(speed), mLoop(loop) {
    // Only instances under an animated node move; the others keep whatever transform they have.
    std::vector<uint8_t> animated(mRig->nodes.size(), 0);
    for (const Channel& ch : mClip.channels) animated[ch.node] = 1;
    for (int n : mRig->order) {
      int p = mRig->nodes[n].parent;
      if (p >= 0 && animated[p]) animated[n] = 1;
    }
    for (const RigidInstance& r : mRig->rigid) {
      if (animated[r.node]) mMoving.push_back(r);
    }
  }

  void apply(double t, PartState& state) const override {
    double clipT = t * static_cast<double>(mSpeed);
    if (mLoop && mClip.duration > 0.0f) {
      clipT = std::fmod(clipT, static_cast<double>(mClip.duration));
      if (clipT < 0.0) clipT += mClip.duration;
    }
    std::vector<Transform> local = restTransforms(*mRig);
    for (const Channel& ch : mClip.channels) {
      glm::vec4 v = sampleChannel(ch, static_cast<float>(clipT));
      Transform& tr = local[ch.node];
      switch (ch.path) {
        case TargetPath::Translation:
          tr.translation = glm::vec3(v);
          break;
        case TargetPath::Scale:
          tr.scale = glm::vec3(v);
          break;
        case TargetPath::Rotation:
          tr.rotation = glm::normalize(glm::quat(v.w, v.x, v.y, v.z));
          break;
      }
    }
    std::vector<glm::mat4> world = worldMatrices(*mRig, local);
    for (const RigidInstance& r : mMoving) {
      if (r.instance < state.instances.size()) state.instances[r.instance].partFromObject = world[r.node];
    }
    skinAll(*mRig, world, state);
  }

  bool deformsVertices() const override { return !mRig->skinned.empty(); }

 private:
  std::shared_ptr<const Rig> mRig;
  Clip mClip;
  float mSpeed;
  bool mLoop;
  std::vector<RigidInstance> mMoving;
};

}  // namespace

std::vector<float> readFloats(const Source& src, int accessor, int components, const std::string& path) {
  return readAccessor<float>(src, accessor, components, path, componentAsFloat);
}

std::vector<uint32_t> readUints(const Source& src, int accessor, int components, const std::string& path) {
  if (accessor >= 0 && static_cast<size_t>(accessor) < src.model.accessors.size() &&
      !isUnsignedInteger(src.model.accessors[accessor].componentType)) {
    throw InputError(src.displayName, path,
                     "accessor " + std::to_string(accessor) + " must hold unsigned integers");
  }
  return readAccessor<uint32_t>(src, accessor, components, path,
                                [](const uint8_t* p, int type, bool) { return componentAsUint(p, type); });
}

Rig buildRig(const Source& src) {
  const tinygltf::Model& model = src.model;
  Rig rig;
  rig.nodes.resize(model.nodes.size());
  for (size_t i = 0; i < model.nodes.size(); ++i) {
    const tinygltf::Node& n = model.nodes[i];
    RigNode& r = rig.nodes[i];
    if (n.matrix.size() == 16) {
      r.hasMatrix = true;
      float m[16];
      for (int k = 0; k < 16; ++k) m[k] = static_cast<float>(n.matrix[k]);
      r.matrix = glm::make_mat4(m);  // both column-major
    } else {
      r.rest = nodeTransform(n);
    }
  }
  for (size_t i = 0; i < model.nodes.size(); ++i) {
    const std::vector<int>& children = model.nodes[i].children;
    for (size_t k = 0; k < children.size(); ++k) {
      int c = children[k];
      std::string path = at("nodes", i) + "." + at("children", k);
      if (c < 0 || static_cast<size_t>(c) >= rig.nodes.size()) {
        throw InputError(src.displayName, path, "node " + std::to_string(c) + " does not exist");
      }
      if (rig.nodes[c].parent >= 0 || static_cast<size_t>(c) == i) {
        throw InputError(src.displayName, path,
                         "node " + std::to_string(c) + " has more than one parent; glTF nodes form a forest");
      }
      rig.nodes[c].parent = static_cast<int>(i);
    }
  }
  // Breadth-first from the roots puts every parent before its children; a node never reached is on a cycle.
  for (size_t i = 0; i < rig.nodes.size(); ++i) {
    if (rig.nodes[i].parent < 0) rig.order.push_back(static_cast<int>(i));
  }
  for (size_t k = 0; k < rig.order.size(); ++k) {
    for (int c : model.nodes[rig.order[k]].children) rig.order.push_back(c);
  }
  if (rig.order.size() != rig.nodes.size()) {
    throw InputError(src.displayName, "nodes", "the node hierarchy has a cycle");
  }
  for (size_t s = 0; s < model.skins.size(); ++s) {
    const tinygltf::Skin& in = model.skins[s];
    Skin skin;
    for (size_t j = 0; j < in.joints.size(); ++j) {
      if (in.joints[j] < 0 || static_cast<size_t>(in.joints[j]) >= rig.nodes.size()) {
        throw InputError(src.displayName, at("skins", s) + "." + at("joints", j),
                         "node " + std::to_string(in.joints[j]) + " does not exist");
      }
      skin.joints.push_back(in.joints[j]);
    }
    skin.inverseBind.assign(skin.joints.size(), glm::mat4(1.0f));
    if (in.inverseBindMatrices >= 0) {
      std::string path = at("skins", s) + ".inverseBindMatrices";
      std::vector<float> m = readFloats(src, in.inverseBindMatrices, 16, path);
      if (m.size() / 16 < skin.joints.size()) {
        throw InputError(src.displayName, path,
                         "has " + std::to_string(m.size() / 16) + " matrices for " +
                             std::to_string(skin.joints.size()) + " joints");
      }
      for (size_t j = 0; j < skin.joints.size(); ++j) skin.inverseBind[j] = glm::make_mat4(&m[16 * j]);
    }
    rig.skins.push_back(std::move(skin));
  }
  return rig;
}

std::vector<Transform> restTransforms(const Rig& rig) {
  std::vector<Transform> local(rig.nodes.size());
  for (size_t i = 0; i < rig.nodes.size(); ++i) local[i] = rig.nodes[i].rest;
  return local;
}

std::vector<glm::mat4> worldMatrices(const Rig& rig, const std::vector<Transform>& local) {
  std::vector<glm::mat4> world(rig.nodes.size(), glm::mat4(1.0f));
  for (int n : rig.order) {
    const RigNode& node = rig.nodes[n];
    glm::mat4 m = node.hasMatrix ? node.matrix : local[n].matrix();
    world[n] = node.parent >= 0 ? world[node.parent] * m : m;
  }
  return world;
}

Clip buildClip(const Source& src, int animation, const Rig& rig) {
  const tinygltf::Animation& in = src.model.animations[animation];
  std::string base = at("animations", static_cast<size_t>(animation));
  Clip clip;
  clip.name = in.name;
  for (size_t c = 0; c < in.channels.size(); ++c) {
    const tinygltf::AnimationChannel& ch = in.channels[c];
    std::string path = base + "." + at("channels", c);
    Channel out;
    if (ch.target_path == "translation")
      out.path = TargetPath::Translation;
    else if (ch.target_path == "rotation")
      out.path = TargetPath::Rotation;
    else if (ch.target_path == "scale")
      out.path = TargetPath::Scale;
    else
      continue;  // "weights" drive morph targets, which are not supported; an extension's path likewise
    if (ch.target_node < 0) continue;  // glTF leaves such a channel to an extension
    if (static_cast<size_t>(ch.target_node) >= rig.nodes.size()) {
      throw InputError(src.displayName, path + ".target.node",
                       "node " + std::to_string(ch.target_node) + " does not exist");
    }
    if (rig.nodes[ch.target_node].hasMatrix) {
      throw InputError(
          src.displayName, path + ".target.node",
          "node " + std::to_string(ch.target_node) +
              " is given by a matrix; glTF allows animating only translation/rotation/scale nodes");
    }
    out.node = ch.target_node;
    if (ch.sampler < 0 || static_cast<size_t>(ch.sampler) >= in.samplers.size()) {
      throw InputError(src.displayName, path + ".sampler",
                       "sampler " + std::to_string(ch.sampler) + " does not exist");
    }
    const tinygltf::AnimationSampler& sampler = in.samplers[ch.sampler];
    std::string samplerPath = base + "." + at("samplers", static_cast<size_t>(ch.sampler));
    if (sampler.interpolation == "STEP")
      out.interpolation = Interpolation::Step;
    else if (sampler.interpolation == "CUBICSPLINE")
      out.interpolation = Interpolation::CubicSpline;
    else if (sampler.interpolation.empty() || sampler.interpolation == "LINEAR")
      out.interpolation = Interpolation::Linear;
    else {
      throw InputError(src.displayName, samplerPath + ".interpolation",
                       "expected LINEAR, STEP or CUBICSPLINE, found \"" + sampler.interpolation + "\"");
    }
    out.times = readFloats(src, sampler.input, 1, samplerPath + ".input");
    if (out.times.empty()) throw InputError(src.displayName, samplerPath + ".input", "has no keys");
    if (!std::is_sorted(out.times.begin(), out.times.end())) {
      throw InputError(src.displayName, samplerPath + ".input", "key times must increase");
    }
    int components = out.path == TargetPath::Rotation ? 4 : 3;
    std::vector<float> v = readFloats(src, sampler.output, components, samplerPath + ".output");
    size_t perKey = out.interpolation == Interpolation::CubicSpline ? 3 : 1;
    if (v.size() != out.times.size() * perKey * components) {
      throw InputError(src.displayName, samplerPath + ".output",
                       "has " + std::to_string(v.size() / components) + " values for " +
                           std::to_string(out.times.size()) + " keys");
    }
    out.values.resize(v.size() / components, glm::vec4(0.0f));
    for (size_t k = 0; k < out.values.size(); ++k) {
      for (int i = 0; i < components; ++i) out.values[k][i] = v[k * components + i];
    }
    clip.duration = std::max(clip.duration, out.times.back());
    clip.channels.push_back(std::move(out));
  }
  return clip;
}

Mesh skinMesh(const Mesh& rest, const std::vector<glm::mat4>& jointMatrices) {
  Mesh out = rest;
  size_t n = std::min({rest.positions.size(), rest.joints.size(), rest.weights.size()});
  bool normals = rest.normals.size() == rest.positions.size();
  for (size_t v = 0; v < n; ++v) {
    const glm::uvec4& j = rest.joints[v];
    const glm::vec4& w = rest.weights[v];
    glm::mat4 m = w.x * jointMatrices[j.x] + w.y * jointMatrices[j.y] + w.z * jointMatrices[j.z] +
                  w.w * jointMatrices[j.w];
    // A vertex bound to no joint (all weights zero, invalid glTF) stays where it is rather than collapsing.
    if (w.x + w.y + w.z + w.w <= 0.0f) m = glm::mat4(1.0f);
    out.positions[v] = glm::vec3(m * glm::vec4(rest.positions[v], 1.0f));
    if (normals) {
      glm::mat3 c = cofactor(m);
      float det = glm::dot(glm::vec3(m[0]), glm::cross(glm::vec3(m[1]), glm::vec3(m[2])));
      glm::vec3 nn = c * rest.normals[v] * (det < 0.0f ? -1.0f : 1.0f);
      float len = glm::length(nn);
      out.normals[v] = len > 0.0f ? nn / len : rest.normals[v];
    }
  }
  return out;
}

std::shared_ptr<const Animation> makeGltfAnimation(std::shared_ptr<const Rig> rig, Clip clip, float speed,
                                                   bool loop) {
  return std::make_shared<GltfAnimation>(std::move(rig), std::move(clip), speed, loop);
}

void poseAtRest(const Rig& rig, PartState& state) {
  skinAll(rig, worldMatrices(rig, restTransforms(rig)), state);
}

}  // namespace sb::gltf
