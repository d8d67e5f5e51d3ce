#include "swarmsim/core/params.h"

#include <gtest/gtest.h>

namespace swarmsim::params {
namespace {

enum class Shape { kLine, kCircle };

const EnumTable<Shape>& ShapeNames() {
  static const EnumTable<Shape> table{{Shape::kLine, "line"}, {Shape::kCircle, "circle"}};
  return table;
}

struct Leg {
  Vec3 target_m = Vec3(0, 0, 30);
  double speed_mps = 5.0;
};

struct Follow {
  bool enabled = false;
  TimeNs period_ns = 200 * kNsPerMs;
};

struct Params {
  double altitude_m = 20.0;
  int count = 3;
  std::int64_t budget_bytes = 1 << 20;
  std::string name = "x";
  Shape shape = Shape::kCircle;
  TimeNs timeout_ns = 5 * kNsPerS;
  Follow follow;
  std::vector<Leg> legs;
  YAML::Node args;
};

const Table<Leg>& LegTable() {
  static const auto table = Table<Leg>()
                                .Point("target_m", &Leg::target_m, "where to")
                                .Number("speed_mps", &Leg::speed_mps, 0.1, 30, "how fast");
  return table;
}

const Table<Params>& ParamsTable() {
  static const auto table =
      Table<Params>()
          .Number("altitude_m", &Params::altitude_m, 1, 500, "altitude")
          .Integer("count", &Params::count, 1, 100, "how many")
          .Integer("budget_bytes", &Params::budget_bytes, 0, 1e9, "budget")
          .Text("name", &Params::name, "a name")
          .Choice("shape", &Params::shape, ShapeNames(), "the shape")
          .Duration("timeout_s", &Params::timeout_ns, TimeUnit::kSeconds, 0.1, 100, "timeout")
          .Section("follow", &Params::follow,
                   Table<Follow>()
                       .Flag("enabled", &Follow::enabled, "on")
                       .Duration("period_ms", &Follow::period_ns, TimeUnit::kMillis, 10, 1e4,
                                 "update period"),
                   "following")
          .Sequence("legs", &Params::legs, LegTable(), "the legs")
          .Free("args", &Params::args, "anything");
  return table;
}

Params ParseText(const std::string& yaml) {
  return ParamsTable().Parse(ParseYaml(yaml, "p.yaml"), {"p.yaml", "params"});
}

TEST(ParamsTable, DefaultsComeFromTheStruct) {
  const Schema& s = *ParamsTable().schema();
  EXPECT_EQ(s.Find("altitude_m")->default_value->as<double>(), 20.0);
  EXPECT_EQ(s.Find("count")->default_value->as<int>(), 3);
  EXPECT_EQ(s.Find("shape")->default_value->as<std::string>(), "circle");
  EXPECT_EQ(s.Find("timeout_s")->default_value->as<std::string>(), "5");
  EXPECT_EQ(s.Find("follow")->element->Find("period_ms")->default_value->as<std::string>(), "200");
  EXPECT_EQ(s.Find("shape")->choices, (std::vector<std::string>{"line", "circle"}));
  EXPECT_EQ(s.Find("timeout_s")->unit, "s");
}

TEST(ParamsTable, BindsEveryKindOfMember) {
  const Params p = ParseText(
      "altitude_m: 35.5\ncount: 7\nshape: line\ntimeout_s: 0.25\n"
      "follow: {enabled: true, period_ms: 50}\n"
      "legs: [{target_m: [1, 2, 3]}, {speed_mps: 9}]\nargs: {k: v}\n");
  EXPECT_EQ(p.altitude_m, 35.5);
  EXPECT_EQ(p.count, 7);
  EXPECT_EQ(p.budget_bytes, 1 << 20);
  EXPECT_EQ(p.name, "x");
  EXPECT_EQ(p.shape, Shape::kLine);
  EXPECT_EQ(p.timeout_ns, 250 * kNsPerMs);
  EXPECT_TRUE(p.follow.enabled);
  EXPECT_EQ(p.follow.period_ns, 50 * kNsPerMs);
  ASSERT_EQ(p.legs.size(), 2u);
  EXPECT_EQ(p.legs[0].target_m, Vec3(1, 2, 3));
  EXPECT_EQ(p.legs[0].speed_mps, 5.0);
  EXPECT_EQ(p.legs[1].target_m, Vec3(0, 0, 30));
  EXPECT_EQ(p.legs[1].speed_mps, 9.0);
  EXPECT_EQ(p.args["k"].as<std::string>(), "v");
}

TEST(ParamsTable, ErrorsNameFileLineAndKey) {
  try {
    ParseText("count: 0\nfollow:\n  period_ms: 1\nlegs:\n  - speed_mps: 99\n");
    FAIL();
  } catch (const ValidationError& e) {
    EXPECT_EQ(e.errors(), (std::vector<std::string>{
                              "p.yaml:1: params.count: 0 is out of range [1, 100]",
                              "p.yaml:3: params.follow.period_ms: 1 is out of range [10, 10000]",
                              "p.yaml:5: params.legs[0].speed_mps: 99 is out of range [0.1, 30]"}));
  }
}

TEST(ParamsTable, EmitIsTheInverseOfBind) {
  const Params p = ParseText("count: 7\nlegs: [{speed_mps: 9}]\nfollow: {period_ms: 50}\n");
  const YAML::Node emitted = ParamsTable().Emit(p);
  const Params again = ParamsTable().Parse(emitted, {"emitted", ""});
  EXPECT_EQ(again.count, 7);
  EXPECT_EQ(again.follow.period_ns, 50 * kNsPerMs);
  ASSERT_EQ(again.legs.size(), 1u);
  EXPECT_EQ(again.legs[0].speed_mps, 9.0);
  EXPECT_EQ(emitted["timeout_s"].as<std::string>(), "5");
}

TEST(ParamsTable, ChecksValuesBuiltInCxx) {
  Params p;
  EXPECT_TRUE(ParamsTable().Check(p).empty());
  p.count = 1000;
  p.follow.period_ns = kNsPerMs;
  p.legs.push_back(Leg{Vec3(0, 0, NAN), 1.0});
  EXPECT_EQ(ParamsTable().Check(p, "module"),
            (std::vector<std::string>{"module.count: 1000 is out of range [1, 100]",
                                      "module.follow.period_ms: 1 is out of range [10, 10000]",
                                      "module.legs[0].target_m: [0, 0, nan] is not finite"}));
}

TEST(ParamsTable, RequiredKeysMustBeGiven) {
  struct Pad {
    double x_m = 0;
  };
  const auto table = Table<Pad>().Number("x_m", &Pad::x_m, -1e7, 1e7, "east").Required();
  EXPECT_FALSE(table.schema()->Find("x_m")->default_value.has_value());
  try {
    table.Parse(ParseYaml("{}", "p.yaml"), {"p.yaml", "pads[0]"});
    FAIL();
  } catch (const ValidationError& e) {
    EXPECT_EQ(e.errors(), std::vector<std::string>{"p.yaml:1: pads[0].x_m: missing (required)"});
  }
}

TEST(ParamsTable, AccessorsReachNestedMembers) {
  struct Inner {
    double gain = 1.5;
  };
  struct Outer {
    Inner inner;
    std::vector<Vec3> points_m;
  };
  const auto table = Table<Outer>()
                         .Number(
                             "gain", [](Outer& o) -> double& { return o.inner.gain; }, 0, 10,
                             "a nested member under a flat key")
                         .Points("points_m", &Outer::points_m, "points");
  EXPECT_EQ(table.schema()->Find("gain")->default_value->as<double>(), 1.5);
  const Outer o = table.Parse(ParseYaml("gain: 2.5\npoints_m: [[1, 2, 3], [4, 5, 6]]", "o.yaml"),
                              {"o.yaml", ""});
  EXPECT_EQ(o.inner.gain, 2.5);
  ASSERT_EQ(o.points_m.size(), 2u);
  EXPECT_EQ(o.points_m[1], Vec3(4, 5, 6));
  Outer bad;
  bad.inner.gain = 11;
  EXPECT_EQ(table.Check(bad), std::vector<std::string>{"gain: 11 is out of range [0, 10]"});
}

TEST(ParamsTable, InsideReachesMembersSeveralLevelsDown) {
  struct Deepest {
    int count = 3;
  };
  struct Middle {
    Deepest deepest;
    double gain = 1.5;
  };
  struct Outer {
    Middle middle;
  };
  const auto middle = Inside(&Outer::middle);
  const auto deepest = Inside(&Outer::middle, &Middle::deepest);
  const auto table = Table<Outer>()
                         .Number("gain", middle(&Middle::gain), 0, 10, "one level down")
                         .Integer("count", deepest(&Deepest::count), 0, 5, "two levels down");
  EXPECT_EQ(table.schema()->Find("count")->default_value->as<int>(), 3);
  const Outer o = table.Parse(ParseYaml("gain: 2.5\ncount: 4", "o.yaml"), {"o.yaml", ""});
  EXPECT_EQ(o.middle.gain, 2.5);
  EXPECT_EQ(o.middle.deepest.count, 4);
  Outer bad;
  bad.middle.deepest.count = 7;
  EXPECT_EQ(table.Check(bad), std::vector<std::string>{"count: 7 is out of range [0, 5]"});
}

TEST(ParamsTable, CopiesAreIndependent) {
  const Table<Leg> base = LegTable();
  Table<Leg> more = base;
  more.Number("extra_m", &Leg::speed_mps, 0, 1, "reuses a member, for the test");
  EXPECT_EQ(base.schema()->fields().size(), 2u);
  EXPECT_EQ(more.schema()->fields().size(), 3u);
}

}  // namespace
}  // namespace swarmsim::params
