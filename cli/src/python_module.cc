#include "swarmsim/cli/python_module.h"

#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <system_error>

#include "swarmsim/core/params.h"
#include "swarmsim/scenario/catalogue.h"

namespace swarmsim::cli {

namespace fs = std::filesystem;

namespace {

struct PythonParams {
  std::string script;  // a .py file (relative to the scenario file) or a dotted module name
  YAML::Node args;     // free-form map handed to the script as context.args
};

const params::Table<PythonParams>& PythonTable() {
  using P = PythonParams;
  static const auto table =
      params::Table<P>()
          .Text("script", &P::script,
                "the agent module: a .py file (relative to the scenario file) or a dotted module "
                "name")
          .Required()
          .Free("args", &P::args, "free-form map handed to the script as `context.args`");
  return table;
}

// Whether `params.script` names a file (a .py file or a path) rather than a dotted module.
bool IsScriptFile(const std::string& script) {
  return script.find('/') != std::string::npos || script.ends_with(".py");
}

// `params.script`: a .py path relative to the scenario file, or a dotted module name.
std::string ScriptPath(const std::string& script, const std::string& scenario_path) {
  if (!IsScriptFile(script)) return script;
  fs::path path(script);
  if (path.is_relative()) path = fs::absolute(scenario_path).parent_path() / path;
  return path.lexically_normal().string();
}

// A script given as a file must exist (a dotted module name is looked up when the run
// starts, by the interpreter).
// Whether `name` is a dotted Python module name ("pkg.agents").
bool IsModuleName(const std::string& name) {
  bool start = true;  // at the start of a part
  for (const char c : name) {
    const bool letter = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_';
    const bool digit = c >= '0' && c <= '9';
    if (c == '.' && !start) {
      start = true;
    } else if (letter || (digit && !start)) {
      start = false;
    } else {
      return false;
    }
  }
  return !start;
}

void Check(scenario::CheckContext& c, int i) {
  const std::string script = c.resolved()["modules"][i]["params"]["script"].as<std::string>();
  const std::string key = "modules[" + std::to_string(i) + "].params.script";
  if (!IsScriptFile(script)) {
    if (!IsModuleName(script)) {
      c.Error(key, "'" + script +
                       "' is neither a .py file nor a dotted Python module name (e.g. "
                       "my_agents or pkg.agents)");
    }
    return;
  }
  std::error_code ec;
  if (!fs::is_regular_file(ScriptPath(script, c.path()), ec)) {
    c.Error(key, "no such file '" + script + "' (relative paths start at the input file's folder)");
  }
}

}  // namespace

std::string PythonInterpreter(const std::string& bin_dir, const scenario::EnvLookup& env) {
  if (env) {
    if (std::optional<std::string> python = env("SWARMSIM_PYTHON"); python && !python->empty()) {
      return *python;
    }
  }
  // The source tree holding the build folder holding bin/.
  const fs::path venv = fs::path(bin_dir) / ".." / ".." / ".venv" / "bin" / "python";
  // Not canonical: a venv interpreter is a symlink that must be started through the venv.
  if (fs::exists(venv)) return venv.lexically_normal().string();
  throw std::runtime_error(
      "module: python needs an interpreter with the swarmsim package: set SWARMSIM_PYTHON "
      "or run scripts/setup-deps.sh (creates " +
      venv.lexically_normal().string() + ")");
}

const scenario::ModuleDescriptor& PythonModuleDescriptor() {
  static const scenario::ModuleDescriptor descriptor{
      .name = "python",
      .doc = "A module written in Python, run by `python -m swarmsim.module` (docs/python.md).",
      .program = "python",
      .launch =
          [](const YAML::Node& entry, const scenario::LaunchContext& context) {
            const PythonParams params = PythonTable().Bind(entry["params"]);
            return scenario::Launch{
                PythonInterpreter(context.bin_dir, context.env),
                {"-m", "swarmsim.module", ScriptPath(params.script, context.scenario_path)}};
          },
      .params = PythonTable().schema(),
      .sends_commands = true,
      .check = Check,
  };
  return descriptor;
}

}  // namespace swarmsim::cli
