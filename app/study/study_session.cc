#include "study/study_session.h"

#include <algorithm>
#include <cstdio>
#include <map>
#include <set>
#include <stdexcept>

#include <xxhash.h>

#include "glissade/io/input_error.h"
#include "study/condition_order.h"

namespace glissade::study {

std::string protocolHash(const std::string& text) {
  const XXH128_hash_t h = XXH3_128bits(text.data(), text.size());
  char hex[48];
  std::snprintf(hex, sizeof hex, "xxh3-128:%016llx%016llx",
                static_cast<unsigned long long>(h.high64), static_cast<unsigned long long>(h.low64));
  return hex;
}

const char* toString(SessionStepKind kind) {
  switch (kind) {
    case SessionStepKind::kInstructions: return "instructions";
    case SessionStepKind::kPractice: return "practice";
    case SessionStepKind::kTrial: return "trial";
    case SessionStepKind::kQuestionnaire: return "questionnaire";
    case SessionStepKind::kFinished: return "finished";
  }
  return "?";
}

namespace {

SessionStep stepOf(SessionStepKind kind) {
  SessionStep s;
  s.kind = kind;
  return s;
}

// The whole plan of a session for one row of the condition orders.
std::vector<SessionStep> planSteps(const StudyProtocol& protocol, int order_row) {
  std::vector<SessionStep> steps;
  if (!protocol.instructions.empty()) steps.push_back(stepOf(SessionStepKind::kInstructions));
  int ordinal = 0;
  for (int p = 0; p < static_cast<int>(protocol.parts.size()); ++p) {
    const StudyPart& part = protocol.parts[p];
    if (!part.instructions.empty()) {
      SessionStep s;
      s.kind = SessionStepKind::kInstructions;
      s.part = p;
      steps.push_back(s);
    }
    for (int c : conditionOrder(part, order_row)) {
      SessionStep s;
      s.part = p;
      s.condition = c;
      if (part.practice.duration_s > 0.0) {
        s.kind = SessionStepKind::kPractice;
        s.duration = part.practice.duration_s;
        steps.push_back(s);
        s.duration = 0.0;
      }
      const int runs = part.practice.trials + part.trials;
      for (int run = 0; run < runs; ++run) {
        s.kind = SessionStepKind::kTrial;
        s.practice = run < part.practice.trials;
        s.repetition = s.practice ? run : run - part.practice.trials;
        s.ordinal = ordinal++;
        steps.push_back(s);
      }
      s.practice = false;
      s.repetition = 0;
      s.ordinal = -1;
      if (part.questionnaire && protocol.questionnaire) {
        s.kind = SessionStepKind::kQuestionnaire;
        steps.push_back(s);
      }
    }
  }
  steps.push_back(stepOf(SessionStepKind::kFinished));
  return steps;
}

}  // namespace

StudySession::StudySession(record::StudyDatabase& db, const StudyProtocol& protocol,
                           const std::string& protocol_text, const StudySessionOptions& options)
    : db_(db), protocol_(protocol), options_(options) {
  const std::string& id = options.participant;
  std::map<int, record::Trial> kept;  // by ordinal: what an interrupted session already did
  std::set<std::pair<int, std::string>> answered;  // (part, condition) fully answered
  if (db_.participant(id)) {
    const std::optional<record::ResumePoint> resume = db_.findInterruptedSession(id);
    if (!resume) {
      throw InputError(db_.path(), 0, "participant", id,
                       "a participant not yet in the database, or one whose session was "
                       "interrupted (another participant id, or another database)");
    }
    session_id_ = resume->session_id;
    resumed_ = true;
    for (const record::Trial& t : db_.trials(session_id_)) {
      if (t.state == record::TrialState::kCompleted || t.state == record::TrialState::kAborted) {
        kept[t.start.ordinal] = t;
      }
    }
    if (resume->interrupted) {
      interrupted_trial_ = resume->interrupted->trial_id;
      interrupted_ordinal_ = resume->interrupted->ordinal;
    }
    if (protocol_.questionnaire) {
      std::map<std::pair<int, std::string>, std::set<std::string>> items;
      for (const record::Answer& a : db_.answers(session_id_)) items[{a.part, a.condition}].insert(a.item);
      for (const auto& [key, got] : items) {
        if (got.size() >= protocol_.questionnaire->items.size()) answered.insert(key);
      }
    }
  } else {
    db_.addParticipant(id, options.note);
    session_id_ = db_.startSession({id, protocol.name, protocolHash(protocol_text), protocol_text});
  }
  if (options.order_row >= 0) {
    order_row_ = options.order_row;
  } else {
    const std::vector<record::Participant> all = db_.participants();
    order_row_ = static_cast<int>(
        std::find_if(all.begin(), all.end(), [&](const auto& p) { return p.id == id; }) - all.begin());
  }

  steps_ = planSteps(protocol_, order_row_);
  if (!resumed_) return;
  // a resumed session: what was recorded must be this plan's, in its places
  for (SessionStep& s : steps_) {
    if (s.kind != SessionStepKind::kTrial) continue;
    const auto k = kept.find(s.ordinal);
    if (k == kept.end()) continue;
    const StudyPart& part = protocol_.parts[s.part];
    if (k->second.start.part != s.part || k->second.start.condition != part.conditions[s.condition].name) {
      throw InputError(db_.path(), 0, "participant", id,
                       "the conditions in the order recorded for this session (trial " +
                           std::to_string(k->second.id) + " is " + k->second.start.condition +
                           " where order row " + std::to_string(order_row_) + " has " +
                           part.conditions[s.condition].name +
                           "): resume with the order row the session started with");
    }
    s.kept = k->second;
  }
  // practice and instructions are not done again for what is all kept, nor answers asked again
  auto all_kept = [&](int part, int condition) {
    for (const SessionStep& s : steps_) {
      if (s.kind == SessionStepKind::kTrial && s.part == part &&
          (condition < 0 || s.condition == condition) && !s.kept) {
        return false;
      }
    }
    return true;
  };
  // the record agrees with the plan: only now is the session running again
  db_.resumeSession(session_id_);
  std::vector<SessionStep> left;
  for (const SessionStep& s : steps_) {
    const bool skip =
        (s.kind == SessionStepKind::kPractice && all_kept(s.part, s.condition)) ||
        (s.kind == SessionStepKind::kInstructions && s.part >= 0 && all_kept(s.part, -1)) ||
        (s.kind == SessionStepKind::kQuestionnaire &&
         answered.count({s.part, protocol_.parts[s.part].conditions[s.condition].name}) > 0);
    if (!skip) left.push_back(s);
  }
  steps_ = std::move(left);
}

const StudyPart* StudySession::part() const {
  const SessionStep& s = step();
  return s.part >= 0 ? &protocol_.parts[s.part] : nullptr;
}

const StudyCondition* StudySession::condition() const {
  const SessionStep& s = step();
  return s.part >= 0 && s.condition >= 0 ? &protocol_.parts[s.part].conditions[s.condition]
                                         : nullptr;
}

StudyTrialPlan StudySession::trialPlan() const {
  const SessionStep& s = step();
  if (s.kind != SessionStepKind::kTrial) {
    throw std::logic_error("StudySession::trialPlan: the current step is not a trial");
  }
  const StudyPart& part = protocol_.parts[s.part];
  StudyTrialPlan plan;
  plan.start = {session_id_, s.part, part.conditions[s.condition].name, "", s.practice,
                s.repetition, s.ordinal, 0.0};
  if (!s.practice) plan.stroop = part.stroop;
  plan.stroop_seed = options_.seed * 7919u + static_cast<unsigned>((order_row_ + 1) * 131 + s.ordinal + 1);
  plan.sample_decimation = options_.sample_decimation;
  plan.timeout = options_.trial_timeout;
  if (interrupted_trial_ != 0 && s.ordinal == interrupted_ordinal_) {
    plan.repeats = interrupted_trial_;
    plan.repeat_reason = "interrupted (the session was cut short and resumed)";
  }
  return plan;
}

nlohmann::json StudySession::setupJson() const {
  const StudyCondition* c = condition();
  if (c == nullptr) throw std::logic_error("StudySession::setupJson: no condition at this step");
  return setupToJson(*part(), *c, options_.dynamics);
}

void StudySession::submitAnswers(const std::vector<int>& values) {
  const SessionStep& s = step();
  if (s.kind != SessionStepKind::kQuestionnaire) {
    throw std::logic_error("StudySession::submitAnswers: the current step is no questionnaire");
  }
  const Questionnaire& q = *protocol_.questionnaire;
  if (values.size() != q.items.size()) {
    throw std::invalid_argument("questionnaire: " + std::to_string(values.size()) +
                                " answers: expected one per item (" + std::to_string(q.items.size()) + ")");
  }
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (values[i] < 1 || values[i] > q.scale_points) {
      throw std::invalid_argument("questionnaire: item " + q.items[i].id + ": " +
                                  std::to_string(values[i]) + ": expected 1 to " +
                                  std::to_string(q.scale_points));
    }
  }
  const std::string& condition = protocol_.parts[s.part].conditions[s.condition].name;
  for (std::size_t i = 0; i < values.size(); ++i) {
    db_.recordAnswer({session_id_, s.part, condition, q.items[i].id, values[i], ""});
  }
  next();
}

void StudySession::next() {
  if (finished()) return;
  if (step().kind == SessionStepKind::kTrial && step().ordinal == interrupted_ordinal_) {
    interrupted_trial_ = 0;  // repeated now (or kept): never again
    interrupted_ordinal_ = -1;
  }
  ++index_;
  if (finished()) db_.endSession(session_id_, record::SessionState::kCompleted);
}

void StudySession::abort() {
  if (finished()) return;
  db_.endSession(session_id_, record::SessionState::kAborted);
  index_ = stepCount() - 1;
}

}  // namespace glissade::study
