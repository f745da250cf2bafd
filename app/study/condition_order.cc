#include "study/condition_order.h"

#include <stdexcept>
#include <string>
#include <utility>

#include "glissade/sim/portable_random.h"

namespace glissade::study {
namespace {

void checkCount(const char* function, int n) {
  if (n < 1) {
    throw std::invalid_argument(std::string(function) + ": n: " + std::to_string(n) +
                                ": expected at least one condition");
  }
}

}  // namespace

std::vector<std::vector<int>> williamsSquare(int n) {
  checkCount("williamsSquare", n);
  // first row: 0, 1, n-1, 2, n-2, ... (the neighbour differences 1, -2, 3, -4, ... are all
  // distinct mod n for even n, which is what balances the neighbours)
  std::vector<int> first(n);
  for (int j = 0; j < n; ++j) first[j] = (j % 2 == 1) ? (j + 1) / 2 : (n - j / 2) % n;
  std::vector<std::vector<int>> rows;
  for (int r = 0; r < n; ++r) {
    std::vector<int> row(n);
    for (int j = 0; j < n; ++j) row[j] = (first[j] + r) % n;
    rows.push_back(std::move(row));
  }
  // odd n: the mirror rows give every ordered pair its missing direction
  if (n % 2 == 1) {
    for (int r = 0; r < n; ++r) {
      rows.emplace_back(rows[r].rbegin(), rows[r].rend());
    }
  }
  return rows;
}

std::vector<int> seededShuffle(int n, std::uint64_t seed, int participant) {
  checkCount("seededShuffle", n);
  if (participant < 0) {
    throw std::invalid_argument("seededShuffle: participant: " + std::to_string(participant) +
                                ": expected a participant number >= 0");
  }
  std::seed_seq seeds{static_cast<std::uint32_t>(seed & 0xffffffffu),
                      static_cast<std::uint32_t>(seed >> 32),
                      static_cast<std::uint32_t>(participant)};
  RandomEngine engine(seeds);
  std::vector<int> order(n);
  for (int i = 0; i < n; ++i) order[i] = i;
  shuffleItems(engine, &order);
  return order;
}

std::vector<int> conditionOrder(const OrderRule& rule, int n, int participant) {
  checkCount("conditionOrder", n);
  if (participant < 0) {
    throw std::invalid_argument("conditionOrder: participant: " + std::to_string(participant) +
                                ": expected a participant number >= 0");
  }
  if (rule.kind == OrderKind::kRandom) return seededShuffle(n, rule.seed, participant);
  const std::vector<std::vector<int>> square = williamsSquare(n);
  return square[participant % square.size()];
}

std::vector<int> conditionOrder(const StudyPart& part, int participant) {
  return conditionOrder(part.order, static_cast<int>(part.conditions.size()), participant);
}

bool positionsBalanced(const std::vector<std::vector<int>>& orders, int n) {
  if (n < 1) return false;
  // counts[position][condition]
  std::vector<std::vector<int>> counts(n, std::vector<int>(n, 0));
  for (const auto& order : orders) {
    if (static_cast<int>(order.size()) != n) return false;
    std::vector<bool> seen(n, false);
    for (int p = 0; p < n; ++p) {
      const int c = order[p];
      if (c < 0 || c >= n || seen[c]) return false;
      seen[c] = true;
      ++counts[p][c];
    }
  }
  // every cell equal to the first
  for (const auto& at_position : counts) {
    for (int count : at_position) {
      if (count != counts[0][0]) return false;
    }
  }
  return true;
}

bool firstParticipantsBalanced(const StudyPart& part, int participant_count) {
  std::vector<std::vector<int>> orders;
  for (int i = 0; i < participant_count; ++i) orders.push_back(conditionOrder(part, i));
  return positionsBalanced(orders, static_cast<int>(part.conditions.size()));
}

}  // namespace glissade::study
