#include "analysis/report_json.h"

#include <nlohmann/json.hpp>

namespace glissade::analysis {
namespace {

using Json = nlohmann::ordered_json;

// A figure's kind as stats.json names it.
const char* figureKindName(FigureKind kind) {
  switch (kind) {
    case FigureKind::kTimes: return "times";
    case FigureKind::kRelative: return "relative";
    case FigureKind::kPair: return "pair";
    case FigureKind::kLikert: return "likert";
  }
  return "times";
}

// A number, or null for a missing value.
Json optionalNumber(const std::optional<double>& v) { return v ? Json(*v) : Json(nullptr); }

// A summary as an object; its missing numbers null.
Json measureJson(const MeasureSummary& m) {
  return Json{{"n", m.n},
              {"mean", optionalNumber(m.mean)},
              {"sd", optionalNumber(m.sd)},
              {"median", optionalNumber(m.median)},
              {"min", optionalNumber(m.min)},
              {"max", optionalNumber(m.max)}};
}

// One part of stats.json.
Json partJson(const PartReport& report) {
  const PartResults& part = report.results;
  Json j;
  j["name"] = part.name;
  j["reference"] = part.conditions.empty() ? Json(nullptr) : Json(part.conditions.front());
  j["conditions"] = Json::array();
  for (const ConditionSummary& c : report.conditions) {
    const MeasureSummary& t = c.completion_time;
    Json cj{{"name", c.name}, {"n", t.n}, {"mean", optionalNumber(t.mean)},
            {"sd", optionalNumber(t.sd)}, {"median", optionalNumber(t.median)},
            {"min", optionalNumber(t.min)}, {"max", optionalNumber(t.max)}};
    cj["contacts"] = measureJson(c.contacts);
    cj["stroop_score"] = measureJson(c.stroop_score);
    if (!part.items.empty()) {
      Json items = Json::object();
      for (std::size_t i = 0; i < part.items.size(); ++i) {
        items[part.items[i]] = measureJson(c.likert[i]);
      }
      cj["likert"] = Json{{"items", items}, {"overall", measureJson(c.likert_overall)}};
    }
    j["conditions"].push_back(std::move(cj));
  }
  j["items"] = part.items;

  // each participant's values, keyed by condition
  j["participants"] = Json::array();
  for (std::size_t p = 0; p < part.participants.size(); ++p) {
    Json pj{{"id", part.participants[p]}};
    Json values = Json::object();
    for (std::size_t c = 0; c < part.conditions.size(); ++c) {
      const ConditionResult& r = part.cells[p][c];
      Json v{{"completion_time", optionalNumber(r.completion_time)},
             {"contacts", optionalNumber(r.contacts)},
             {"stroop_score", optionalNumber(r.stroop_score)},
             {"completed_trials", r.completed_trials},
             {"timed_trials", r.timed_trials},
             {"unfinished_trials", r.unfinished_trials},
             {"repeated_trials", r.repeated_trials}};
      if (!part.items.empty()) {
        Json likert = Json::object();
        for (std::size_t i = 0; i < part.items.size(); ++i) {
          likert[part.items[i]] = optionalNumber(r.likert[i]);
        }
        v["likert"] = likert;
      }
      values[part.conditions[c]] = std::move(v);
    }
    pj["conditions"] = std::move(values);
    j["participants"].push_back(std::move(pj));
  }

  // Fig. 3.8's numbers
  if (report.relative) {
    const RelativeTimes& rel = *report.relative;
    Json rj{{"reference", rel.reference}, {"conditions", rel.conditions}};
    rj["percent"] = Json::array();
    for (std::size_t p = 0; p < rel.participants.size(); ++p) {
      Json values = Json::object();
      for (std::size_t c = 0; c < rel.conditions.size(); ++c) {
        values[rel.conditions[c]] = optionalNumber(rel.percent[p][c]);
      }
      rj["percent"].push_back(Json{{"id", rel.participants[p]}, {"values", values}});
    }
    rj["summary"] = Json::object();
    for (std::size_t c = 0; c < rel.conditions.size(); ++c) {
      Json s = measureJson(rel.summary[c]);
      s["percent_of_means"] = optionalNumber(rel.percent_of_means[c]);
      rj["summary"][rel.conditions[c]] = std::move(s);
    }
    j["relative_times"] = std::move(rj);
  }

  j["tests"] = Json::array();
  j["skipped_tests"] = Json::array();
  for (const StudyTest& t : report.tests) {
    if (t.result) {
      const TestResult& r = *t.result;
      j["tests"].push_back(Json{{"name", t.name},
                                {"measure", "completion_time"},
                                {"conditions", t.conditions},
                                {"alternative", toString(t.alternative)},
                                {"paired", t.paired},
                                {"statistic", r.statistic},
                                {"p_value", r.p_value},
                                {"method", r.method},
                                {"effect_size", r.effect_size},
                                {"effect_name", r.effect_name},
                                {"n", r.n},
                                {"participants", t.participants}});
    } else {
      j["skipped_tests"].push_back(Json{{"name", t.name},
                                        {"measure", "completion_time"},
                                        {"conditions", t.conditions},
                                        {"alternative", toString(t.alternative)},
                                        {"paired", t.paired},
                                        {"participants", t.participants},
                                        {"reason", t.skipped}});
    }
  }
  j["figures"] = Json::array();
  for (const Figure& f : report.figures) {
    j["figures"].push_back(Json{{"file", f.file}, {"kind", figureKindName(f.kind)},
                                {"conditions", f.conditions}, {"caption", f.caption}});
  }
  return j;
}

}  // namespace

std::string reportJson(const StudyReport& report) {
  Json j;
  j["database"] = report.db_path;
  j["protocol"] = report.protocol_name;
  j["participants"] = report.participants;
  j["sessions"] = report.sessions;
  j["scale_points"] = report.scale_points;
  j["counting_rule"] = kCountingRule;
  j["notes"] = report.notes;
  j["parts"] = Json::array();
  for (const PartReport& part : report.parts) j["parts"].push_back(partJson(part));
  // dump() writes doubles with 17 significant digits: they read back as themselves
  return j.dump(2) + "\n";
}

}  // namespace glissade::analysis
