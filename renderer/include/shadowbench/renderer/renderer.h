#pragma once
// The Vulkan ray-tracing renderer, as the harness sees it: pick a device, render frames of a scenario,
// get the named buffers, per-pass times and counters back. Vulkan stays behind this header.
#include "shadowbench/renderer/frame_result.h"
#include "shadowbench/scene/scenario.h"
#include "shadowbench/scene/scene.h"

#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace sb {

// A device or rendering failure (no suitable device, a Vulkan error): the CLI's exit code 3.
class RenderError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// How the shadow pass traces its rays: the ray-tracing pipeline (raygen, anyhit and miss shaders; the
// main path), or ray queries from compute shaders (VK_KHR_ray_query; an optional variant that gives the
// same results, for devices and drivers where it is the faster or the only working path).
enum class ShadowTracing : uint8_t { Pipeline, RayQuery };

struct RendererOptions {
  std::string device;  // a name substring or an index into listDevices(); empty: best available
  // Enable VK_LAYER_KHRONOS_validation (when installed) and count its messages. Also turned on by the
  // environment variable SHADOWBENCH_VALIDATION=1.
  bool validation = false;
  // Also set by the environment variable SHADOWBENCH_SHADOW_TRACING=ray_query (or =pipeline).
  ShadowTracing shadowTracing = ShadowTracing::Pipeline;
  // Copy through staging buffers even where device-local memory is host-visible (lavapipe), so the
  // path a discrete GPU takes is exercised here. Also set by SHADOWBENCH_FORCE_STAGING=1.
  bool forceStaging = false;
};

struct DeviceInfo {
  uint32_t index = 0;
  std::string name;
  std::string type;  // discrete, integrated, virtual, cpu, other
  std::string apiVersion;
  std::string driverName;
  std::string driverInfo;
  std::string driverVersion;  // decoded by vendor convention
  std::string mesaVersion;    // from driverInfo, empty when not Mesa
  bool rayTracing = false;    // every required extension and feature is there
  bool rayQuery = false;
  // How the renderer reaches device-local buffers on it: "mapped" (the memory is host-visible too) or
  // "staged" (copies through staging buffers; also where RendererOptions::forceStaging says so).
  std::string uploads;
  std::vector<std::string> missing;  // required extensions and features it lacks
};

// Every physical device the loader reports, with what each lacks for ray tracing.
std::vector<DeviceInfo> listDevices();

struct ValidationCounts {
  bool enabled = false;  // the layer was found and its messenger installed
  uint32_t errors = 0;
  uint32_t warnings = 0;
  std::vector<std::string> messages;  // the first few, for test output
};

class Renderer {
 public:
  explicit Renderer(const RendererOptions& options);
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  const DeviceInfo& device() const;
  // Frame `frame` of the scenario (its time and jitter); frames render in any order, but motion vectors
  // and AS reuse assume increasing frames. Throws RenderError.
  FrameResult renderFrame(const Scenario& scenario, const Scene& scene, uint32_t frame);
  ValidationCounts validation() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> mImpl;
};

}  // namespace sb
