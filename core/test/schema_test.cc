#include "swarmsim/core/schema.h"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <utility>
#include <vector>

namespace swarmsim::params {
namespace {

std::shared_ptr<Schema> Radio() {
  auto inner = std::make_shared<Schema>();
  inner->Double("range_m", 800.0, 0.0, 1e6, "maximum distance");
  auto s = std::make_shared<Schema>();
  s->Enum("model", "range", {"ideal", "range"}, "which model")
      .Int("queue_packets", 500, 1, 1e6, "queue limit")
      .Bool("capture", false, "capture")
      .Map("range", inner, "range model");
  return s;
}

std::vector<std::string> ErrorsOf(const std::string& yaml) {
  std::vector<std::string> errors;
  Radio()->Resolve(ParseYaml(yaml, "x.yaml"), {"x.yaml", "radio"}, errors);
  return errors;
}

TEST(Schema, FillsEveryDefault) {
  std::vector<std::string> errors;
  const YAML::Node out =
      Radio()->Resolve(ParseYaml("model: ideal", "x.yaml"), {"x.yaml", ""}, errors);
  ASSERT_TRUE(errors.empty());
  EXPECT_EQ(out["model"].as<std::string>(), "ideal");
  EXPECT_EQ(out["queue_packets"].as<int>(), 500);
  EXPECT_EQ(out["range"]["range_m"].as<double>(), 800.0);
}

TEST(Schema, ReportsFileLineKeyProblem) {
  const std::pair<std::string, std::string> cases[] = {
      {"model: fm\n", "x.yaml:1: radio.model: 'fm' is not one of: ideal, range"},
      {"queue_packets: 0\n", "x.yaml:1: radio.queue_packets: 0 is out of range [1, 1e+06]"},
      {"\ncapture: maybe\n", "x.yaml:2: radio.capture: expected true or false, got 'maybe'"},
      {"range: {range_m: .nan}\n", "x.yaml:1: radio.range.range_m: expected a number, got '.nan'"},
      {"colour: red\n",
       "x.yaml:1: radio.colour: unknown key (allowed: model, queue_packets, capture, range)"},
      // A key with a ':' or a byte that is not printable ASCII is quoted after its parent.
      {"\"colour:x red\": 1\n",
       "x.yaml:1: radio: unknown key 'colour:x red' (allowed: model, queue_packets, capture, "
       "range)"},
      {"\"cou\\nt\xff\": 1\n",
       "x.yaml:1: radio: unknown key 'cou?t?' (allowed: model, queue_packets, capture, range)"},
  };
  for (const auto& [yaml, error] : cases) {
    EXPECT_EQ(ErrorsOf(yaml), std::vector<std::string>{error}) << yaml;
  }
}

TEST(Schema, UnitsComeFromTheKeys) {
  EXPECT_EQ(UnitOfKey("range_m"), "m");
  EXPECT_EQ(UnitOfKey("period_ms"), "ms");
  EXPECT_EQ(UnitOfKey("speed_mps"), "m/s");
  EXPECT_EQ(UnitOfKey("accel_mps2"), "m/s^2");
  EXPECT_EQ(UnitOfKey("loss_a_per_m2"), "1/m^2");
  EXPECT_EQ(UnitOfKey("tx_power_dbm"), "dBm");
  EXPECT_EQ(UnitOfKey("queue_packets"), "packets");
  EXPECT_EQ(UnitOfKey("count"), "");
  EXPECT_EQ(Radio()->Find("range")->element->Find("range_m")->unit, "m");
}

TEST(Schema, SyntaxErrorsAndUnreadableFilesHaveOneLine) {
  try {
    ParseYaml("a: [1, 2\n", "bad.yaml");
    FAIL();
  } catch (const ValidationError& e) {
    ASSERT_EQ(e.errors().size(), 1u);
    EXPECT_EQ(e.errors()[0].rfind("bad.yaml:", 0), 0u);
    EXPECT_NE(e.errors()[0].find("(syntax)"), std::string::npos);
  }
  EXPECT_THROW(LoadYamlFile("/nonexistent/x.yaml"), ValidationError);
  EXPECT_THROW(LoadYamlFile("/tmp"), ValidationError);  // a folder is not a file
}

// The one error of ParseYaml(text, "x.yaml") (none: "").
std::string ParseError(const std::string& text) {
  try {
    ParseYaml(text, "x.yaml");
    return "";
  } catch (const ValidationError& e) {
    std::string all;
    for (const std::string& line : e.errors()) all += (all.empty() ? "" : "\n") + line;
    return all;
  }
}

TEST(Schema, DuplicateKeysAreErrors) {
  EXPECT_EQ(ParseError("name: a\nseed: 1\nseed: 2\n"),
            "x.yaml:3: seed: duplicate key (first at line 2)");
  EXPECT_EQ(ParseError("modules:\n  - module: a\n    params: {k: 1, k: 2}\n"),
            "x.yaml:3: modules[0].params.k: duplicate key (first at line 3)");
  EXPECT_EQ(ParseError("a: {b: 1}\nc: {b: 1}\n"), "");  // the same key in two maps
}

TEST(Schema, ASecondDocumentIsAnError) {
  EXPECT_EQ(ParseError("name: a\n---\nname: b\n"),
            "x.yaml:2: (syntax): a second YAML document (a scenario file holds one)");
  EXPECT_EQ(ParseError(""), "");  // an empty file is one empty document
}

TEST(Schema, AStrayCommaWhereADocumentStartsIsAnErrorNotAHang) {
  // yaml-cpp's LoadAll loops for ever on these (found by fuzz-scenario).
  EXPECT_EQ(ParseError(","),
            "x.yaml:1: (syntax): ',' where a value starts (a list or map entry outside [ ] or { })");
  EXPECT_EQ(ParseError(",# a comment\nname: a\n"),
            "x.yaml:1: (syntax): ',' where a value starts (a list or map entry outside [ ] or { })");
  EXPECT_EQ(ParseError("name: a\n...\n,\n"),
            "x.yaml:3: (syntax): ',' where a value starts (a list or map entry outside [ ] or { })");
  EXPECT_EQ(ParseError("!tag,x"),
            "x.yaml:1: (syntax): ',' where a value starts (a list or map entry outside [ ] or { })");
}

TEST(Schema, DeepNestingNamesTheLimit) {
  const std::string deep = "name: x\nextra: " + std::string(3000, '[') + std::string(3000, ']');
  EXPECT_EQ(ParseError(deep), "x.yaml:2: (syntax): nesting deeper than 2000 levels");
}

TEST(Schema, OnlyRegularFilesOfAtMost64MiBAreRead) {
  const std::string fifo = ::testing::TempDir() + "/schema_test_fifo.yaml";
  std::remove(fifo.c_str());
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  try {
    LoadYamlFile(fifo);  // would block forever if it opened the pipe
    FAIL();
  } catch (const ValidationError& e) {
    EXPECT_EQ(e.errors()[0], fifo + ": cannot open the file (not a regular file)");
  }
  std::remove(fifo.c_str());
  const std::string big = ::testing::TempDir() + "/schema_test_big.yaml";
  std::ofstream(big).close();
  ASSERT_EQ(::truncate(big.c_str(), (64 << 20) + 1), 0);  // sparse: costs no disk
  try {
    LoadYamlFile(big);
    FAIL();
  } catch (const ValidationError& e) {
    EXPECT_EQ(e.errors()[0],
              big + ": cannot read the file: 67108865 bytes, more than the 64 MiB a scenario may have");
  }
  std::remove(big.c_str());
}

TEST(Schema, JsonCarriesEveryDeclaration) {
  const nlohmann::json j = SchemaJson(*Radio());
  ASSERT_EQ(j["fields"].size(), 4u);
  EXPECT_EQ(j["fields"][0]["choices"], (nlohmann::json{"ideal", "range"}));
  EXPECT_EQ(j["fields"][1]["default"], 500);
  EXPECT_EQ(j["fields"][3]["element"]["fields"][0]["unit"], "m");
}

}  // namespace
}  // namespace swarmsim::params
