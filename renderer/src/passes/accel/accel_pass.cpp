#include "passes/accel/accel_pass.h"

#include "shared/host_device.h"

namespace sb::passes {

const SlotTable& AccelPass::slots() {
  static const SlotTable t = {
      {"tlas", shared::kBindTlas, SlotUse::Output, "the frame's TLAS over every instance"},
  };
  return t;
}

void AccelPass::record(VkCommandBuffer cmd, FrameContext& frame) {
  const SceneBuffers& buffers = frame.sceneBuffers;
  const FrameGeometry& geometry = frame.geometry;
  vk::PassTimer& timer = frame.timer;
  FrameCounters& counters = frame.counters;
  const auto& ranges = buffers.meshes();
  if (frame.rebuilt) {
    mBlas.clear();
    for (const MeshRange& r : ranges) {
      vk::BlasGeometry g;
      g.vertices = buffers.positions().address() + r.firstVertex * sizeof(glm::vec3);
      g.vertexCount = r.vertexCount;
      g.indices = buffers.indices().address() + r.firstIndex * sizeof(uint32_t);
      g.triangleCount = r.indexCount / 3;
      g.noDuplicateAnyHit = r.kind == MaterialKind::Translucent;
      g.allowUpdate = r.dynamic;
      mBlas.push_back(std::make_unique<vk::Blas>(mDevice, g));
    }
  }
  bool anyBlas = false;
  for (size_t i = 0; i < mBlas.size(); ++i) {
    if (!mBlas[i]->built() || buffers.changed()[i]) {
      if (!anyBlas) timer.begin(cmd, Pass::Blas);
      anyBlas = true;
      // debug.blas_refit false: a deformed mesh's BLAS is built anew each frame, into the same memory.
      bool refit = mBlas[i]->built() && frame.scenario.renderer.debug.blasRefit;
      mBlas[i]->record(cmd, refit);
      (refit && ranges[i].dynamic ? counters.blasRefit : counters.blasBuilt)++;
    }
  }
  if (anyBlas) {
    // BLAS writes must land before the TLAS build reads them.
    vk::memoryBarrier(cmd, VK_PIPELINE_STAGE_2_ACCELERATION_STRUCTURE_BUILD_BIT_KHR, VK_ACCESS_2_ACCELERATION_STRUCTURE_WRITE_BIT_KHR,
                      VK_PIPELINE_STAGE_2_ACCELERATION_STRUCTURE_BUILD_BIT_KHR, VK_ACCESS_2_ACCELERATION_STRUCTURE_READ_BIT_KHR);
    timer.end(cmd, Pass::Blas);
  }
  std::vector<glm::vec3> meshCentres;  // object-space bounds centre per mesh: the instances' sort key
  for (const auto& m : geometry.meshes) {
    Bounds b = m->bounds();
    meshCentres.push_back(b.empty() ? glm::vec3(0.0f) : 0.5f * (b.lo + b.hi));
  }
  std::vector<vk::TlasInstance> instances;
  for (const FrameInstance& fi : geometry.instances) {
    vk::TlasInstance t;
    t.worldFromObject = fi.worldFromObject;
    t.blas = mBlas[fi.mesh]->address();
    t.customIndex = fi.mesh;
    const MeshRange& r = ranges[fi.mesh];
    t.sbtOffset = r.kind == MaterialKind::Opaque        ? shared::kHitGroupOpaque
                  : r.kind == MaterialKind::AlphaTested ? shared::kHitGroupAlphaTested
                                                        : shared::kHitGroupTranslucent;
    t.worldCentre = glm::vec3(fi.worldFromObject * glm::vec4(meshCentres[fi.mesh], 1.0f));
    instances.push_back(t);
    counters.triangles += r.indexCount / 3;
  }
  timer.begin(cmd, Pass::Tlas);
  mTlas.record(cmd, std::move(instances));
  // The TLAS must be complete before any ray is traced against it.
  vk::memoryBarrier(cmd, VK_PIPELINE_STAGE_2_ACCELERATION_STRUCTURE_BUILD_BIT_KHR, VK_ACCESS_2_ACCELERATION_STRUCTURE_WRITE_BIT_KHR,
                    VK_PIPELINE_STAGE_2_RAY_TRACING_SHADER_BIT_KHR, VK_ACCESS_2_ACCELERATION_STRUCTURE_READ_BIT_KHR);
  timer.end(cmd, Pass::Tlas);
  for (const auto& b : mBlas) {
    counters.blasBytes += b->bytes();
    counters.scratchBytes += b->scratchBytes();
  }
  counters.tlasBytes = mTlas.bytes();
  counters.scratchBytes += mTlas.scratchBytes();
  // Bound now, while no recorded command buffer uses the set (this one does not bind it): the Frame
  // submission's passes trace against it.
  frame.tlas = mTlas.handle();
  frame.descriptors.bindTlas(frame.tlas);
}

}  // namespace sb::passes
