#include "run_helpers.h"

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

namespace swarmsim::testing {

namespace fs = std::filesystem;

namespace {
std::string Command(const std::string& args) {
  return std::string(SWARMSIM_SOURCE_DIR) + "/tests/netns-exec.sh " + SWARMSIM_BIN_DIR + "/swarmsim " + args;
}
}  // namespace

CommandResult Swarmsim(const std::string& args) { return Shell("$SWARMSIM " + args); }

CommandResult Shell(const std::string& script) {
  CommandResult result;
  auto start = std::chrono::steady_clock::now();
  std::string quoted;
  for (char c : script) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
  std::string command = "SWARMSIM=" + std::string(SWARMSIM_BIN_DIR) + "/swarmsim " + SWARMSIM_SOURCE_DIR +
                        "/tests/netns-exec.sh sh -c '" + quoted + "' 2>&1";
  FILE* pipe = ::popen(command.c_str(), "r");
  std::array<char, 4096> buffer;
  while (std::size_t n = std::fread(buffer.data(), 1, buffer.size(), pipe)) {
    result.output.append(buffer.data(), n);
  }
  int status = ::pclose(pipe);
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  result.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

int SwarmsimInBackground(const std::string& args, const std::string& log) {
  pid_t pid = ::fork();
  if (pid == 0) {
    std::string command = "exec " + Command(args) + " >" + log + " 2>&1";
    ::execl("/bin/sh", "sh", "-c", command.c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  return pid;
}

int Wait(int pid) {
  int status = 0;
  ::waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::string FreshDir(const std::string& name) {
  fs::path dir = fs::path(SWARMSIM_BIN_DIR).parent_path() / "test-runs" / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir.string();
}

std::string ReadFile(const std::string& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

std::string TestScenario(const std::string& file) {
  return std::string(SWARMSIM_SOURCE_DIR) + "/tests/scenarios/" + file;
}

int ParticipantPid(const std::string& program, const std::string& out_dir) {
  for (int attempt = 0; attempt < 1000; ++attempt) {
    for (const auto& entry : fs::directory_iterator("/proc")) {
      const std::string cmdline = ReadFile(entry.path().string() + "/cmdline");
      if (cmdline.find(program) == std::string::npos) continue;
      // Arguments are NUL-separated: match "--out\0<dir>\0".
      std::string wanted = std::string("--out") + '\0' + out_dir + '\0';
      if (cmdline.find(wanted) != std::string::npos) return std::stoi(entry.path().filename().string());
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return -1;
}

std::vector<nlohmann::json> Events(const std::string& out, const std::string& kind) {
  std::vector<nlohmann::json> found;
  std::istringstream lines(ReadFile(out + "/events.jsonl"));
  for (std::string line; std::getline(lines, line);) {
    nlohmann::json e = nlohmann::json::parse(line);
    if (e["kind"] == kind) found.push_back(e);
  }
  return found;
}

}  // namespace swarmsim::testing
