// The shared random-stream cases (random.json) against core/random.h.
#include <gtest/gtest.h>

#include "shared_cases.h"
#include "swarmsim/core/random.h"

namespace swarmsim::shared_cases {
namespace {

StreamComponent Component(const std::string& name) {
  if (name == "ENGINE") return StreamComponent::kEngine;
  if (name == "NETSIM") return StreamComponent::kNetsim;
  if (name == "MODULE") return StreamComponent::kModule;
  throw std::runtime_error("random.json: unknown component " + name);
}

TEST(SharedCases, RandomStreams) {
  const json doc = Load("random.json");
  for (const json& c : doc.at("cases")) {
    SCOPED_TRACE(c.dump());
    const std::uint64_t key =
        RandomStream::Key(c.at("seed").get<std::uint64_t>(), Component(c.at("component")),
                          c.at("purpose").get<std::uint32_t>(), c.at("entity").get<std::uint64_t>(),
                          c.at("counter").get<std::uint64_t>());
    EXPECT_EQ(key, c.at("key").get<std::uint64_t>());
    RandomStream s(key);
    for (const json& v : c.at("next_u64")) EXPECT_EQ(s.NextU64(), v.get<std::uint64_t>());
    for (const json& v : c.at("uniform")) EXPECT_EQ(s.Uniform(), v.get<double>());
    for (const json& v : c.at("uniform_int_10"))
      EXPECT_EQ(s.UniformInt(10), v.get<std::uint64_t>());
    for (const json& v : c.at("normal")) EXPECT_EQ(s.Normal(), v.get<double>());
    EXPECT_EQ(s.Exponential(2.0), c.at("exponential_2").get<double>());
    EXPECT_EQ(s.Gamma(0.5), c.at("gamma_0_5").get<double>());
    EXPECT_EQ(s.Gamma(3.0), c.at("gamma_3").get<double>());
  }
}

}  // namespace
}  // namespace swarmsim::shared_cases
