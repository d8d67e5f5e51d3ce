#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <iostream>
#include <vector>

#include "swarmsim/cli/commands.h"
#include "swarmsim/cli/host.h"
#include "swarmsim/cli/python_module.h"

namespace swarmsim::cli {

int DelegateToPython(int argc, char** argv) {
  try {
    const std::string python = PythonInterpreter(ExecutableDir(), HostEnv);
    std::vector<std::string> args{python, "-m", "swarmsim"};
    for (int i = 1; i < argc; ++i) args.emplace_back(argv[i]);
    std::vector<char*> cargs;
    for (std::string& a : args) cargs.push_back(a.data());
    cargs.push_back(nullptr);
    ::execv(python.c_str(), cargs.data());
    std::cerr << "swarmsim: cannot start " << python << ": " << std::strerror(errno) << "\n";
  } catch (const std::exception& e) {
    std::cerr << "swarmsim: " << e.what() << "\n";
  }
  return 2;
}

}  // namespace swarmsim::cli
