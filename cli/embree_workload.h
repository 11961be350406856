#pragma once
// The Embree half of the machine workload (harness/machine_workload.h): a fixed loop of occlusion
// queries over the workload's scene, built once.
#include <functional>

namespace sb::cli {

// One timed repetition per call, in ms: 65,536 rays from a grid on the ground toward the sun,
// rtcOccluded1 each, single-threaded (so the figure follows one core's speed, as lavapipe's
// threads do not).
std::function<double()> embreeWorkloadLoop();

}  // namespace sb::cli
