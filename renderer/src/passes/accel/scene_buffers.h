#pragma once
// The scene on the device: every mesh's vertices, UVs and (Morton-sorted) triangles in shared buffers,
// and the mesh, material, texture and instance tables the shaders read. Uploaded once per scene; a mesh
// that an animation deformed gets its positions rewritten in place (same vertex count) so its BLAS can
// be refitted; a change of topology re-uploads everything.
#include "passes/pass.h"
#include "shadowbench/scene/scene.h"
#include "vk/descriptors.h"

#include <memory>
#include <vector>

namespace sb::passes {

struct MeshRange {
  uint32_t firstVertex = 0;
  uint32_t vertexCount = 0;
  uint32_t firstIndex = 0;
  uint32_t indexCount = 0;
  uint32_t material = 0;
  MaterialKind kind = MaterialKind::Opaque;
  bool dynamic = false;  // some animation deforms it: built with ALLOW_UPDATE
};

class SceneBuffers {
 public:
  explicit SceneBuffers(const vk::Device& device) : mDevice(device) {}

  // Returns true when the upload was (re)done from scratch, i.e. BLASes must be (re)created.
  bool update(const Scene& scene, const FrameGeometry& geometry);
  // The raster instance table for this frame, with last frame's transforms for motion vectors.
  void updateInstances(const FrameGeometry& geometry);
  void bind(vk::FrameDescriptors& descriptors) const;
  // Inside a raster pass, its pipeline and set bound: every instance the raster draws, in FrameGeometry
  // order, each with its index and `camera` (PushConstants). Translucent geometry is not drawn: it
  // writes no depth, in the G-buffer (as in the talk) and in a shadow map (which cannot count layers).
  void drawRaster(VkCommandBuffer cmd, const vk::FrameDescriptors& descriptors, uint32_t camera) const;

  const std::vector<MeshRange>& meshes() const { return mRanges; }
  const vk::Buffer& positions() const { return mPositions; }
  const vk::Buffer& uvs() const { return mUvs; }
  const vk::Buffer& indices() const { return mIndices; }
  uint32_t instanceCount() const { return mInstanceCount; }
  uint32_t instanceMesh(uint32_t i) const { return mInstanceMeshes[i]; }
  // Meshes whose positions changed this frame (refit candidates).
  const std::vector<uint8_t>& changed() const { return mChanged; }

  static const SlotTable& slots();

 private:
  void uploadAll(const Scene& scene, const FrameGeometry& geometry);
  const vk::Device& mDevice;
  std::vector<std::shared_ptr<const Mesh>> mHeld;  // the mesh each range holds, to notice replaced meshes
  std::vector<std::vector<uint32_t>> mSortedIndices;  // kept: a deformed mesh keeps its triangle order
  std::vector<MeshRange> mRanges;
  std::vector<uint8_t> mChanged;
  std::vector<glm::mat4> mPrevTransforms;
  uint32_t mInstanceCount = 0;
  std::vector<uint32_t> mInstanceMeshes;
  vk::Buffer mPositions, mUvs, mIndices, mMeshTable, mMaterials, mTextures, mTexels, mInstances;
};

}  // namespace sb::passes
