// How many radio messages of each type an agent sent or received: the
// `agents[].sent` / `agents[].received` metrics of the modules whose protocols
// name their message types in an EnumTable.
#pragma once

#include <cstddef>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "swarmsim/core/check.h"
#include "swarmsim/core/enum_table.h"

namespace swarmsim::agent {

/// Message counts by type, for message types named in an EnumTable.
template <class Type>
class MessageCounts {
 public:
  /// No message yet of any type of `names` (not owned: the table must outlive the counts).
  explicit MessageCounts(const EnumTable<Type>& names)
      : names_(&names), counts_(names.entries().size(), 0) {}

  /// Counts one message of `type`, which the table must name (aborts otherwise).
  void Add(Type type) {
    const auto& entries = names_->entries();
    for (std::size_t i = 0; i < entries.size(); ++i) {
      if (entries[i].value == type) {
        ++counts_[i];
        return;
      }
    }
    SWARMSIM_DEMAND_MSG(
        false, "message type " + std::to_string(static_cast<long long>(type)) + " has no name");
  }

  /// {type name: count} with every type of the table (0 for the types never counted).
  nlohmann::json Json() const {
    nlohmann::json counts = nlohmann::json::object();
    for (std::size_t i = 0; i < counts_.size(); ++i) counts[names_->entries()[i].name] = counts_[i];
    return counts;
  }

 private:
  const EnumTable<Type>* names_;
  std::vector<int> counts_;  // by the table's entry index
};

}  // namespace swarmsim::agent
