// The names of an enumeration, written once: EnumTable<E> maps every value to
// the lower-case name scenarios, logs and outputs use, and back. The scenario
// schema's allowed values, the error messages and the Python bindings all take
// their lists from the table.
//
//   const EnumTable<FlightMode>& FlightModeNames() {
//     static const EnumTable<FlightMode> table{{FlightMode::kDisarmed, "disarmed"}, ...};
//     return table;
//   }
#pragma once

#include <initializer_list>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "swarmsim/core/check.h"

namespace swarmsim {

/// Value <-> name table of enumeration E; entries keep their declaration order.
template <class E>
class EnumTable {
 public:
  /// One value and its name.
  struct Entry {
    E value;           ///< the enumerator
    std::string name;  ///< its name in scenarios and outputs
  };

  /// Every value of E with its name; values and names must be unique (checked).
  EnumTable(std::initializer_list<Entry> entries) : entries_(entries) {
    for (std::size_t i = 0; i < entries_.size(); ++i) {
      for (std::size_t j = 0; j < i; ++j) {
        SWARMSIM_DEMAND(entries_[i].value != entries_[j].value);
        SWARMSIM_DEMAND(entries_[i].name != entries_[j].name);
      }
    }
  }

  /// The name of `value`; aborts if the table lacks it (a table that misses an
  /// enumerator is a programming error).
  const std::string& Name(E value) const {
    for (const Entry& e : entries_) {
      if (e.value == value) return e.name;
    }
    SWARMSIM_DEMAND_MSG(
        false, "enumerator " + std::to_string(static_cast<long long>(value)) + " has no name");
    return entries_.front().name;  // not reached
  }

  /// The value named `name`, if any.
  std::optional<E> Find(std::string_view name) const {
    for (const Entry& e : entries_) {
      if (e.name == name) return e.value;
    }
    return std::nullopt;
  }

  /// The value named `name`; throws std::invalid_argument
  /// "<key>: '<name>' is not one of: a, b, c" otherwise.
  E Parse(std::string_view name, std::string_view key) const {
    if (std::optional<E> v = Find(name)) return *v;
    throw std::invalid_argument(std::string(key) + ": '" + std::string(name) +
                                "' is not one of: " + Joined());
  }

  /// Every name, in declaration order.
  std::vector<std::string> Names() const {
    std::vector<std::string> names;
    names.reserve(entries_.size());
    for (const Entry& e : entries_) names.push_back(e.name);
    return names;
  }

  /// Every name joined by `separator`.
  std::string Joined(std::string_view separator = ", ") const {
    std::string text;
    for (const Entry& e : entries_) {
      if (!text.empty()) text += separator;
      text += e.name;
    }
    return text;
  }

  /// The entries, in declaration order.
  const std::vector<Entry>& entries() const { return entries_; }

 private:
  std::vector<Entry> entries_;
};

}  // namespace swarmsim
