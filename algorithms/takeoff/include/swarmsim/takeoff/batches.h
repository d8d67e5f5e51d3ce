// Take-off batches (thesis §5.1.3.2): groups of UAVs whose paths do not
// conflict, so that each group may take off at once.
#pragma once

#include <span>
#include <vector>

#include "swarmsim/core/enum_table.h"
#include "swarmsim/takeoff/conflicts.h"

namespace swarmsim::takeoff {

// How to group.
enum class BatchMethod {
  kRecursiveGrouping,  // the thesis's recursive split into G1 / G2 (Fig. 5.5)
  kDsatur,             // graph colouring of the conflict graph, DSatur order
  kBest,               // both; the one with fewer batches (DSatur on a tie)
};

// A grouping of UAVs 0..n−1.
struct Batching {
  std::vector<std::vector<int>> batches;    // in take-off order, UAV ids ascending in each
  BatchMethod used = BatchMethod::kDsatur;  // method whose batches these are
  int recursive_batches = -1;               // batches recursive grouping needed (−1: not run)
  int dsatur_batches = -1;                  // batches DSatur needed (−1: not run)
};

// Thesis grouping: UAVs in id order; a UAV conflicting with a UAV of the
// current set that is not already set aside goes to G2, else to G1; G1 is a
// batch; repeat on G2 until it holds at most one UAV.
std::vector<std::vector<int>> RecursiveGrouping(int n, std::span<const UavPair> conflicts);

// DSatur colouring: repeatedly colour the uncoloured UAV with the most
// distinct neighbour colours (ties: most conflicts, then lowest id) with the
// smallest colour its neighbours lack; batch k = colour k.
std::vector<std::vector<int>> DsaturBatches(int n, std::span<const UavPair> conflicts);

// Batches of UAVs 0..n−1 with the chosen method. Aborts if a batch would
// contain a conflicting pair (an internal invariant). Throws
// std::invalid_argument if a pair is out of range or has a == b.
Batching MakeBatches(int n, std::span<const UavPair> conflicts, BatchMethod method);

// The names used in scenario files: "recursive", "dsatur", "best".
const EnumTable<BatchMethod>& BatchMethodNames();

}  // namespace swarmsim::takeoff
