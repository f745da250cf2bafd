// A sweep run in shards and merged is the unsharded sweep, exactly: every count, worst case and
// the first violating episodes (the spring-damper mode has some, so the lists are tested too),
// whatever order the shards come in. Shards that overlap, leave a gap or belong to another sweep
// are refused, and so is a malformed report, naming its file and field.
#include "stress/stress_merge.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "glissade/io/input_error.h"
#include "glissade/sim/portable_random.h"
#include "stress/shard.h"

namespace glissade {
namespace {

StressOptions smallSweep() {
  StressOptions o;
  o.episodes = 14;
  o.first_episode = 3;
  o.seed = 5;
  o.modes = {FilterMode::kTrTr, FilterMode::kVsd, FilterMode::kOff};
  o.episode_s = 0.3;
  // one thread: with dynamics, two threads can still differ from one in the last digits of
  // the worst penetration (Bullet's multibody contacts; a known limit, see docs/large-runs.md)
  o.threads = 1;
  return o;
}

nlohmann::json withoutWallTime(nlohmann::json j) {
  j["sweep"].erase("wall_s");
  return j;
}

// The message of the InputError `f` throws, or "" if it throws none.
template <typename F>
std::string refusal(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(StressMerge, ShardsMergeToTheUnshardedSweep) {
  const StressOptions whole = smallSweep();
  const nlohmann::json expected = withoutWallTime(stressJson(runStress(whole)));
  ASSERT_GT(expected["modes"]["vsd"]["violating_episodes"].size() +
                expected["modes"]["off"]["violating_episodes"].size(),
            0u)
      << "the sweep should find violations without a sliding filter";

  for (const int n : {1, 2, 4, 5}) {
    std::vector<StressReport> shards;
    std::vector<std::string> files;
    for (int k = 1; k <= n; ++k) {
      const ShardRange range = shardRange(whole.episodes, {k, n});
      StressOptions part = whole;
      part.first_episode = whole.first_episode + range.begin;
      part.episodes = range.end - range.begin;
      // through the file format, as from separate machines
      shards.push_back(stressFromJson(stressJson(runStress(part)), "shard" + std::to_string(k)));
      files.push_back("shard" + std::to_string(k) + ".json");
    }
    RandomEngine rng(n);
    std::vector<std::size_t> order(shards.size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
    shuffleItems(rng, &order);
    std::vector<StressReport> shuffled;
    std::vector<std::string> shuffled_files;
    for (std::size_t i : order) {
      shuffled.push_back(shards[i]);
      shuffled_files.push_back(files[i]);
    }
    const StressReport merged = mergeStress(shuffled, shuffled_files);
    EXPECT_EQ(withoutWallTime(stressJson(merged)).dump(), expected.dump()) << n << " shards";
  }
}

TEST(StressMerge, RefusesShardsThatAreNotOneSweep) {
  StressOptions o = smallSweep();
  o.episodes = 2;
  o.modes = {FilterMode::kTrTr};
  const StressReport a = runStress(o);  // episodes 3, 4
  o.first_episode = 5;
  const StressReport b = runStress(o);  // 5, 6
  o.first_episode = 8;
  const StressReport gap = runStress(o);  // 8, 9: 7 is missing
  o.first_episode = 4;
  const StressReport overlap = runStress(o);  // 4, 5
  o.first_episode = 5;
  o.seed = 6;
  const StressReport other_seed = runStress(o);

  EXPECT_EQ(mergeStress({a, b}, {"a", "b"}).options.episodes, 4);
  EXPECT_NE(refusal([&] { mergeStress({a, b, gap}, {"a", "b", "gap"}); })
                .find("episodes 7 to 7 are in none of the files"),
            std::string::npos);
  EXPECT_NE(refusal([&] { mergeStress({a, overlap}, {"a", "o"}); }).find("o (episodes from 4) overlaps a (to 4)"),
            std::string::npos);
  EXPECT_NE(refusal([&] { mergeStress({a, other_seed}, {"a", "s"}); }).find("s: seed 6, a: 5"),
            std::string::npos);
  EXPECT_NE(refusal([&] { mergeStress({}, {}); }).find("--merge"), std::string::npos);
  // a shard of another arm's sweep
  StressReport other_robot = b;
  other_robot.robots = "lift_arm (4 joints, column to fore)";
  EXPECT_NE(refusal([&] { mergeStress({a, other_robot}, {"a", "r"}); })
                .find("r: robots lift_arm (4 joints, column to fore), a: ur5 (6 joints"),
            std::string::npos);
}

TEST(StressMerge, AMalformedReportIsRefusedNamingItsFileAndField) {
  StressOptions o = smallSweep();
  o.episodes = 1;
  o.modes = {FilterMode::kTrTr};
  const nlohmann::json good = stressJson(runStress(o));
  EXPECT_NO_THROW(stressFromJson(good, "good.json"));
  nlohmann::json missing = good;
  missing["modes"]["tr-tr"].erase("ticks");
  EXPECT_NE(refusal([&] { stressFromJson(missing, "m.json"); }).find("m.json"), std::string::npos);
  EXPECT_NE(refusal([&] { stressFromJson(missing, "m.json"); }).find("modes.tr-tr.ticks"), std::string::npos);
  nlohmann::json wrong = good;
  wrong["sweep"]["seed"] = "five";
  EXPECT_NE(refusal([&] { stressFromJson(wrong, "w.json"); }).find("sweep.seed"), std::string::npos);
  wrong = good;
  wrong["sweep"]["modes"] = {"fast"};
  EXPECT_NE(refusal([&] { stressFromJson(wrong, "w.json"); }).find("\"fast\""), std::string::npos);
  EXPECT_NE(refusal([&] { stressFromJson(nlohmann::json::array(), "a.json"); }).find("sweep"), std::string::npos);
  EXPECT_NE(refusal([&] { readStressFile("/nonexistent/r.json"); }).find("/nonexistent/r.json"), std::string::npos);
}

TEST(Shard, RangesTileTheItemsEvenly) {
  for (int items = 0; items <= 40; ++items) {
    for (int n = 1; n <= 12; ++n) {
      int next = 0, smallest = items, largest = 0;
      for (int k = 1; k <= n; ++k) {
        const ShardRange r = shardRange(items, {k, n});
        EXPECT_EQ(r.begin, next) << items << " items, shard " << k << "/" << n;
        next = r.end;
        smallest = std::min(smallest, r.end - r.begin);
        largest = std::max(largest, r.end - r.begin);
      }
      EXPECT_EQ(next, items);
      EXPECT_LE(largest - smallest, 1);
    }
  }
  EXPECT_EQ(shardRange(2000000000, {3, 3}).end, 2000000000);  // no overflow
}

TEST(Shard, ReadsKOfNAndRefusesTheRest) {
  EXPECT_EQ(parseShard("3/8", "--shard").index, 3);
  EXPECT_EQ(parseShard("3/8", "--shard").count, 8);
  for (const std::string bad : {"0/4", "5/4", "4", "/4", "1/", "a/b", "1/4x", "-1/4", "1/0", " 1/4"}) {
    EXPECT_NE(refusal([&] { parseShard(bad, "--shard"); }).find("--shard: " + bad + ": expected K/N"),
              std::string::npos)
        << bad;
  }
}

}  // namespace
}  // namespace glissade
