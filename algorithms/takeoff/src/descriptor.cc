#include "swarmsim/takeoff/descriptor.h"

#include "swarmsim/takeoff/takeoff_agent_params.h"

namespace swarmsim::takeoff {

const scenario::ModuleDescriptor& Descriptor() {
  using scenario::MetricKind;
  static const scenario::ModuleDescriptor descriptor{
      .name = "takeoff",
      .doc = "The distributed take-off into a formation (thesis ch. 5, docs/takeoff.md).",
      .program = "swarmsim-takeoff",
      .params = TakeoffAgentTable().schema(),
      .metrics = {{"uavs_in_slot", MetricKind::kCount, "UAVs that reached their air slot"},
                  {"plan.uavs", MetricKind::kCount, "UAVs in the master's plan"},
                  {"plan.procedure", MetricKind::kValue, "procedure planned (params.procedure)"},
                  {"plan.steps", MetricKind::kCount, "take-off steps (batches) of the plan"},
                  {"plan.conflicts", MetricKind::kCount, "conflicting pairs of flight paths"},
                  {"plan.recursive_batches", MetricKind::kCount,
                   "batches the recursive grouping needs (-1: not run)"},
                  {"plan.dsatur_batches", MetricKind::kCount, "batches DSatur needs (-1: not run)"},
                  {"plan.total_distance_m", MetricKind::kValue,
                   "summed ground-to-slot distance of the assignment [m]"},
                  {"plan.potential_collisions", MetricKind::kCount,
                   "crossing ground-to-slot segments of the assignment"},
                  {"plan.planning_cpu_s", MetricKind::kHost, "the master's CPU time to plan [s]"},
                  {"plan.takeoff_time_s", MetricKind::kTime,
                   "from the first release to every UAV in its slot [s]"},
                  {"agents[].master", MetricKind::kValue, "true for the master"},
                  {"agents[].step", MetricKind::kCount, "the UAV's take-off step (-1: no plan)"},
                  {"agents[].in_slot_s", MetricKind::kTime,
                   "when the UAV reached its slot [s] (-1: never)"}},
  };
  return descriptor;
}

}  // namespace swarmsim::takeoff
