#include "swarmsim/takeoff/batches.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <set>
#include <stdexcept>
#include <string>
#include <tuple>

namespace swarmsim::takeoff {
namespace {

using Adjacency = std::vector<std::vector<int>>;

Adjacency BuildAdjacency(int n, std::span<const UavPair> conflicts) {
  Adjacency adj(n);
  for (const UavPair& c : conflicts) {
    if (c.a < 0 || c.b < 0 || c.a >= n || c.b >= n || c.a == c.b) {
      throw std::invalid_argument("takeoff: conflict (" + std::to_string(c.a) + ", " +
                                  std::to_string(c.b) + ") is not a pair of distinct UAVs in 0.." +
                                  std::to_string(n - 1));
    }
    adj[c.a].push_back(c.b);
    adj[c.b].push_back(c.a);
  }
  for (auto& a : adj) {
    std::sort(a.begin(), a.end());
    a.erase(std::unique(a.begin(), a.end()), a.end());
  }
  return adj;
}

// Invariant: no batch holds a conflicting pair and every UAV is in one batch.
void CheckBatches(int n, const Adjacency& adj, const std::vector<std::vector<int>>& batches,
                  const char* method) {
  std::vector<int> batch_of(n, -1);
  for (std::size_t b = 0; b < batches.size(); ++b) {
    for (int u : batches[b]) {
      if (batch_of[u] != -1) {
        std::fprintf(stderr, "takeoff: %s put UAV %d in two batches\n", method, u);
        std::abort();
      }
      batch_of[u] = static_cast<int>(b);
    }
  }
  for (int u = 0; u < n; ++u) {
    if (batch_of[u] < 0) {
      std::fprintf(stderr, "takeoff: %s left UAV %d without a batch\n", method, u);
      std::abort();
    }
    for (int v : adj[u]) {
      if (batch_of[v] == batch_of[u]) {
        std::fprintf(stderr, "takeoff: %s batch %d holds conflicting UAVs %d and %d\n", method,
                     batch_of[u], u, v);
        std::abort();
      }
    }
  }
}

std::vector<std::vector<int>> Recursive(int n, const Adjacency& adj) {
  std::vector<std::vector<int>> batches;
  std::vector<int> current(n);
  for (int u = 0; u < n; ++u) current[u] = u;
  std::vector<char> member(n, 0), in_g2(n, 0);
  while (!current.empty()) {
    if (current.size() == 1) {
      batches.push_back(current);
      break;
    }
    for (int u : current) {
      member[u] = 1;
      in_g2[u] = 0;
    }
    std::vector<int> g1, g2;
    for (int u : current) {
      // A conflict is still open if its partner is in the current set and
      // has not been set aside in G2 already (Fig. 5.6: UAV 2 joins A
      // because its conflict with UAV 1 was solved by moving UAV 1 to B).
      const bool open =
          std::any_of(adj[u].begin(), adj[u].end(), [&](int v) { return member[v] && !in_g2[v]; });
      if (open) {
        in_g2[u] = 1;
        g2.push_back(u);
      } else {
        g1.push_back(u);
      }
    }
    for (int u : current) member[u] = 0;
    if (g1.empty()) {
      // Impossible: the last UAV of the set can only go to G2 through a
      // partner in G1.
      std::fprintf(stderr, "takeoff: recursive grouping found no conflict-free UAV among %zu\n",
                   current.size());
      std::abort();
    }
    batches.push_back(std::move(g1));
    current = std::move(g2);
  }
  return batches;
}

std::vector<std::vector<int>> Dsatur(int n, const Adjacency& adj) {
  std::vector<int> colour(n, -1);
  std::vector<std::vector<int>> neighbour_colours(n);  // distinct, sorted
  // Ordered by (−saturation, −degree, id): begin() is the next UAV to colour.
  using Key = std::tuple<int, int, int>;
  std::set<Key> queue;
  for (int u = 0; u < n; ++u) queue.insert({0, -static_cast<int>(adj[u].size()), u});
  int colours = 0;
  while (!queue.empty()) {
    const int u = std::get<2>(*queue.begin());
    queue.erase(queue.begin());
    const std::vector<int>& used = neighbour_colours[u];
    int c = 0;
    while (c < static_cast<int>(used.size()) && used[c] == c) ++c;  // smallest missing colour
    colour[u] = c;
    colours = std::max(colours, c + 1);
    for (int v : adj[u]) {
      if (colour[v] >= 0) continue;
      std::vector<int>& nc = neighbour_colours[v];
      const auto it = std::lower_bound(nc.begin(), nc.end(), c);
      if (it != nc.end() && *it == c) continue;
      queue.erase({-static_cast<int>(nc.size()), -static_cast<int>(adj[v].size()), v});
      nc.insert(it, c);
      queue.insert({-static_cast<int>(nc.size()), -static_cast<int>(adj[v].size()), v});
    }
  }
  std::vector<std::vector<int>> batches(colours);
  for (int u = 0; u < n; ++u) batches[colour[u]].push_back(u);
  return batches;
}

}  // namespace

std::vector<std::vector<int>> RecursiveGrouping(int n, std::span<const UavPair> conflicts) {
  return Recursive(n, BuildAdjacency(n, conflicts));
}

std::vector<std::vector<int>> DsaturBatches(int n, std::span<const UavPair> conflicts) {
  return Dsatur(n, BuildAdjacency(n, conflicts));
}

Batching MakeBatches(int n, std::span<const UavPair> conflicts, BatchMethod method) {
  const Adjacency adj = BuildAdjacency(n, conflicts);
  Batching out;
  std::vector<std::vector<int>> recursive, dsatur;
  if (method != BatchMethod::kDsatur) {
    recursive = Recursive(n, adj);
    CheckBatches(n, adj, recursive, "recursive grouping");
    out.recursive_batches = static_cast<int>(recursive.size());
  }
  if (method != BatchMethod::kRecursiveGrouping) {
    dsatur = Dsatur(n, adj);
    CheckBatches(n, adj, dsatur, "DSatur");
    out.dsatur_batches = static_cast<int>(dsatur.size());
  }
  const bool take_recursive = method == BatchMethod::kRecursiveGrouping ||
                              (method == BatchMethod::kBest && recursive.size() < dsatur.size());
  out.used = take_recursive ? BatchMethod::kRecursiveGrouping : BatchMethod::kDsatur;
  out.batches = take_recursive ? std::move(recursive) : std::move(dsatur);
  return out;
}

const EnumTable<BatchMethod>& BatchMethodNames() {
  static const EnumTable<BatchMethod> names{{BatchMethod::kRecursiveGrouping, "recursive"},
                                            {BatchMethod::kDsatur, "dsatur"},
                                            {BatchMethod::kBest, "best"}};
  return names;
}

}  // namespace swarmsim::takeoff
