#include "swarmsim/cli/junit_report.h"

#include <cstdio>

namespace swarmsim::cli {

namespace {

// `text` with the characters XML reserves written as entities (also line breaks and
// tabs, so that attributes keep them); other control characters become spaces.
std::string Escape(const std::string& text) {
  std::string out;
  for (const char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&apos;";
        break;
      case '\n':
        out += "&#10;";
        break;
      case '\t':
        out += "&#9;";
        break;
      default:
        out += static_cast<unsigned char>(c) < 0x20 ? ' ' : c;
    }
  }
  return out;
}

std::string Attribute(const char* name, const std::string& value) {
  return std::string(" ") + name + "=\"" + Escape(value) + "\"";
}

std::string Count(const std::vector<JunitCase>& cases, JunitCase::Result result) {
  int n = 0;
  for (const JunitCase& c : cases) n += c.result == result;
  return std::to_string(n);
}

std::string CaseXml(const JunitCase& c, const std::string& classname) {
  std::string xml = "    <testcase" + Attribute("name", c.name) +
                    Attribute("classname", classname) + Attribute("time", "0");
  const char* element = c.result == JunitCase::Result::kFailed  ? "failure"
                        : c.result == JunitCase::Result::kError ? "error"
                                                                : nullptr;
  if (element != nullptr) {
    return xml + ">\n      <" + element + Attribute("type", c.type) +
           Attribute("message", c.message) + ">" + Escape(c.message) + "</" + element +
           ">\n    </testcase>\n";
  }
  if (c.result == JunitCase::Result::kSkipped) {
    return xml + ">\n      <skipped" + Attribute("message", c.message) + "/>\n    </testcase>\n";
  }
  return xml + "/>\n";
}

}  // namespace

std::string JunitXml(const std::vector<JunitSuite>& suites, const std::string& timestamp,
                     const std::string& hostname) {
  std::string xml = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<testsuites>\n";
  for (std::size_t id = 0; id < suites.size(); ++id) {
    const JunitSuite& s = suites[id];
    char time[32];
    std::snprintf(time, sizeof time, "%.3f", s.time_s);
    xml += "  <testsuite" + Attribute("name", s.name) + Attribute("package", "swarmsim") +
           Attribute("id", std::to_string(id)) + Attribute("timestamp", timestamp) +
           Attribute("hostname", hostname) + Attribute("tests", std::to_string(s.cases.size())) +
           Attribute("failures", Count(s.cases, JunitCase::Result::kFailed)) +
           Attribute("errors", Count(s.cases, JunitCase::Result::kError)) +
           Attribute("skipped", Count(s.cases, JunitCase::Result::kSkipped)) +
           Attribute("time", time) + ">\n    <properties>\n";
    for (const auto& [name, value] : s.properties) {
      xml += "      <property" + Attribute("name", name) + Attribute("value", value) + "/>\n";
    }
    xml += "    </properties>\n";
    for (const JunitCase& c : s.cases) xml += CaseXml(c, s.name);
    xml += "    <system-out/>\n    <system-err/>\n  </testsuite>\n";
  }
  return xml + "</testsuites>\n";
}

}  // namespace swarmsim::cli
