#include "swarmsim/scenario/overrides.h"

#include <algorithm>
#include <cctype>

#include "swarmsim/core/text.h"
#include "swarmsim/scenario/scenario.h"

namespace swarmsim::scenario {

namespace {

[[noreturn]] void Refuse(const std::string& text, const std::string& problem) {
  throw ScenarioError({"--set " + text + ": " + problem});
}

bool IsIndex(const std::string& segment) {
  return !segment.empty() && std::all_of(segment.begin(), segment.end(),
                                         [](unsigned char c) { return std::isdigit(c); });
}

}  // namespace

Override ParseOverride(const std::string& text) {
  const std::size_t eq = text.find('=');
  if (eq == std::string::npos) Refuse(text, "expected key.path=value");
  Override o;
  o.text = text;
  const std::string key = text.substr(0, eq);
  for (const std::string& segment : SplitAt(key, '.')) {
    if (segment.empty()) Refuse(text, "empty key segment in '" + key + "'");
    o.key += IsIndex(segment) ? "[" + segment + "]" : (o.key.empty() ? "" : ".") + segment;
    o.path.push_back(segment);
  }
  try {
    o.value = YAML::Load(text.substr(eq + 1));
  } catch (const YAML::Exception& e) {
    Refuse(text, "the value is not YAML: " + e.msg);
  }
  return o;
}

YAML::Node ApplyOverrides(const YAML::Node& root, const std::vector<Override>& overrides) {
  YAML::Node out = YAML::Clone(root);
  if (!out.IsMap()) out = YAML::Node(YAML::NodeType::Map);
  for (const Override& o : overrides) {
    YAML::Node at = out;
    for (std::size_t i = 0; i < o.path.size(); ++i) {
      const std::string& segment = o.path[i];
      const bool last = i + 1 == o.path.size();
      YAML::Node next;
      if (at.IsSequence()) {
        if (!IsIndex(segment) || std::stoul(segment) >= at.size()) {
          Refuse(o.text, "no item " + segment + " in the list of " + std::to_string(at.size()));
        }
        next.reset(at[std::stoul(segment)]);
      } else if (at.IsMap() || at.IsNull()) {
        if (!at[segment] || at[segment].IsNull()) {
          at[segment] = last ? o.value : YAML::Node(YAML::NodeType::Map);
        }
        next.reset(at[segment]);
      } else {
        Refuse(o.text, "'" + segment + "' is inside a value that is not a map or a list");
      }
      if (last) {
        next = o.value;  // writes through to the scenario node
      }
      at.reset(next);
    }
  }
  return out;
}

std::vector<std::string> NameOverrides(std::vector<std::string> errors, const std::string& path,
                                       const std::vector<Override>& overrides) {
  for (std::string& e : errors) {
    // "PATH:LINE: KEY: problem"
    if (e.rfind(path + ":", 0) != 0) continue;
    const std::size_t key_begin = e.find(": ", path.size());
    if (key_begin == std::string::npos) continue;
    const std::size_t key_end = e.find(": ", key_begin + 2);
    const std::string key = e.substr(key_begin + 2, key_end - key_begin - 2);
    for (auto o = overrides.rbegin(); o != overrides.rend(); ++o) {  // the last set wins
      const bool below =
          key == o->key || key.rfind(o->key + ".", 0) == 0 || key.rfind(o->key + "[", 0) == 0;
      if (below) {
        e = "--set " + o->text + e.substr(key_begin);
        break;
      }
    }
  }
  return errors;
}

}  // namespace swarmsim::scenario
