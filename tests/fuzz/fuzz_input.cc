#include "fuzz_input.h"

#include <sys/mman.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>

namespace swarmsim::fuzz {

std::string AsFile(const std::uint8_t* data, std::size_t size, int slot) {
  static int fds[2] = {-1, -1};
  int& fd = fds[slot];
  if (fd < 0) fd = ::memfd_create("swarmsim-fuzz", 0);
  if (fd < 0 || ::ftruncate(fd, 0) != 0) {
    std::perror("swarmsim fuzz: scratch file");
    std::abort();
  }
  for (std::size_t done = 0; done < size;) {
    const ssize_t n = ::pwrite(fd, data + done, size - done, static_cast<off_t>(done));
    if (n <= 0) {
      std::perror("swarmsim fuzz: scratch file");
      std::abort();
    }
    done += static_cast<std::size_t>(n);
  }
  return "/proc/self/fd/" + std::to_string(fd);
}

}  // namespace swarmsim::fuzz
