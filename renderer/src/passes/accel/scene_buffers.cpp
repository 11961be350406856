#include "passes/accel/scene_buffers.h"

#include "shared/host_device.h"
#include "vk/morton.h"

#include <cstring>

namespace sb::passes {

namespace {

constexpr VkBufferUsageFlags kGeometryUsage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_VERTEX_BUFFER_BIT |
                                              VK_BUFFER_USAGE_INDEX_BUFFER_BIT |
                                              VK_BUFFER_USAGE_ACCELERATION_STRUCTURE_BUILD_INPUT_READ_ONLY_BIT_KHR;

uint32_t kindCode(MaterialKind k) {
  switch (k) {
    case MaterialKind::Opaque: return shared::kMaterialOpaque;
    case MaterialKind::AlphaTested: return shared::kMaterialAlphaTested;
    case MaterialKind::Translucent: return shared::kMaterialTranslucent;
  }
  return shared::kMaterialOpaque;
}

}  // namespace

const SlotTable& SceneBuffers::slots() {
  static const SlotTable t = {
      {"meshes", shared::kBindMeshes, SlotUse::Output, "per mesh: first index, vertex offset, material"},
      {"indices", shared::kBindIndices, SlotUse::Output, "triangles, Morton-sorted per mesh"},
      {"uvs", shared::kBindUvs, SlotUse::Output, "per vertex"},
      {"materials", shared::kBindMaterials, SlotUse::Output, "kind, cutoff, base colour, texture"},
      {"textures", shared::kBindTextures, SlotUse::Output, "texture table"},
      {"texels", shared::kBindTexels, SlotUse::Output, "RGBA8 texels, row 0 at the top"},
      {"instances", shared::kBindInstances, SlotUse::Output, "raster instances: transform, last frame's, mesh"},
  };
  return t;
}

bool SceneBuffers::update(const Scene& scene, const FrameGeometry& g) {
  // The same scene means the same mesh objects (held below, so their addresses cannot be reused by a
  // later scene), except where an animation deformed one: then only its positions change.
  bool same = mHeld.size() == g.meshes.size();
  for (size_t i = 0; same && i < g.meshes.size(); ++i) {
    const Mesh& m = *g.meshes[i];
    bool deformed = i < g.deformed.size() && g.deformed[i] != 0;
    same = (deformed || g.meshes[i] == mHeld[i]) && m.positions.size() == mRanges[i].vertexCount &&
           m.indices.size() == mRanges[i].indexCount;
  }
  mChanged.assign(g.meshes.size(), 0);
  if (!same) {
    uploadAll(scene, g);
    return true;
  }
  for (size_t i = 0; i < g.meshes.size(); ++i) {
    if (g.meshes[i] == mHeld[i]) continue;  // same mesh object: nothing moved
    const Mesh& m = *g.meshes[i];
    vk::upload(mDevice, mPositions, m.positions.data(), m.positions.size() * sizeof(glm::vec3),
               mRanges[i].firstVertex * sizeof(glm::vec3));
    mHeld[i] = g.meshes[i];
    mChanged[i] = 1;
  }
  return false;
}

void SceneBuffers::uploadAll(const Scene& scene, const FrameGeometry& g) {
  mHeld.clear();
  mRanges.clear();
  mSortedIndices.clear();
  mPrevTransforms.clear();
  // Meshes some animation deforms keep ALLOW_UPDATE for refits.
  std::vector<uint8_t> dynamicMesh(g.meshes.size(), 0);
  for (const FrameInstance& inst : g.instances) {
    const ScenePart& part = scene.parts[inst.part];
    for (const auto& a : part.animations) {
      if (a->deformsVertices()) dynamicMesh[inst.mesh] = 1;
    }
  }
  std::vector<glm::vec3> positions;
  std::vector<glm::vec2> uvs;
  std::vector<uint32_t> indices;
  std::vector<shared::GpuMesh> table;
  for (size_t i = 0; i < g.meshes.size(); ++i) {
    const Mesh& m = *g.meshes[i];
    MeshRange r;
    r.firstVertex = static_cast<uint32_t>(positions.size());
    r.vertexCount = static_cast<uint32_t>(m.positions.size());
    r.firstIndex = static_cast<uint32_t>(indices.size());
    r.indexCount = static_cast<uint32_t>(m.indices.size());
    r.material = m.material;
    r.kind = scene.materials.at(m.material).kind;
    r.dynamic = dynamicMesh[i] != 0;
    positions.insert(positions.end(), m.positions.begin(), m.positions.end());
    if (m.uvs.size() == m.positions.size()) {
      uvs.insert(uvs.end(), m.uvs.begin(), m.uvs.end());
    } else {
      uvs.resize(positions.size(), glm::vec2(0.0f));
    }
    // Sorting the index buffer (not the vertices) keeps UVs indexed by vertex: gl_PrimitiveID reads the
    // sorted triangle directly and needs no remap table.
    mSortedIndices.push_back(vk::mortonSortTriangles(m.positions, m.indices));
    indices.insert(indices.end(), mSortedIndices.back().begin(), mSortedIndices.back().end());
    table.push_back({r.firstIndex, r.firstVertex, r.material, 0});
    mRanges.push_back(r);
    mHeld.push_back(g.meshes[i]);
  }
  std::vector<shared::GpuMaterial> materials;
  for (const Material& m : scene.materials) {
    materials.push_back({m.baseColorFactor, m.alphaCutoff, m.baseColorTexture, kindCode(m.kind), 0});
  }
  std::vector<shared::GpuTexture> textures;
  std::vector<uint32_t> texels;
  for (const Texture& t : scene.textures) {
    textures.push_back({static_cast<uint32_t>(texels.size()), t.width, t.height, 0});
    size_t n = static_cast<size_t>(t.width) * t.height;
    size_t first = texels.size();
    texels.resize(first + n);
    std::memcpy(texels.data() + first, t.rgba.data(), n * 4);  // RGBA bytes -> little-endian uint, R low
  }
  auto upload = [&](vk::Buffer& b, const void* data, size_t bytes, VkBufferUsageFlags usage) {
    b = vk::Buffer();
    vk::ensureSize(b, mDevice, bytes, usage);
    vk::upload(mDevice, b, data, bytes);
  };
  upload(mPositions, positions.data(), positions.size() * sizeof(glm::vec3), kGeometryUsage);
  upload(mUvs, uvs.data(), uvs.size() * sizeof(glm::vec2), kGeometryUsage);
  upload(mIndices, indices.data(), indices.size() * sizeof(uint32_t), kGeometryUsage);
  upload(mMeshTable, table.data(), table.size() * sizeof(shared::GpuMesh), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT);
  upload(mMaterials, materials.data(), materials.size() * sizeof(shared::GpuMaterial), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT);
  upload(mTextures, textures.data(), textures.size() * sizeof(shared::GpuTexture), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT);
  upload(mTexels, texels.data(), texels.size() * sizeof(uint32_t), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT);
  mChanged.assign(g.meshes.size(), 1);
}

void SceneBuffers::updateInstances(const FrameGeometry& g) {
  std::vector<shared::GpuInstance> out;
  bool havePrev = mPrevTransforms.size() == g.instances.size();
  for (size_t i = 0; i < g.instances.size(); ++i) {
    const FrameInstance& fi = g.instances[i];
    shared::GpuInstance gi{};
    gi.worldFromObject = fi.worldFromObject;
    gi.prevWorldFromObject = havePrev ? mPrevTransforms[i] : fi.worldFromObject;
    gi.mesh = fi.mesh;
    gi.material = mRanges[fi.mesh].material;
    out.push_back(gi);
  }
  mPrevTransforms.clear();
  for (const FrameInstance& fi : g.instances) mPrevTransforms.push_back(fi.worldFromObject);
  vk::ensureSize(mInstances, mDevice, out.size() * sizeof(shared::GpuInstance), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT,
                 vk::Memory::Upload);
  mInstances.write(out.data(), out.size() * sizeof(shared::GpuInstance));
  mInstanceCount = static_cast<uint32_t>(out.size());
  mInstanceMeshes.clear();
  for (const FrameInstance& fi : g.instances) mInstanceMeshes.push_back(fi.mesh);
}

void SceneBuffers::bind(vk::FrameDescriptors& d) const {
  d.bindBuffer(shared::kBindMeshes, mMeshTable);
  d.bindBuffer(shared::kBindIndices, mIndices);
  d.bindBuffer(shared::kBindUvs, mUvs);
  d.bindBuffer(shared::kBindMaterials, mMaterials);
  d.bindBuffer(shared::kBindTextures, mTextures);
  d.bindBuffer(shared::kBindTexels, mTexels);
  d.bindBuffer(shared::kBindInstances, mInstances);
}

void SceneBuffers::drawRaster(VkCommandBuffer cmd, const vk::FrameDescriptors& descriptors, uint32_t camera) const {
  VkBuffer vbs[2] = {mPositions.handle(), mUvs.handle()};
  VkDeviceSize offsets[2] = {0, 0};
  vkCmdBindVertexBuffers(cmd, 0, 2, vbs, offsets);
  vkCmdBindIndexBuffer(cmd, mIndices.handle(), 0, VK_INDEX_TYPE_UINT32);
  // The instance table was written in FrameGeometry order.
  for (uint32_t i = 0; i < mInstanceCount; ++i) {
    const MeshRange& r = mRanges[mInstanceMeshes[i]];
    if (r.kind == MaterialKind::Translucent) continue;
    shared::PushConstants pc{i, 0, camera, 0};
    vkCmdPushConstants(cmd, descriptors.layout(), vk::FrameDescriptors::kStages, 0, sizeof(pc), &pc);
    vkCmdDrawIndexed(cmd, r.indexCount, 1, r.firstIndex, static_cast<int32_t>(r.firstVertex), 0);
  }
}

}  // namespace sb::passes
