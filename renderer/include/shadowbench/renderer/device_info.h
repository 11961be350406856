#pragma once
// What the renderer says about devices and failures, apart from the Renderer itself, so the Vulkan
// layer (renderer/src/vk/) can use these types without including the renderer's public face.
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace sb {

// A device or rendering failure (no suitable device, a Vulkan error): the CLI's exit code 3.
class RenderError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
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

struct ValidationCounts {
  bool enabled = false;  // the layer was found and its messenger installed
  uint32_t errors = 0;
  uint32_t warnings = 0;
  std::vector<std::string> messages;  // the first few, for test output
};

// Every physical device the loader reports, with what each lacks for ray tracing.
std::vector<DeviceInfo> listDevices();

}  // namespace sb
