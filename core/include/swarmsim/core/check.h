// Three kinds of checks (Drake's DRAKE_DEMAND / DRAKE_ASSERT / DRAKE_THROW_UNLESS):
//
//   SWARMSIM_DEMAND(cond)            an internal invariant, checked in every build; on
//                                    failure prints "file:line: cond" and aborts.
//   SWARMSIM_ASSERT(cond)            the same, only in builds without NDEBUG (for checks
//                                    too costly for a hot loop); never has side effects.
//   SWARMSIM_THROW_UNLESS(cond, msg) a caller's input: throws std::invalid_argument(msg),
//                                    where msg says "key: what is wrong, what is allowed".
//
// Invariants abort because a broken one means the simulation can no longer be
// trusted; inputs throw because the caller can report them and carry on.
#pragma once

#include <stdexcept>
#include <string>

namespace swarmsim::internal {

/// Prints "file:line: condition failed: `condition`" (and `detail` if not empty) to
/// stderr and aborts.
[[noreturn]] void AbortOnFailedCheck(const char* condition, const char* file, int line,
                                     const std::string& detail);

}  // namespace swarmsim::internal

/// Aborts with the location if `condition` is false (every build).
#define SWARMSIM_DEMAND(condition)                                                  \
  do {                                                                              \
    if (!(condition))                                                               \
      ::swarmsim::internal::AbortOnFailedCheck(#condition, __FILE__, __LINE__, ""); \
  } while (0)

/// SWARMSIM_DEMAND with a message (a std::string expression, evaluated on failure only).
#define SWARMSIM_DEMAND_MSG(condition, message)                                          \
  do {                                                                                   \
    if (!(condition))                                                                    \
      ::swarmsim::internal::AbortOnFailedCheck(#condition, __FILE__, __LINE__, message); \
  } while (0)

#ifdef NDEBUG
/// Debug-only invariant (compiled out with NDEBUG).
#define SWARMSIM_ASSERT(condition) \
  do {                             \
  } while (0)
#else
/// Debug-only invariant (compiled out with NDEBUG).
#define SWARMSIM_ASSERT(condition) SWARMSIM_DEMAND(condition)
#endif

/// Throws std::invalid_argument(message) if `condition` is false.
#define SWARMSIM_THROW_UNLESS(condition, message)           \
  do {                                                      \
    if (!(condition)) throw std::invalid_argument(message); \
  } while (0)
