#include "analysis/study_results.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <map>
#include <set>
#include <utility>

#include <yaml-cpp/yaml.h>

#include "glissade/io/input_error.h"
#include "record/study_query.h"

namespace glissade::analysis {
namespace {

// What the analysis needs of a protocol: its parts' names and conditions, the questionnaire.
// Read leniently from the stored text: loadProtocol would also load the scenes, which need not
// exist where the study is analysed.
struct ProtocolOutline {
  struct Part {
    std::string name;
    std::vector<std::string> conditions;
  };
  std::string problem;  // why the text could not be read; empty when it was
  std::vector<Part> parts;
  std::vector<std::string> items;
  std::optional<int> scale_points;
};

ProtocolOutline readOutline(const std::string& text) {
  ProtocolOutline outline;
  if (text.find_first_not_of(" \t\r\n") == std::string::npos) {
    outline.problem = "no protocol text stored";
    return outline;
  }
  try {
    const YAML::Node root = YAML::Load(text);
    const YAML::Node parts = root["parts"];
    if (!parts || !parts.IsSequence()) {
      outline.problem = "no list of parts in the protocol text";
      return outline;
    }
    for (const YAML::Node& p : parts) {
      ProtocolOutline::Part part;
      part.name = p["name"].as<std::string>();
      const YAML::Node conditions = p["conditions"];
      if (conditions && conditions.IsSequence()) {
        for (const YAML::Node& c : conditions) {
          part.conditions.push_back(c["name"].as<std::string>());
        }
      }
      outline.parts.push_back(std::move(part));
    }
    const YAML::Node questionnaire = root["questionnaire"];
    if (questionnaire && questionnaire.IsMap()) {
      if (questionnaire["scale_points"]) {
        outline.scale_points = questionnaire["scale_points"].as<int>();
      }
      const YAML::Node items = questionnaire["items"];
      if (items && items.IsSequence()) {
        for (const YAML::Node& item : items) outline.items.push_back(item["id"].as<std::string>());
      }
    }
  } catch (const YAML::Exception& e) {
    outline = ProtocolOutline{};
    outline.problem = std::string("the protocol text does not read as a protocol (") + e.what() +
                      ")";
  }
  return outline;
}

// Ids in natural order: "P2" before "P10", so that tables list participants as people number them.
bool naturalLess(const std::string& a, const std::string& b) {
  std::size_t i = 0;
  std::size_t j = 0;
  while (i < a.size() && j < b.size()) {
    const bool da = std::isdigit(static_cast<unsigned char>(a[i])) != 0;
    const bool db = std::isdigit(static_cast<unsigned char>(b[j])) != 0;
    if (da && db) {
      // compare the runs of digits as numbers: by length without leading zeros, then digits
      std::size_t ei = i;
      std::size_t ej = j;
      while (ei < a.size() && std::isdigit(static_cast<unsigned char>(a[ei]))) ++ei;
      while (ej < b.size() && std::isdigit(static_cast<unsigned char>(b[ej]))) ++ej;
      std::size_t si = i;
      std::size_t sj = j;
      while (si + 1 < ei && a[si] == '0') ++si;
      while (sj + 1 < ej && b[sj] == '0') ++sj;
      if (ei - si != ej - sj) return ei - si < ej - sj;
      const int c = a.compare(si, ei - si, b, sj, ej - sj);
      if (c != 0) return c < 0;
      i = ei;
      j = ej;
    } else {
      if (a[i] != b[j]) return a[i] < b[j];
      ++i;
      ++j;
    }
  }
  if (a.size() - i != b.size() - j) return a.size() - i < b.size() - j;
  return a < b;  // equal up to leading zeros: any fixed order
}

// Appends `name` to `list` unless it is there.
void addOnce(std::vector<std::string>* list, const std::string& name) {
  if (std::find(list->begin(), list->end(), name) == list->end()) list->push_back(name);
}

// Sums behind one cell, before the means are taken.
struct CellSums {
  double time = 0.0;
  int timed = 0;
  double contacts = 0.0;
  int completed = 0;
  double stroop = 0.0;
  int stroop_n = 0;
  int unfinished = 0;
  int repeated = 0;
  std::map<std::string, std::pair<double, int>> likert;  // item: sum, count
};

// A part while it is gathered: its names and its sums keyed by participant and condition.
struct PartGather {
  std::vector<std::string> protocol_conditions;  // in protocol order
  std::set<std::string> extra_conditions;        // seen in the data only
  std::vector<std::string> protocol_items;
  std::set<std::string> extra_items;
  std::set<std::string> answered_items;
  std::map<std::pair<std::string, std::string>, CellSums> cells;  // (participant, condition)
  int unconditioned_answers = 0;
  bool has_data = false;
};

}  // namespace

int conditionIndex(const PartResults& part, const std::string& condition) {
  const auto it = std::find(part.conditions.begin(), part.conditions.end(), condition);
  return it == part.conditions.end() ? -1 : static_cast<int>(it - part.conditions.begin());
}

StudyResults loadStudyResults(const std::string& db_path) {
  StudyResults results;
  results.path = db_path;

  // read the whole record; a file that is not a study database is bad input
  std::vector<record::Session> sessions;
  std::vector<record::RecordedTrial> trials;
  std::vector<record::Answer> answers;
  int participant_count = 0;
  if (!std::filesystem::exists(db_path)) {
    throw InputError(db_path, 0, "database", "no such file",
                     "a glissade study database (an SQLite file recorded by a study session)");
  }
  try {
    record::StudyQuery query(db_path);
    participant_count = static_cast<int>(query.participants().size());
    sessions = query.sessions();
    trials = query.recordedTrials();
    answers = query.answers();
  } catch (const record::RecordError& e) {
    throw InputError(db_path, 0, "database", e.message(),
                     "a glissade study database (an SQLite file with application_id " +
                         std::to_string(record::kApplicationId) + " and schema version " +
                         std::to_string(record::kSchemaVersion) + ")");
  }
  results.participants = participant_count;
  results.sessions = static_cast<int>(sessions.size());

  // refuse a record with nothing to analyse, saying what it holds instead
  const auto completed = std::count_if(trials.begin(), trials.end(), [](const auto& t) {
    return t.trial.state == record::TrialState::kCompleted;
  });
  if (completed == 0) {
    std::map<std::string, int> states;
    for (const record::RecordedTrial& t : trials) ++states[record::toString(t.trial.state)];
    std::string held = std::to_string(trials.size()) + " recorded trials";
    for (const auto& [state, count] : states) held += ", " + std::to_string(count) + " " + state;
    held += ", " + std::to_string(sessions.size()) + " sessions";
    throw InputError(db_path, 0, "trials", "no completed recorded trial (" + held + ")",
                     "at least one recorded (non-practice) trial in state completed");
  }

  // each session's protocol outline, read once per distinct text
  std::map<std::string, ProtocolOutline> outlines;
  std::map<std::int64_t, const ProtocolOutline*> session_outline;
  std::map<std::int64_t, std::string> session_participant;
  std::set<std::string> protocol_names;
  for (const record::Session& s : sessions) {
    auto it = outlines.find(s.start.protocol_text);
    if (it == outlines.end()) {
      it = outlines.emplace(s.start.protocol_text, readOutline(s.start.protocol_text)).first;
    }
    session_outline[s.id] = &it->second;
    session_participant[s.id] = s.start.participant_id;
    protocol_names.insert(s.start.protocol_name);
    if (!it->second.problem.empty()) {
      results.notes.push_back("session " + std::to_string(s.id) + " (participant " +
                              s.start.participant_id + "): " + it->second.problem +
                              "; its parts are named part-<index> and its conditions sorted");
    }
  }
  if (!sessions.empty()) results.protocol_name = sessions.front().start.protocol_name;
  if (outlines.size() > 1) {
    std::string names;
    for (const std::string& n : protocol_names) names += (names.empty() ? "" : ", ") + n;
    results.notes.push_back(std::to_string(outlines.size()) +
                            " different protocol texts among the sessions (" + names +
                            "): parts are matched by name, conditions by name");
  }

  // the parts in the protocols' order, with their conditions and items
  std::vector<std::string> part_order;
  std::map<std::string, PartGather> parts;
  for (const record::Session& s : sessions) {
    const ProtocolOutline& outline = *session_outline[s.id];
    for (const ProtocolOutline::Part& p : outline.parts) {
      addOnce(&part_order, p.name);
      PartGather& g = parts[p.name];
      for (const std::string& c : p.conditions) addOnce(&g.protocol_conditions, c);
      for (const std::string& item : outline.items) addOnce(&g.protocol_items, item);
    }
  }
  // the Likert scale of the first protocol that states one
  for (const record::Session& s : sessions) {
    if (session_outline[s.id]->scale_points) {
      results.scale_points = *session_outline[s.id]->scale_points;
      break;
    }
  }
  const auto partName = [&](std::int64_t session_id, int index) {
    const auto it = session_outline.find(session_id);
    if (it != session_outline.end() && index >= 0 &&
        index < static_cast<int>(it->second->parts.size())) {
      return it->second->parts[index].name;
    }
    return "part-" + std::to_string(index);
  };
  const auto partOf = [&](const std::string& name) -> PartGather& {
    addOnce(&part_order, name);
    return parts[name];
  };

  // the trials into their cells; a value that is not finite (a corrupt record) counts as missing
  int non_finite = 0;
  const auto finite = [&non_finite](const std::optional<double>& v) {
    if (v && !std::isfinite(*v)) ++non_finite;
    return v && std::isfinite(*v);
  };
  for (const record::RecordedTrial& r : trials) {
    const record::Trial& t = r.trial;
    PartGather& g = partOf(partName(t.start.session_id, t.start.part));
    g.has_data = true;
    if (std::find(g.protocol_conditions.begin(), g.protocol_conditions.end(),
                  t.start.condition) == g.protocol_conditions.end()) {
      g.extra_conditions.insert(t.start.condition);
    }
    CellSums& cell = g.cells[{r.participant_id, t.start.condition}];
    switch (t.state) {
      case record::TrialState::kCompleted:
        ++cell.completed;
        if (t.metrics) {
          cell.contacts += t.metrics->contacts;
          if (finite(t.metrics->completion_time)) {
            cell.time += *t.metrics->completion_time;
            ++cell.timed;
          }
          if (finite(t.metrics->stroop_score)) {
            cell.stroop += *t.metrics->stroop_score;
            ++cell.stroop_n;
          }
        }
        break;
      case record::TrialState::kRepeated:
        ++cell.repeated;
        break;
      default:  // aborted, interrupted, or still running: no value
        ++cell.unfinished;
        break;
    }
  }

  if (non_finite > 0) {
    results.notes.push_back(std::to_string(non_finite) +
                            " completion times or Stroop scores of completed trials are not "
                            "finite numbers: counted as missing values");
  }

  // the answers into their cells
  for (const record::Answer& a : answers) {
    PartGather& g = partOf(partName(a.session_id, a.part));
    g.has_data = true;
    if (a.condition.empty()) {
      ++g.unconditioned_answers;
      continue;
    }
    if (std::find(g.protocol_conditions.begin(), g.protocol_conditions.end(), a.condition) ==
        g.protocol_conditions.end()) {
      g.extra_conditions.insert(a.condition);
    }
    if (std::find(g.protocol_items.begin(), g.protocol_items.end(), a.item) ==
        g.protocol_items.end()) {
      g.extra_items.insert(a.item);
    }
    g.answered_items.insert(a.item);
    auto& [sum, count] = g.cells[{session_participant[a.session_id], a.condition}].likert[a.item];
    sum += static_cast<double>(a.value);
    ++count;
  }

  // the tables, part by part
  for (const std::string& name : part_order) {
    PartGather& g = parts[name];
    if (!g.has_data) {
      results.notes.push_back("part " + name +
                              ": no recorded trial and no answer in the database; left out");
      continue;
    }
    PartResults part;
    part.name = name;
    part.conditions = g.protocol_conditions;
    for (const std::string& c : g.extra_conditions) part.conditions.push_back(c);
    for (const std::string& item : g.protocol_items) {
      if (g.answered_items.count(item) != 0) part.items.push_back(item);
    }
    for (const std::string& item : g.extra_items) part.items.push_back(item);
    std::set<std::string> people;
    for (const auto& [key, cell] : g.cells) people.insert(key.first);
    part.participants.assign(people.begin(), people.end());
    std::sort(part.participants.begin(), part.participants.end(), naturalLess);

    for (const std::string& participant : part.participants) {
      std::vector<ConditionResult> row;
      for (const std::string& condition : part.conditions) {
        ConditionResult result;
        result.likert.resize(part.items.size());
        const auto it = g.cells.find({participant, condition});
        if (it != g.cells.end()) {
          const CellSums& s = it->second;
          result.completed_trials = s.completed;
          result.timed_trials = s.timed;
          result.unfinished_trials = s.unfinished;
          result.repeated_trials = s.repeated;
          if (s.timed > 0) result.completion_time = s.time / s.timed;
          if (s.completed > 0) result.contacts = s.contacts / s.completed;
          if (s.stroop_n > 0) result.stroop_score = s.stroop / s.stroop_n;
          for (std::size_t i = 0; i < part.items.size(); ++i) {
            const auto answer = s.likert.find(part.items[i]);
            if (answer != s.likert.end()) {
              result.likert[i] = answer->second.first / answer->second.second;
            }
          }
        }
        row.push_back(std::move(result));
      }
      part.cells.push_back(std::move(row));
    }
    if (g.unconditioned_answers > 0) {
      results.notes.push_back("part " + name + ": " + std::to_string(g.unconditioned_answers) +
                              " answers without a condition (a questionnaire on the whole part) "
                              "are not tabulated");
    }
    results.parts.push_back(std::move(part));
  }
  return results;
}

}  // namespace glissade::analysis
