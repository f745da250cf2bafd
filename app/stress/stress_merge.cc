#include "stress/stress_merge.h"

#include <algorithm>
#include <fstream>
#include <numeric>

#include "glissade/io/input_error.h"

namespace glissade {
namespace {

// The value of `key` in `object`, checked to be of the type T can be read from.
template <typename T>
T field(const nlohmann::json& object, const std::string& key, const std::string& where,
        const std::string& file) {
  const std::string name = where.empty() ? key : where + "." + key;
  if (!object.is_object() || !object.contains(key)) {
    throw InputError(file, 0, name, "(missing)", "a glissade stress report (stress --json)");
  }
  const nlohmann::json& v = object.at(key);
  bool ok;
  if constexpr (std::is_same_v<T, std::string>) ok = v.is_string();
  else if constexpr (std::is_floating_point_v<T>) ok = v.is_number();
  else if constexpr (std::is_same_v<T, std::vector<int>>) ok = v.is_array() && std::all_of(v.begin(), v.end(), [](const auto& e) { return e.is_number_integer(); });
  else if constexpr (std::is_unsigned_v<T>) ok = v.is_number_unsigned() || (v.is_number_integer() && v.get<long long>() >= 0);
  else ok = v.is_number_integer();
  if (!ok) throw InputError(file, 0, name, v.dump(), "a value of the report's type");
  return v.get<T>();
}

}  // namespace

StressReport stressFromJson(const nlohmann::json& json, const std::string& file) {
  StressReport r;
  const nlohmann::json& sweep = json.is_object() && json.contains("sweep") ? json["sweep"] : nlohmann::json();
  if (!sweep.is_object()) {
    throw InputError(file, 0, "sweep", "(missing)", "a glissade stress report (stress --json)");
  }
  StressOptions& o = r.options;
  o.seed = field<unsigned>(sweep, "seed", "sweep", file);
  o.first_episode = field<int>(sweep, "first_episode", "sweep", file);
  o.episodes = field<int>(sweep, "episodes", "sweep", file);
  o.episode_s = field<double>(sweep, "episode_s", "sweep", file);
  const std::string dynamics = field<std::string>(sweep, "dynamics", "sweep", file);
  if (dynamics != "kinematic" && dynamics != "multibody") {
    throw InputError(file, 0, "sweep.dynamics", dynamics, "kinematic or multibody");
  }
  o.dynamics = dynamics == "kinematic" ? Dynamics::kKinematic : Dynamics::kMultiBody;
  r.wall_s = field<double>(sweep, "wall_s", "sweep", file);
  // the arms swept (not in the reports of versions before `stress --robot`: "")
  if (sweep.contains("robots")) r.robots = field<std::string>(sweep, "robots", "sweep", file);
  if (o.episodes < 0 || o.first_episode < 0) {
    throw InputError(file, 0, "sweep.episodes", std::to_string(o.episodes), "a count >= 0 from an episode >= 0");
  }
  o.modes.clear();
  const nlohmann::json& modes = json.contains("modes") ? json["modes"] : nlohmann::json();
  if (!sweep.contains("modes") || !sweep["modes"].is_array() || !modes.is_object()) {
    throw InputError(file, 0, "modes", "(missing)", "a glissade stress report (stress --json)");
  }
  for (const nlohmann::json& name : sweep["modes"]) {
    FilterMode mode;
    if (!name.is_string() || !parseFilterMode(name.get<std::string>().c_str(), &mode)) {
      throw InputError(file, 0, "sweep.modes", name.dump(), "off, stop, vsd, tr-tr, tt-rr or qp");
    }
    const std::string key = name.get<std::string>();
    if (!modes.contains(key)) throw InputError(file, 0, "modes." + key, "(missing)", "the mode's counts");
    const nlohmann::json& m = modes[key];
    const std::string at = "modes." + key;
    ModeStress s;
    s.mode = mode;
    s.episodes = field<int>(m, "episodes", at, file);
    s.ticks = field<long>(m, "ticks", at, file);
    s.limited_ticks = field<long>(m, "limited_ticks", at, file);
    s.penetrations = field<int>(m, "penetrations", at, file);
    s.worst_penetration = field<double>(m, "worst_penetration_m", at, file);
    // the worst cases' episodes (not in the reports of versions before them: -1)
    if (m.contains("worst_penetration_episode")) {
      s.worst_penetration_episode = field<int>(m, "worst_penetration_episode", at, file);
    }
    if (m.contains("worst_joint_excess_episode")) {
      s.worst_joint_excess_episode = field<int>(m, "worst_joint_excess_episode", at, file);
    }
    s.joint_limit_violations = field<int>(m, "joint_limit_violations", at, file);
    s.worst_joint_excess = field<double>(m, "worst_joint_excess_rad", at, file);
    s.nan = field<int>(m, "nan", at, file);
    s.speed_excess_ticks = field<long>(m, "speed_excess_ticks", at, file);
    s.worst_speed_excess = field<double>(m, "worst_speed_excess", at, file);
    s.stuck_us = field<long>(m, "stuck_us", at, file);
    s.inside_starts = field<int>(m, "inside_starts", at, file);
    s.inside_recovered = field<int>(m, "inside_recovered", at, file);
    s.past_limit_starts = field<int>(m, "past_limit_starts", at, file);
    s.past_limit_recovered = field<int>(m, "past_limit_recovered", at, file);
    s.garbage_episodes = field<int>(m, "garbage_episodes", at, file);
    s.garbage_moved = field<int>(m, "garbage_moved", at, file);
    s.violating = field<std::vector<int>>(m, "violating_episodes", at, file);
    if (s.episodes != o.episodes) {
      throw InputError(file, 0, at + ".episodes", std::to_string(s.episodes),
                       "the sweep's " + std::to_string(o.episodes) + " episodes");
    }
    o.modes.push_back(mode);
    r.modes.push_back(s);
  }
  return r;
}

StressReport readStressFile(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path, 0, "file", path, "a readable stress report (stress --json)");
  nlohmann::json json;
  try {
    json = nlohmann::json::parse(in);
  } catch (const nlohmann::json::parse_error& e) {
    throw InputError(path, 0, "JSON", e.what(), "a stress report as stress --json writes it");
  }
  return stressFromJson(json, path);
}

StressReport mergeStress(const std::vector<StressReport>& shards, const std::vector<std::string>& files) {
  if (shards.empty()) throw InputError("--merge: (no file): expected the reports of a sweep's shards");
  const StressOptions& first = shards[0].options;
  for (std::size_t i = 1; i < shards.size(); ++i) {
    const StressOptions& o = shards[i].options;
    const auto differs = [&](const std::string& what, const std::string& a, const std::string& b) {
      throw InputError("--merge: " + files[i] + ": " + what + " " + b + ", " + files[0] + ": " + a +
                       ": expected shards of one sweep (same seed, episode length, dynamics, modes and robots)");
    };
    if (o.seed != first.seed) differs("seed", std::to_string(first.seed), std::to_string(o.seed));
    if (o.episode_s != first.episode_s) {
      differs("episode_s", std::to_string(first.episode_s), std::to_string(o.episode_s));
    }
    const auto dynamics = [](Dynamics d) { return d == Dynamics::kKinematic ? "kinematic" : "multibody"; };
    if (o.dynamics != first.dynamics) differs("dynamics", dynamics(first.dynamics), dynamics(o.dynamics));
    const auto modes = [](const std::vector<FilterMode>& list) {
      std::string names;
      for (FilterMode m : list) names += (names.empty() ? "" : ",") + std::string(toString(m));
      return names;
    };
    if (o.modes != first.modes) differs("modes", modes(first.modes), modes(o.modes));
    if (shards[i].robots != shards[0].robots) differs("robots", shards[0].robots, shards[i].robots);
  }
  // the shards in episode order: they must tile one range
  std::vector<std::size_t> order(shards.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return shards[a].options.first_episode < shards[b].options.first_episode;
  });
  for (std::size_t k = 1; k < order.size(); ++k) {
    const StressOptions& before = shards[order[k - 1]].options;
    const StressOptions& next = shards[order[k]].options;
    const int end = before.first_episode + before.episodes;
    if (next.first_episode < end) {
      throw InputError("--merge: " + files[order[k]] + " (episodes from " + std::to_string(next.first_episode) +
                       ") overlaps " + files[order[k - 1]] + " (to " + std::to_string(end - 1) +
                       "): expected each episode in one shard");
    }
    if (next.first_episode > end) {
      throw InputError("--merge: episodes " + std::to_string(end) + " to " +
                       std::to_string(next.first_episode - 1) + " are in none of the files: expected "
                       "every shard of the sweep");
    }
  }
  StressReport merged;
  merged.options = first;
  merged.robots = shards[0].robots;
  merged.options.first_episode = shards[order[0]].options.first_episode;
  merged.options.episodes = 0;
  merged.modes = shards[order[0]].modes;
  for (ModeStress& m : merged.modes) {
    ModeStress empty;  // every count zero, the mode kept
    empty.mode = m.mode;
    m = empty;
  }
  for (std::size_t k : order) {
    const StressReport& r = shards[k];
    merged.options.episodes += r.options.episodes;
    merged.wall_s += r.wall_s;
    for (std::size_t i = 0; i < merged.modes.size(); ++i) {
      ModeStress& m = merged.modes[i];
      const ModeStress& s = r.modes[i];
      m.episodes += s.episodes;
      m.ticks += s.ticks;
      m.limited_ticks += s.limited_ticks;
      m.penetrations += s.penetrations;
      // in episode order, so the first of equal worst cases is kept, as in one sweep
      keepWorst(s.worst_penetration, s.worst_penetration_episode, &m.worst_penetration,
                &m.worst_penetration_episode);
      m.joint_limit_violations += s.joint_limit_violations;
      keepWorst(s.worst_joint_excess, s.worst_joint_excess_episode, &m.worst_joint_excess,
                &m.worst_joint_excess_episode);
      m.nan += s.nan;
      m.speed_excess_ticks += s.speed_excess_ticks;
      m.worst_speed_excess = std::max(m.worst_speed_excess, s.worst_speed_excess);
      m.stuck_us += s.stuck_us;
      m.inside_starts += s.inside_starts;
      m.inside_recovered += s.inside_recovered;
      m.past_limit_starts += s.past_limit_starts;
      m.past_limit_recovered += s.past_limit_recovered;
      m.garbage_episodes += s.garbage_episodes;
      m.garbage_moved += s.garbage_moved;
      // each shard lists its first 20 in order: the first 20 of the whole are among them
      for (int e : s.violating) {
        if (m.violating.size() < 20) m.violating.push_back(e);
      }
    }
  }
  return merged;
}

}  // namespace glissade
