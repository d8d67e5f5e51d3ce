#include "swarmsim/core/check.h"

#include <cstdio>
#include <cstdlib>

namespace swarmsim::internal {

void AbortOnFailedCheck(const char* condition, const char* file, int line,
                        const std::string& detail) {
  std::fprintf(stderr, "%s:%d: condition failed: %s%s%s\n", file, line, condition,
               detail.empty() ? "" : ": ", detail.c_str());
  std::fflush(stderr);
  std::abort();
}

}  // namespace swarmsim::internal
