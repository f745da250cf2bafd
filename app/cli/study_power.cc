#include "cli/study_power.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <sstream>

#include "analysis/statistics.h"
#include "analysis/study_report.h"
#include "glissade/io/input_error.h"
#include "study/synthetic_study.h"

namespace glissade {
namespace {

// Mean and sample SD of `values` (statistics.h's summarize; SD 0 for fewer than two).
std::pair<double, double> meanAndSd(const std::vector<double>& values) {
  if (values.empty()) return {0.0, 0.0};
  if (values.size() < 2) return {values[0], 0.0};
  const analysis::Summary s = analysis::summarize(values);
  return {s.mean, s.sd};
}

std::string joined(const std::vector<std::string>& names) {
  std::string s;
  for (const std::string& n : names) s += (s.empty() ? "" : "/") + n;
  return s;
}

// What one test gave over the runs.
struct TestTally {
  std::string part, test, conditions, alternative, effect_name;
  int runs = 0;
  int significant = 0;
  std::vector<double> effects;
};

}  // namespace

nlohmann::json runStudyPower(const StudyPowerOptions& o) {
  if (o.participants.empty()) {
    throw InputError("--participants: (none): expected sizes such as 8,13,20,30");
  }
  for (int n : o.participants) {
    if (n < 3 || n > 1000) {
      throw InputError("--participants: " + std::to_string(n) + ": expected 3 to 1000 participants");
    }
  }
  if (o.seeds < 1 || o.seeds > 1000) {
    throw InputError("--seeds: " + std::to_string(o.seeds) + ": expected 1 to 1000 runs");
  }
  std::filesystem::create_directories(o.directory);
  nlohmann::json sizes = nlohmann::json::array();
  for (int n : o.participants) {
    std::map<std::string, TestTally> tests;
    std::map<std::string, std::vector<double>> times;  // "part/condition": per-run means
    std::vector<std::string> time_order;
    for (int k = 0; k < o.seeds; ++k) {
      const unsigned seed = o.first_seed + static_cast<unsigned>(k);
      // a fresh database per run
      const std::string db = o.directory + "/power-n" + std::to_string(n) + "-seed" +
                             std::to_string(seed) + ".sqlite";
      for (const char* suffix : {"", "-wal", "-shm", ".lock"}) std::filesystem::remove(db + suffix);
      study::SyntheticStudyOptions s;
      s.protocol = o.protocol;
      s.db = db;
      s.participants = n;
      s.seed = seed;
      s.sample_decimation = o.sample_decimation;
      s.dynamics = o.dynamics;
      s.trial_timeout = o.trial_timeout;
      s.operator_kind = o.operator_kind;
      s.population = o.population;
      std::fprintf(stderr, "glissade study --power: %d participants, seed %u\n", n, seed);
      study::runSyntheticStudy(s);
      const analysis::StudyReport report = analysis::analyzeStudy(db);
      for (const analysis::PartReport& part : report.parts) {
        for (const analysis::ConditionSummary& c : part.conditions) {
          const std::string key = part.results.name + "/" + c.name;
          if (!times.count(key)) time_order.push_back(key);
          if (c.completion_time.mean) times[key].push_back(*c.completion_time.mean);
        }
        for (const analysis::StudyTest& t : part.tests) {
          if (!t.result) continue;
          const std::string key = part.results.name + "|" + t.name + "|" + joined(t.conditions) +
                                  "|" + analysis::toString(t.alternative);
          TestTally& tally = tests[key];
          tally.part = part.results.name;
          tally.test = t.name;
          tally.conditions = joined(t.conditions);
          tally.alternative = analysis::toString(t.alternative);
          tally.effect_name = t.result->effect_name;
          ++tally.runs;
          tally.significant += t.result->p_value < 0.05;
          tally.effects.push_back(t.result->effect_size);
        }
      }
    }
    nlohmann::json size = {{"participants", n}, {"runs", o.seeds}};
    size["tests"] = nlohmann::json::array();
    for (const auto& [key, t] : tests) {
      const auto [mean, sd] = meanAndSd(t.effects);
      size["tests"].push_back({{"part", t.part},
                               {"test", t.test},
                               {"conditions", t.conditions},
                               {"alternative", t.alternative},
                               {"runs", t.runs},
                               {"share_p_below_0_05", static_cast<double>(t.significant) / o.seeds},
                               {"effect", t.effect_name},
                               {"effect_mean", mean},
                               {"effect_sd", sd}});
    }
    size["times"] = nlohmann::json::array();
    for (const std::string& key : time_order) {
      const std::vector<double>& v = times[key];
      const auto [mean, sd] = meanAndSd(v);
      const double half = v.size() > 1 ? 1.96 * sd / std::sqrt(static_cast<double>(v.size())) : 0.0;
      size["times"].push_back({{"condition", key},
                               {"runs", v.size()},
                               {"mean_s", mean},
                               {"ci95_low_s", mean - half},
                               {"ci95_high_s", mean + half}});
    }
    sizes.push_back(size);
  }
  return {{"protocol", o.protocol},
          {"operator", toString(o.operator_kind)},
          {"first_seed", o.first_seed},
          {"seeds", o.seeds},
          {"sizes", sizes}};
}

std::string studyPowerTable(const nlohmann::json& power) {
  std::ostringstream out;
  char line[320];
  for (const nlohmann::json& size : power["sizes"]) {
    std::snprintf(line, sizeof line, "%d participants, %d runs (operator %s)\n",
                  size["participants"].get<int>(), size["runs"].get<int>(),
                  power["operator"].get<std::string>().c_str());
    out << line;
    std::snprintf(line, sizeof line, "  %-34s %9s  %-20s\n", "condition", "mean [s]", "95 % interval [s]");
    out << line;
    for (const nlohmann::json& t : size["times"]) {
      std::snprintf(line, sizeof line, "  %-34s %9.1f  %7.1f to %7.1f\n",
                    t["condition"].get<std::string>().c_str(), t["mean_s"].get<double>(),
                    t["ci95_low_s"].get<double>(), t["ci95_high_s"].get<double>());
      out << line;
    }
    std::snprintf(line, sizeof line, "  %-18s %-22s %-20s %-9s %7s  %s\n", "part", "test",
                  "conditions", "tail", "p<0.05", "effect mean (SD)");
    out << line;
    for (const nlohmann::json& t : size["tests"]) {
      std::snprintf(line, sizeof line, "  %-18s %-22s %-20s %-9s %6.0f%%  %s %.3f (%.3f)\n",
                    t["part"].get<std::string>().c_str(), t["test"].get<std::string>().c_str(),
                    t["conditions"].get<std::string>().c_str(),
                    t["alternative"].get<std::string>().c_str(),
                    100.0 * t["share_p_below_0_05"].get<double>(),
                    t["effect"].get<std::string>().c_str(), t["effect_mean"].get<double>(),
                    t["effect_sd"].get<double>());
      out << line;
    }
  }
  return out.str();
}

}  // namespace glissade
