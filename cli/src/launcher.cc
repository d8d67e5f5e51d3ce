#include "swarmsim/cli/launcher.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstring>
#include <deque>
#include <fstream>
#include <stdexcept>
#include <thread>

extern char** environ;

namespace swarmsim::cli {

namespace {

std::string Describe(int status) {
  if (WIFEXITED(status)) return "exited with code " + std::to_string(WEXITSTATUS(status));
  if (WIFSIGNALED(status)) {
    int sig = WTERMSIG(status);
    return "was killed by signal " + std::to_string(sig) + " (" + strsignal(sig) + ")";
  }
  return "ended with status " + std::to_string(status);
}

}  // namespace

Launcher::~Launcher() { TerminateAll(500); }

void Launcher::Spawn(const ChildSpec& spec) {
  if (::access(spec.program.c_str(), X_OK) != 0) {
    throw std::runtime_error("cannot start " + spec.name + ": " + spec.program +
                             " is not an executable");
  }
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, spec.log_path.c_str(),
                                   O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO);
  std::vector<std::string> argv_text{spec.program};
  argv_text.insert(argv_text.end(), spec.args.begin(), spec.args.end());
  std::vector<char*> argv;
  for (std::string& a : argv_text) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = -1;
  int rc = ::posix_spawn(&pid, spec.program.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0) throw std::runtime_error("cannot start " + spec.name + ": " + std::strerror(rc));
  children_.push_back({spec, pid, true});
}

std::optional<ChildExit> Launcher::Reap() {
  std::optional<ChildExit> first;
  for (Child& c : children_) {
    if (!c.running) continue;
    int status = 0;
    if (::waitpid(c.pid, &status, WNOHANG) == c.pid) {
      c.running = false;
      if (!first) first = ChildExit{c.spec.name, Describe(status)};
    }
  }
  return first;
}

bool Launcher::AllExited() {
  Reap();
  for (const Child& c : children_) {
    if (c.running) return false;
  }
  return true;
}

void Launcher::Kill(const std::string& name) {
  for (Child& c : children_) {
    if (!c.running || c.spec.name != name) continue;
    ::kill(c.pid, SIGKILL);
    ::waitpid(c.pid, nullptr, 0);
    c.running = false;
  }
}

void Launcher::TerminateAll(int grace_ms) {
  if (AllExited()) return;
  for (const Child& c : children_) {
    if (c.running) ::kill(c.pid, SIGTERM);
  }
  auto until = std::chrono::steady_clock::now() + std::chrono::milliseconds(grace_ms);
  while (!AllExited() && std::chrono::steady_clock::now() < until) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  for (Child& c : children_) {
    if (!c.running) continue;
    ::kill(c.pid, SIGKILL);
    ::waitpid(c.pid, nullptr, 0);
    c.running = false;
  }
}

std::string Launcher::Tail(const std::string& name, int lines) const {
  for (const Child& c : children_) {
    if (c.spec.name != name) continue;
    std::ifstream in(c.spec.log_path);
    std::deque<std::string> last;
    for (std::string line; std::getline(in, line);) {
      last.push_back(line);
      if (static_cast<int>(last.size()) > lines) last.pop_front();
    }
    std::string text;
    for (const std::string& line : last) text += "  | " + line + "\n";
    return text;
  }
  return "";
}

}  // namespace swarmsim::cli
