#include "swarmsim/cli/metric_comparison.h"

#include <cstdio>
#include <set>

#include "swarmsim/core/schema.h"

namespace swarmsim::cli {

namespace {

// `a` and `b` (if the format has it) printed by `format`, at most 63 characters.
std::string Brief(const char* format, double a, double b = 0) {
  char text[64];
  std::snprintf(text, sizeof text, format, a, b);
  return text;
}

// X or Y of a drift line: the value (one seed) or "mean ± sd" (several).
std::string Value(const SampleSummary& s, bool one_seed) {
  return one_seed ? params::ShortestText(s.mean) : Brief("%.6g ± %.6g", s.mean, s.sd);
}

}  // namespace

std::vector<std::string> ScenarioVerdict::With(Outcome outcome) const {
  std::vector<std::string> paths;
  for (const MetricVerdict& m : metrics) {
    if (m.outcome == outcome) paths.push_back(m.metric);
  }
  return paths;
}

bool ScenarioVerdict::Failed() const {
  return !With(Outcome::kDrifted).empty() || !With(Outcome::kMissing).empty();
}

ScenarioVerdict CompareScenario(const std::string& scenario, const ScenarioBaseline& baseline,
                                const ScenarioRuns& runs, double family_false_alarm) {
  const bool one_seed = baseline.seeds == 1;
  std::set<std::string> paths;
  for (const auto& [path, m] : baseline.metrics) paths.insert(path);
  for (const auto& [path, m] : runs.metrics) paths.insert(path);

  // How each metric is compared; the tests are the family of the Bonferroni correction.
  enum class How { kNew, kMissing, kTolerance, kWelch, kPresence };
  struct Pair {
    std::string path;
    const MetricBaseline* baseline;  // null: new
    SampleSummary measured;
    How how;
  };
  std::vector<Pair> pairs;
  ScenarioVerdict verdict{scenario, {}, 0, 0};
  for (const std::string& path : paths) {
    const auto b = baseline.metrics.find(path);
    const auto r = runs.metrics.find(path);
    Pair p{path, b != baseline.metrics.end() ? &b->second : nullptr,
           r != runs.metrics.end() ? Summarise(r->second.values) : SampleSummary{}, How::kNew};
    if (p.baseline != nullptr) {
      const SampleSummary& s = p.baseline->sample;
      if (one_seed) {
        p.how = p.measured.n == 0 ? How::kMissing : How::kTolerance;
      } else if (s.n < baseline.seeds || p.measured.n < runs.runs) {
        p.how = How::kPresence;  // some runs do not report it: compare how many do
      } else {
        p.how = s.n >= 2 && p.measured.n >= 2 && (s.sd > 0 || p.measured.sd > 0) ? How::kWelch
                                                                                 : How::kTolerance;
      }
    }
    if (p.how == How::kWelch || p.how == How::kPresence) ++verdict.tested;
    pairs.push_back(p);
  }
  verdict.alpha = verdict.tested > 0 ? family_false_alarm / verdict.tested : 0;

  for (const Pair& p : pairs) {
    MetricVerdict& v = verdict.metrics.emplace_back(MetricVerdict{.metric = p.path});
    if (p.how == How::kNew) {
      v.outcome = Outcome::kNew;
      continue;
    }
    const SampleSummary& b = p.baseline->sample;
    const std::string head = scenario + ": " + v.metric + ": baseline ";
    if (p.how == How::kPresence) {
      const double pvalue = FisherPValue(b.n, baseline.seeds, p.measured.n, runs.runs);
      if (pvalue >= verdict.alpha) {
        v.outcome = Outcome::kPartial;
        continue;
      }
      v.outcome = p.measured.n == 0 ? Outcome::kMissing : Outcome::kDrifted;
      v.line = head + "in " + std::to_string(b.n) + " of " + std::to_string(baseline.seeds) +
               " runs, measured in " + std::to_string(p.measured.n) + " of " +
               std::to_string(runs.runs) + " runs" +
               Brief(" (Fisher p %.2g < %.2g)", pvalue, verdict.alpha);
      continue;
    }
    // The bound to 6 digits: 0.1 % of 105.04693381134145 reads 0.105047.
    const std::string tolerance =
        ", tolerance " + Brief("%.6g", p.baseline->tolerance.Bound(b.mean));
    if (p.how == How::kMissing) {
      v.outcome = Outcome::kMissing;
      v.line = head + Value(b, one_seed) + ", measured missing";
      v.line += tolerance;
      continue;
    }
    bool drifted = !p.baseline->tolerance.Allows(b.mean, p.measured.mean);
    std::string test;
    if (drifted && p.how == How::kWelch) {
      const double pvalue = WelchPValue(b, p.measured);
      drifted = pvalue < verdict.alpha;
      test = Brief(" (Welch p %.2g < %.2g)", pvalue, verdict.alpha);
    }
    if (drifted) {
      v.outcome = Outcome::kDrifted;
      v.line = head + Value(b, one_seed) + ", measured " + Value(p.measured, one_seed);
      v.line += tolerance;
      v.line += test;
    }
  }
  return verdict;
}

}  // namespace swarmsim::cli
