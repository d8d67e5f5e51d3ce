// JUnit XML, as CI services read test reports (the Ant/Jenkins schema; a copy of it
// is tests/junit/JUnit.xsd): <testsuites> holding one <testsuite> per suite, one
// <testcase> per case, a failure, error or skip inside a case that has one.
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace swarmsim::cli {

/// One <testcase>.
struct JunitCase {
  /// How the case ended.
  enum class Result { kPassed, kFailed, kError, kSkipped };
  std::string name{};               ///< its name (e.g. a metric path)
  Result result = Result::kPassed;  ///< how it ended
  std::string type{};               ///< kFailed, kError: the failure's or error's type
  std::string message{};            ///< kFailed, kError, kSkipped: one line saying why
};

/// One <testsuite>.
struct JunitSuite {
  std::string name;   ///< its name (not empty), also every case's classname
  double time_s = 0;  ///< wall time it took [s]
  std::vector<std::pair<std::string, std::string>> properties;  ///< <property> name, value
  std::vector<JunitCase> cases;                                 ///< in order
};

/// The JUnit XML of `suites` (ids from 0, package "swarmsim"), run at `timestamp`
/// ("YYYY-MM-DDTHH:MM:SS", no time zone) on `hostname`, ending with a newline.
std::string JunitXml(const std::vector<JunitSuite>& suites, const std::string& timestamp,
                     const std::string& hostname);

}  // namespace swarmsim::cli
