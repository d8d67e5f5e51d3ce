// The shared assignment cases (assignment.json) against the assignment library.
#include <gtest/gtest.h>

#include "shared_cases.h"
#include "swarmsim/assignment/assignment.h"

namespace swarmsim::shared_cases {
namespace {

TEST(SharedCases, Assignment) {
  const json doc = Load("assignment.json");
  const double rel = doc.at("relative_tolerance");
  int checked = 0;
  for (const json& c : doc.at("cases")) {
    const std::vector<Vec3> ground = Layout(c.at("ground"));
    const std::vector<Vec3> air = Layout(c.at("air"));
    for (const json& r : c.at("results")) {
      const std::string method = r.at("method");
      SCOPED_TRACE(c.at("name").get<std::string>() + " " + method);
      const assignment::AssignmentResult got = assignment::Assign(
          ground, air,
          {.method = assignment::MethodNames().Parse(method, "assignment: method"),
           .seed = r.at("seed"),
           .collision_distance_m = c.at("collision_distance_m")});
      EXPECT_EQ(got.slot_of_uav, r.at("slot_of_uav").get<std::vector<int>>());
      const double total = r.at("total_distance_m");
      EXPECT_NEAR(got.report.total_distance_m, total, rel * total);
      EXPECT_EQ(got.report.potential_collisions, r.at("potential_collisions").get<int>());
      ++checked;
    }
  }
  EXPECT_EQ(checked, 18);  // every result of the file was read
}

}  // namespace
}  // namespace swarmsim::shared_cases
