#include "swarmsim/cli/run_health.h"

#include <algorithm>
#include <array>
#include <stdexcept>

#include "swarmsim/core/text.h"

namespace swarmsim::cli {

namespace {

// Each condition once: its health field, run.json key and summary words.
struct ConditionSpec {
  HealthCondition condition;
  std::int64_t RunHealth::*count;
  const char* key;       // in run.json's `health`
  const char* singular;  // "1 UAV collision"
  const char* plural;    // "2 UAV collisions"
};

constexpr std::array<ConditionSpec, 5> kConditions{{
    {HealthCondition::kCollision, &RunHealth::uav_collisions, "uav_collisions", "UAV collision",
     "UAV collisions"},
    {HealthCondition::kCrash, &RunHealth::crashes, "crashes", "crash", "crashes"},
    {HealthCondition::kNearMiss, &RunHealth::near_misses, "near_misses", "near miss",
     "near misses"},
    {HealthCondition::kFailed, &RunHealth::failed_uavs, "failed_uavs", "failed", "failed"},
    {HealthCondition::kLost, &RunHealth::lost_uavs, "lost_uavs", "lost", "lost"},
}};

const ConditionSpec& Spec(HealthCondition condition) {
  return *std::find_if(kConditions.begin(), kConditions.end(),
                       [&](const ConditionSpec& c) { return c.condition == condition; });
}

std::string Counted(const ConditionSpec& c, std::int64_t n) {
  return std::to_string(n) + " " + (n == 1 ? c.singular : c.plural);
}

}  // namespace

const EnumTable<HealthCondition>& HealthConditionNames() {
  using enum HealthCondition;
  static const EnumTable<HealthCondition> table{{kCollision, "collision"},
                                                {kCrash, "crash"},
                                                {kNearMiss, "near_miss"},
                                                {kFailed, "failed"},
                                                {kLost, "lost"}};
  return table;
}

std::int64_t RunHealth::Count(HealthCondition condition) const {
  return this->*Spec(condition).count;
}

nlohmann::ordered_json RunHealth::Json() const {
  nlohmann::ordered_json j;
  for (const ConditionSpec& c : kConditions) j[c.key] = this->*c.count;
  return j;
}

std::string RunHealth::Text() const {
  std::string text;
  for (const ConditionSpec& c : kConditions)
    text += (text.empty() ? "" : ", ") + Counted(c, this->*c.count);
  return text;
}

std::optional<RunHealth> HealthOf(const std::string& engine_metrics) {
  const nlohmann::json m = nlohmann::json::parse(engine_metrics, nullptr, false);
  if (!m.is_object() || !m.contains("uav_collisions")) return std::nullopt;
  const auto count = [&](const char* key) { return m.value(key, std::int64_t{0}); };
  RunHealth h;
  h.uav_collisions = count("uav_collisions");
  h.crashes = count("crashes");
  h.near_misses = count("near_misses");
  h.failed_uavs = count("failed_uavs");
  // In the air at the end while landing (a UAV hovering where its module left it is not).
  h.lost_uavs = count("landing_uavs");
  return h;
}

std::vector<HealthCondition> ParseFailOn(const std::string& list) {
  std::vector<HealthCondition> conditions;
  for (const std::string& name : SplitAt(list, ',')) {
    const std::optional<HealthCondition> c = HealthConditionNames().Find(name);
    if (!c) {
      throw std::invalid_argument("'" + name +
                                  "' is not one of: " + HealthConditionNames().Joined());
    }
    if (std::find(conditions.begin(), conditions.end(), *c) == conditions.end())
      conditions.push_back(*c);
  }
  return conditions;
}

std::string FailOnReport(const RunHealth& health, const std::vector<HealthCondition>& fail_on) {
  std::string text;
  for (const HealthCondition c : fail_on) {
    if (const std::int64_t n = health.Count(c); n > 0) {
      text += "swarmsim: --fail-on " + HealthConditionNames().Name(c) + ": " + Counted(Spec(c), n) +
              "\n";
    }
  }
  return text;
}

}  // namespace swarmsim::cli
