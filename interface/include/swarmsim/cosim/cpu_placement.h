// Where the processes of a run execute. A run is a chain of short steps in
// which every participant works and then waits for the slowest. Left to
// itself, the scheduler wakes them all on the CPU that just went idle and runs
// them one after another there (measured on 2 vCPUs: the 100-UAV MUSCOP bench
// kept one CPU 35 % idle). Pinning them to different CPUs lets their steps
// overlap, but a wake-up across CPUs costs more than one on the same CPU, so
// pinning only pays when the steps hold real work. LoadPlacement decides from
// the measured work. Placement changes wall time only, never a result.
#pragma once

#include <sys/types.h>

#include <cstdint>
#include <map>
#include <vector>

namespace swarmsim::cosim {

/// The CPUs this process may run on (its affinity mask), ascending.
std::vector<int> AllowedCpus();

/// Pins process `pid` (0 = this process) to `cpu`, or lets it run on any of
/// `AllowedCpus()` for `cpu` < 0. False if the system refused.
bool PinToCpu(pid_t pid, int cpu);

/// CPU of the coordinator (index 0) and of each participant (index 1 + j) for
/// participant j's work per step `work_ns[j]` [ns]. The participants go
/// longest first onto the least loaded CPU
/// of `cpus` (LPT, ties to the lower index). The coordinator works between
/// the steps, not beside them, so it is not balanced: it goes to the CPU
/// holding the most participants (ties: the less loaded), where most of the
/// wake-ups of its STEP stay on its own CPU (measured on the 100-UAV MUSCOP
/// bench: 22-25x there, 20x next to netsim alone).
std::vector<int> BalancedPlacement(const std::vector<std::int64_t>& work_ns,
                                   const std::vector<int>& cpus);

/// The largest total participant work on one CPU under `placement` (laid out
/// as BalancedPlacement's) [ns].
std::int64_t Makespan(const std::vector<std::int64_t>& work_ns, const std::vector<int>& placement);

/// Pins the processes of a run by their participants' measured work and
/// re-pins when the work moves. The coordinator is this process.
class LoadPlacement {
 public:
  /// Below this much work per step in the busiest participant [ns], the
  /// processes are left to the scheduler: same-CPU wake-ups are then worth more.
  static constexpr std::int64_t kMinWorkNs = 40'000;

  /// One participant: its id on the bus and its process.
  struct Process {
    std::int32_t id;
    pid_t pid;
  };

  /// The run's participants, placed with the coordinator over `cpus`.
  LoadPlacement(std::vector<Process> participants, std::vector<int> cpus);

  /// Feeds each participant's cumulative model time so far by id [ns] after
  /// `steps` steps (Coordinator::busy_ns(); a missing id counts as 0). The
  /// first call only records them. Later calls re-place the processes by the
  /// work per step since the previous call if that shortens the busiest CPU's
  /// by more than 10 % (or unpin them under kMinWorkNs). Returns true if it
  /// changed anything.
  bool Update(const std::map<std::int32_t, std::int64_t>& busy_ns, std::int64_t steps);

  /// The current CPU of the coordinator (index 0) and of each participant
  /// (index 1 + j, in the constructor's order); -1: not pinned.
  const std::vector<int>& placement() const { return placement_; }

 private:
  void Apply(const std::vector<int>& placement);

  std::vector<Process> participants_;
  std::vector<int> cpus_;
  std::vector<int> placement_;
  std::vector<std::int64_t> last_work_ns_;
  std::int64_t last_steps_ = -1;  // -1: no call yet
};

}  // namespace swarmsim::cosim
