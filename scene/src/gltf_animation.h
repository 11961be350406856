#pragma once
// Private to the glTF loader. gltf_loader.cpp reads accessors, meshes, materials and nodes;
// gltf_animation.cpp builds the node hierarchy, skins and clips from the same model and evaluates them.
// The Rig is plain data so an animation can outlive the tinygltf model it came from.
#include "shadowbench/scene/scene.h"

// shadowbench decodes images with OpenImageIO, so tinygltf's stb_image glue is left out. Both macros
// only remove free-function declarations; the TinyGLTF class layout is the same as in the shared library.
#ifndef TINYGLTF_NO_STB_IMAGE
#define TINYGLTF_NO_STB_IMAGE
#endif
#ifndef TINYGLTF_NO_STB_IMAGE_WRITE
#define TINYGLTF_NO_STB_IMAGE_WRITE
#endif
#include <tiny_gltf.h>

#include <memory>
#include <string>
#include <vector>

namespace sb::gltf {

// The model and how errors name its file.
struct Source {
  const tinygltf::Model& model;
  const std::string& displayName;
};

// Whether `length` bytes at `offset` lie within `size`, without the sum wrapping around: glTF offsets
// and lengths are 64-bit values the file chooses.
bool within(size_t offset, size_t length, size_t size);

// Accessor `accessor` as `components` values per element, sparse substitution applied. Normalised
// integers map to [0, 1] or [-1, 1]; other integers convert as they are (KHR_mesh_quantization).
// `path` is the JSON path of the field that referenced the accessor, for errors.
std::vector<float> readFloats(const Source& src, int accessor, int components, const std::string& path);
// Integer accessors (indices, JOINTS_n): unsigned byte, short or int components.
std::vector<uint32_t> readUints(const Source& src, int accessor, int components, const std::string& path);

struct RigNode {
  int parent = -1;
  bool hasMatrix = false;  // glTF forbids animating a node given by a matrix
  glm::mat4 matrix{1.0f};
  Transform rest;
};

struct Skin {
  std::vector<int> joints;             // node indices
  std::vector<glm::mat4> inverseBind;  // one per joint
};

struct SkinnedMesh {
  uint32_t mesh = 0;  // index into the part's meshes; a skinned node's primitives never share one
  int skin = 0;
};

struct RigidInstance {
  uint32_t instance = 0;  // index into the part's instances
  int node = 0;
};

struct Rig {
  std::vector<RigNode> nodes;
  std::vector<int> order;  // every node, each after its parent
  std::vector<Skin> skins;
  std::vector<SkinnedMesh> skinned;  // filled by the loader
  std::vector<RigidInstance> rigid;  // filled by the loader
};

// Nodes and skins of the model. Throws InputError for a node with two parents, a cycle, or a bad joint.
Rig buildRig(const Source& src);
// Part-space (glTF scene-space) matrix of every node, `local` giving each TRS node's transform.
std::vector<glm::mat4> worldMatrices(const Rig& rig, const std::vector<Transform>& local);
std::vector<Transform> restTransforms(const Rig& rig);

enum class TargetPath : uint8_t { Translation, Rotation, Scale };
enum class Interpolation : uint8_t { Linear, Step, CubicSpline };

struct Channel {
  int node = 0;
  TargetPath path = TargetPath::Translation;
  Interpolation interpolation = Interpolation::Linear;
  std::vector<float> times;
  // xyz for translation and scale, xyzw for rotation; CUBICSPLINE stores in-tangent, value, out-tangent per
  // key.
  std::vector<glm::vec4> values;
};

struct Clip {
  std::string name;
  std::vector<Channel> channels;
  float duration = 0.0f;  // the last key time over all channels
};

// Clip `animation` of the model. Morph-target weight channels are skipped (morphs are not supported).
Clip buildClip(const Source& src, int animation, const Rig& rig);

// `rest` skinned by per-joint matrices (jointWorld * inverseBind): positions and normals replaced,
// everything else copied.
Mesh skinMesh(const Mesh& rest, const std::vector<glm::mat4>& jointMatrices);

// Must be the part's first animation: it writes animated nodes' instance transforms outright.
std::shared_ptr<const Animation> makeGltfAnimation(std::shared_ptr<const Rig> rig, Clip clip, float speed,
                                                   bool loop);
// Skins every skinned mesh of `state` at the rest pose: what a viewer shows for a file with skins but
// no clip selected, baked once at load so the part stays static.
void poseAtRest(const Rig& rig, PartState& state);

}  // namespace sb::gltf
