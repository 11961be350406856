#include "embree_scene.h"

#include "embree_device.h"
#include "filters.h"

#include <cstring>

namespace sb::reference {

float GeometryData::alphaAt(uint32_t primitive, float u, float v) const {
  if (!texture) return alphaFactor;
  glm::vec2 uv(0.0f);
  if (!mesh->uvs.empty()) {
    const uint32_t* idx = &mesh->indices[3 * static_cast<size_t>(primitive)];
    // Embree's barycentrics: the hit is (1 - u - v) p0 + u p1 + v p2.
    uv = (1.0f - u - v) * mesh->uvs[idx[0]] + u * mesh->uvs[idx[1]] + v * mesh->uvs[idx[2]];
  }
  return alphaFactor * texture->alphaAt(uv);
}

namespace {

RTCScene buildBlas(RTCDevice device, const Mesh& mesh, GeometryData& data) {
  RTCGeometry geometry = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_TRIANGLE);
  // Embree-owned buffers rather than shared ones: Embree reads 16 bytes at the last vertex, beyond
  // the end of a std::vector<glm::vec3>.
  auto* vertices = static_cast<float*>(rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                                                               sizeof(glm::vec3), mesh.positions.size()));
  std::memcpy(vertices, mesh.positions.data(), mesh.positions.size() * sizeof(glm::vec3));
  auto* indices = static_cast<uint32_t*>(rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                                                 3 * sizeof(uint32_t), mesh.triangleCount()));
  std::memcpy(indices, mesh.indices.data(), mesh.triangleCount() * 3 * sizeof(uint32_t));
  if (data.kind != MaterialKind::Opaque) installFilters(geometry, data);
  rtcCommitGeometry(geometry);
  RTCScene blas = rtcNewScene(device);
  rtcSetSceneBuildQuality(blas, RTC_BUILD_QUALITY_HIGH);
  rtcAttachGeometryByID(blas, geometry, 0);
  rtcReleaseGeometry(geometry);
  rtcCommitScene(blas);
  return blas;
}

}  // namespace

EmbreeScene::EmbreeScene(const Scene& scene, FrameGeometry frame) : mFrame(std::move(frame)) {
  RTCDevice device = embreeDevice();
  const size_t meshCount = mFrame.meshes.size();
  mGeometry.resize(meshCount);  // sized once: the filters hold pointers into it
  mBlas.assign(meshCount, nullptr);
  for (size_t i = 0; i < meshCount; ++i) {
    const Mesh& mesh = *mFrame.meshes[i];
    const Material& material = scene.materials.at(mesh.material);
    GeometryData& data = mGeometry[i];
    data.mesh = &mesh;
    data.kind = material.kind;
    mHasTranslucent = mHasTranslucent || (material.kind == MaterialKind::Translucent && mesh.triangleCount() > 0);
    data.alphaCutoff = material.alphaCutoff;
    data.alphaFactor = material.baseColorFactor.a;
    if (material.baseColorTexture >= 0) data.texture = &scene.textures.at(static_cast<size_t>(material.baseColorTexture));
    if (mesh.triangleCount() > 0) mBlas[i] = buildBlas(device, mesh, data);
  }
  mTop = rtcNewScene(device);
  mNormalFromObject.reserve(mFrame.instances.size());
  for (size_t i = 0; i < mFrame.instances.size(); ++i) {
    const FrameInstance& fi = mFrame.instances[i];
    mNormalFromObject.push_back(glm::transpose(glm::inverse(glm::mat3(fi.worldFromObject))));
    if (!mBlas.at(fi.mesh)) continue;
    RTCGeometry instance = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_INSTANCE);
    rtcSetGeometryInstancedScene(instance, mBlas[fi.mesh]);
    rtcSetGeometryTransform(instance, 0, RTC_FORMAT_FLOAT4X4_COLUMN_MAJOR, &fi.worldFromObject[0][0]);
    rtcCommitGeometry(instance);
    rtcAttachGeometryByID(mTop, instance, static_cast<unsigned>(i));
    rtcReleaseGeometry(instance);
  }
  rtcCommitScene(mTop);
  checkEmbree("building the Embree scene");
}

EmbreeScene::~EmbreeScene() {
  if (mTop) rtcReleaseScene(mTop);
  for (RTCScene blas : mBlas) {
    if (blas) rtcReleaseScene(blas);
  }
}

WorldTriangle EmbreeScene::triangle(uint32_t instance, uint32_t primitive) const {
  const FrameInstance& fi = mFrame.instances[instance];
  const Mesh& mesh = *mFrame.meshes[fi.mesh];
  const uint32_t* idx = &mesh.indices[3 * static_cast<size_t>(primitive)];
  auto world = [&](uint32_t v) { return glm::vec3(fi.worldFromObject * glm::vec4(mesh.positions[v], 1.0f)); };
  return {world(idx[0]), world(idx[1]), world(idx[2])};
}

glm::vec3 EmbreeScene::geometricNormal(uint32_t instance, uint32_t primitive) const {
  const FrameInstance& fi = mFrame.instances[instance];
  const Mesh& mesh = *mFrame.meshes[fi.mesh];
  const uint32_t* idx = &mesh.indices[3 * static_cast<size_t>(primitive)];
  const glm::vec3& a = mesh.positions[idx[0]];
  glm::vec3 objectNormal = glm::cross(mesh.positions[idx[1]] - a, mesh.positions[idx[2]] - a);
  glm::vec3 n = mNormalFromObject[instance] * objectNormal;
  float len = glm::length(n);
  return len > 0.0f ? n / len : glm::vec3(0.0f, 1.0f, 0.0f);
}

}  // namespace sb::reference
