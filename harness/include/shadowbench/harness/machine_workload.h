#pragma once
// The machine's own yardstick (docs/history.md, "Costs normalised to the machine"). Every run
// measures, in its own process and on its own device, one fixed workload through the renderer and
// one fixed Embree loop, and keeps the times with the run. A shared CI machine that is slower
// tonight (another job, a thermal limit, a different host behind the same label) makes every pass
// and the workload slower together; a pass that got slower by itself changes its ratio to the
// workload. Cost series are analysed both raw and as that ratio.
#include "shadowbench/harness/engines.h"

#include <functional>
#include <map>
#include <string>

namespace sb {

// The workloads' names, as RunInfo::workloadMs, report.json and the store key them.
inline constexpr const char* kWorkloadRenderer = "renderer";    // one frame's passes, lower quartile
inline constexpr const char* kWorkloadReference = "reference";  // the Embree loop, lower quartile

// The fixed scenario both workloads draw: a blocker over a plane under a soft sun, 160x90, one
// ray per pixel. Never change it without starting new series: every stored ratio is relative to it.
Scenario machineWorkloadScenario();

// Times the renderer's frames of machineWorkloadScenario() (warm-up first) and, when given,
// `embreeLoopMs` (one timed repetition of the fixed Embree loop, in ms: the harness does not know
// Embree) a few times; the lower quartile of each, keyed as above.
std::map<std::string, double> measureMachineWorkload(RendererEngine& renderer, const std::function<double()>& embreeLoopMs);

}  // namespace sb
