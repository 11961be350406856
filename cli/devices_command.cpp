// `shadowbench devices`: every Vulkan device, and for each whether it can run the ray-traced renderer or
// which extensions and features it lacks.
#include "commands.h"

#include "shadowbench/renderer/renderer.h"

#include <iostream>

namespace sb::cli {

namespace {

int runDevices() {
  std::vector<DeviceInfo> devices;
  try {
    devices = listDevices();
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return kExitScenarioError;
  }
  if (devices.empty()) {
    std::cerr << "error: the Vulkan loader reports no devices\n";
    return kExitScenarioError;
  }
  for (const DeviceInfo& d : devices) {
    std::cout << d.index << ": " << d.name << " (" << d.type << ", Vulkan " << d.apiVersion << ")\n";
    std::cout << "   driver: " << d.driverName << " " << d.driverVersion;
    if (!d.mesaVersion.empty()) std::cout << ", Mesa " << d.mesaVersion;
    std::cout << " [" << d.driverInfo << "]\n";
    std::cout << "   device-local buffers: " << d.uploads << "\n";
    if (d.rayTracing) {
      std::cout << "   ray tracing: yes" << (d.rayQuery ? " (ray query: yes)" : " (ray query: no)") << "\n";
    } else {
      std::cout << "   ray tracing: no, missing:";
      for (const std::string& m : d.missing) std::cout << " " << m;
      std::cout << "\n";
    }
  }
  return kExitOk;
}

}  // namespace

Command addDevicesCommand(CLI::App& app) {
  CLI::App* sub = app.add_subcommand("devices", "List Vulkan devices and whether each can run the ray-traced renderer");
  return {sub, [] { return runDevices(); }};
}

}  // namespace sb::cli
