#include "analysis/statistics.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <numeric>
#include <sstream>
#include <stdexcept>

#include <boost/math/distributions/binomial.hpp>
#include <boost/math/distributions/chi_squared.hpp>
#include <boost/math/distributions/normal.hpp>

namespace glissade::analysis {
namespace {

// scipy 1.10 wilcoxon(method='auto') is exact up to this many pairs (zeros included).
constexpr std::size_t kWilcoxonExactMaxPairs = 50;
// scipy 1.10 mannwhitneyu(method='auto') is exact when one sample has at most this many values.
constexpr std::size_t kMannWhitneyExactMaxSmallSample = 8;
// Largest n1 n2 for which the exact U distribution is counted (16 bytes a count). scipy's own
// memo would need n1 n2 (n1 + 1) (n2 + 1) doubles there, so it cannot go this far either; at
// this bound C(n1 + n2, n1) stays below 2^127 for every smaller sample of at most 8 values.
constexpr std::size_t kMannWhitneyExactMaxCells = 1'000'000;

// Exact counts of the Mann-Whitney U distribution, modulo 2^128 while they are built.
__extension__ typedef unsigned __int128 Count;

// Average ranks (1-based, ties share the mean of their ranks) and the sizes of the tie groups.
struct Ranking {
  std::vector<double> ranks;  // rank of values[i]
  std::vector<double> ties;   // size t of every group of t >= 2 equal values
};

Ranking rankAverage(const std::vector<double>& values) {
  const std::size_t n = values.size();
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return values[a] < values[b]; });
  Ranking ranking;
  ranking.ranks.resize(n);
  // walk the groups of equal values [i, j) in sorted order
  for (std::size_t i = 0; i < n;) {
    std::size_t j = i + 1;
    while (j < n && values[order[j]] == values[order[i]]) ++j;
    const double rank = 0.5 * static_cast<double>(i + 1 + j);
    for (std::size_t r = i; r < j; ++r) ranking.ranks[order[r]] = rank;
    if (j - i > 1) ranking.ties.push_back(static_cast<double>(j - i));
    i = j;
  }
  return ranking;
}

std::string describe(double value) {
  std::ostringstream out;
  out << value;
  return out.str();
}

// Rejects NaN and infinity, naming the function, the argument and the index.
void requireFinite(const char* function, const char* name, const std::vector<double>& values) {
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (!std::isfinite(values[i])) {
      throw std::invalid_argument(std::string(function) + ": " + name + "[" +
                                  std::to_string(i) + "] is " + describe(values[i]) +
                                  ", expected a finite number");
    }
  }
}

// Rejects paired samples of unequal size or without any pair.
void requirePaired(const char* function, const std::vector<double>& x,
                   const std::vector<double>& y) {
  if (x.size() != y.size()) {
    throw std::invalid_argument(std::string(function) + ": x has " + std::to_string(x.size()) +
                                " values and y has " + std::to_string(y.size()) +
                                ", expected paired samples of equal size");
  }
  if (x.empty()) {
    throw std::invalid_argument(std::string(function) +
                                ": x and y are empty, expected at least one pair");
  }
  requireFinite(function, "x", x);
  requireFinite(function, "y", y);
}

// The paired differences x - y, computed as numpy does (one double subtraction each).
std::vector<double> differences(const std::vector<double>& x, const std::vector<double>& y) {
  std::vector<double> d(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) d[i] = x[i] - y[i];
  return d;
}

// Upper tail P(Z >= z) of the standard normal, accurate far into the tail.
double normalSf(double z) {
  return boost::math::cdf(boost::math::complement(boost::math::normal_distribution<double>(), z));
}

double normalCdf(double z) {
  return boost::math::cdf(boost::math::normal_distribution<double>(), z);
}

double clampProbability(double p) { return std::clamp(p, 0.0, 1.0); }

// Number of subsets of the ranks {1, ..., n} with each rank sum s = 0 .. n (n + 1) / 2: the
// null distribution of W+ times 2^n (exact in 64 bits for n <= 50).
std::vector<std::uint64_t> wilcoxonCounts(std::size_t n) {
  const std::size_t max_sum = n * (n + 1) / 2;
  std::vector<std::uint64_t> counts(max_sum + 1, 0);
  counts[0] = 1;
  // add rank r to every subset of the ranks below it
  for (std::size_t r = 1; r <= n; ++r) {
    for (std::size_t s = r * (r + 1) / 2; s >= r; --s) counts[s] += counts[s - r];
  }
  return counts;
}

// Number of arrangements of m values of x among n values of y with each U = 0 .. m n: the
// coefficients of the Gaussian binomial [m + n choose m]_q = prod_i (1 - q^(n+i)) / (1 - q^i).
// The products and exact divisions run modulo 2^128; the results are the true counts because
// they are below C(m + n, m) < 2^127 (kMannWhitneyExactMaxCells).
std::vector<Count> mannWhitneyCounts(std::size_t m, std::size_t n) {
  std::vector<Count> counts(m * n + m + 1, 0);
  counts[0] = 1;
  std::size_t degree = 0;
  for (std::size_t i = 1; i <= m; ++i) {
    // multiply by (1 - q^(n + i))
    const std::size_t shift = n + i;
    for (std::size_t j = degree + shift; j >= shift; --j) counts[j] -= counts[j - shift];
    // divide by (1 - q^i), which leaves [n + i choose i]_q of degree i n
    for (std::size_t j = i; j <= degree + shift; ++j) counts[j] += counts[j - i];
    degree = i * n;
  }
  counts.resize(m * n + 1);
  return counts;
}

}  // namespace

Summary summarize(const std::vector<double>& values) {
  if (values.size() < 2) {
    throw std::invalid_argument(
        "summarize: got " + std::to_string(values.size()) +
        " values, expected at least 2 (the sample standard deviation divides by n - 1)");
  }
  requireFinite("summarize", "values", values);
  const double n = static_cast<double>(values.size());
  Summary summary;
  summary.n = static_cast<int>(values.size());
  summary.mean = std::accumulate(values.begin(), values.end(), 0.0) / n;
  // two passes: the squared deviations from the mean, not the difference of large sums
  double squares = 0.0;
  for (double v : values) squares += (v - summary.mean) * (v - summary.mean);
  summary.sd = std::sqrt(squares / (n - 1.0));
  std::vector<double> sorted = values;
  std::sort(sorted.begin(), sorted.end());
  const std::size_t middle = sorted.size() / 2;
  summary.median = sorted.size() % 2 == 1 ? sorted[middle]
                                          : 0.5 * (sorted[middle - 1] + sorted[middle]);
  summary.min = sorted.front();
  summary.max = sorted.back();
  return summary;
}

TestResult friedman(const std::vector<std::vector<double>>& data) {
  if (data.empty()) {
    throw std::invalid_argument("friedman: data has no blocks, expected at least one row");
  }
  const std::size_t k = data.front().size();
  if (k < 3) {
    throw std::invalid_argument("friedman: data[0] has " + std::to_string(k) +
                                " conditions, expected at least 3 (use wilcoxonSignedRank "
                                "or signTest for two)");
  }
  for (std::size_t b = 0; b < data.size(); ++b) {
    if (data[b].size() != k) {
      throw std::invalid_argument("friedman: data[" + std::to_string(b) + "] has " +
                                  std::to_string(data[b].size()) + " conditions, expected " +
                                  std::to_string(k) + " as in data[0]");
    }
    requireFinite("friedman", ("data[" + std::to_string(b) + "]").c_str(), data[b]);
  }
  const double n = static_cast<double>(data.size());
  const double kd = static_cast<double>(k);

  // rank within each block, summing the ranks per condition and the tie terms t (t^2 - 1)
  std::vector<double> rank_sums(k, 0.0);
  double ties = 0.0;
  for (const std::vector<double>& block : data) {
    const Ranking ranking = rankAverage(block);
    for (std::size_t c = 0; c < k; ++c) rank_sums[c] += ranking.ranks[c];
    for (double t : ranking.ties) ties += t * (t * t - 1.0);
  }
  const double correction = 1.0 - ties / (kd * (kd * kd - 1.0) * n);
  if (correction <= 0.0) {
    throw std::invalid_argument(
        "friedman: every block has the same value in all conditions, expected at least one "
        "block that ranks the conditions");
  }

  // the chi-square statistic in scipy's order of operations
  double ssbn = 0.0;
  for (double r : rank_sums) ssbn += r * r;
  const double chi2 = (12.0 / (kd * n * (kd + 1.0)) * ssbn - 3.0 * n * (kd + 1.0)) / correction;

  TestResult result;
  result.test = "Friedman";
  result.statistic = chi2;
  // a statistic rounded below zero means equal rank sums: nothing in the upper tail is excluded
  result.p_value =
      chi2 <= 0.0 ? 1.0
                  : boost::math::cdf(boost::math::complement(
                        boost::math::chi_squared_distribution<double>(kd - 1.0), chi2));
  result.method = "asymptotic";
  result.effect_size = chi2 / (n * (kd - 1.0));
  result.effect_name = "Kendall's W";
  result.n = static_cast<int>(data.size());
  return result;
}

TestResult signTest(const std::vector<double>& x, const std::vector<double>& y,
                    Alternative alternative) {
  requirePaired("signTest", x, y);
  // count the positive and the non-zero differences
  int positive = 0;
  int nonzero = 0;
  for (double d : differences(x, y)) {
    if (d != 0.0) ++nonzero;
    if (d > 0.0) ++positive;
  }
  if (nonzero == 0) {
    throw std::invalid_argument("signTest: all " + std::to_string(x.size()) +
                                " differences x - y are zero, expected at least one non-zero");
  }
  const boost::math::binomial_distribution<double> binomial(nonzero, 0.5);
  double p = 1.0;
  switch (alternative) {
    case Alternative::kLess:
      p = boost::math::cdf(binomial, positive);
      break;
    case Alternative::kGreater:
      p = positive == 0 ? 1.0 : boost::math::cdf(boost::math::complement(binomial, positive - 1));
      break;
    case Alternative::kTwoSided:
      // for p = 0.5 scipy's "as unlikely or less" two-sided sum is twice the smaller tail
      p = 2 * positive == nonzero
              ? 1.0
              : 2.0 * boost::math::cdf(binomial, std::min(positive, nonzero - positive));
      break;
  }
  TestResult result;
  result.test = "sign test";
  result.statistic = positive;
  result.p_value = clampProbability(p);
  result.method = "exact";
  result.effect_size = static_cast<double>(positive) / nonzero - 0.5;
  result.effect_name = "Cohen's g";
  result.n = nonzero;
  return result;
}

TestResult wilcoxonSignedRank(const std::vector<double>& x, const std::vector<double>& y,
                              Alternative alternative) {
  requirePaired("wilcoxonSignedRank", x, y);
  std::vector<double> d = differences(x, y);
  const std::size_t zeros = static_cast<std::size_t>(std::count(d.begin(), d.end(), 0.0));
  if (zeros == d.size()) {
    throw std::invalid_argument("wilcoxonSignedRank: all " + std::to_string(d.size()) +
                                " differences x - y are zero, expected at least one non-zero");
  }
  // scipy 1.10's method='auto': exact up to 50 pairs, but zeros force the approximation (1.15
  // runs a permutation test for ties or zeros up to 13 pairs, and the approximation above)
  const bool exact = d.size() <= kWilcoxonExactMaxPairs && zeros == 0;
  // zero_method='wilcox': drop the zero differences (only the approximation can have any)
  d.erase(std::remove(d.begin(), d.end(), 0.0), d.end());
  const std::size_t count = d.size();

  // rank |d| and sum the ranks of the positive and of the negative differences
  std::vector<double> magnitudes(count);
  for (std::size_t i = 0; i < count; ++i) magnitudes[i] = std::abs(d[i]);
  const Ranking ranking = rankAverage(magnitudes);
  double r_plus = 0.0;
  double r_minus = 0.0;
  for (std::size_t i = 0; i < count; ++i) (d[i] > 0.0 ? r_plus : r_minus) += ranking.ranks[i];
  const double statistic = alternative == Alternative::kTwoSided ? std::min(r_plus, r_minus) : r_plus;

  double p = 1.0;
  if (exact) {
    // exact null distribution of W+, defined on integers; with ties W+ can be a half-integer,
    // rounded the conservative way for each tail (up for P(W+ <= w), down for P(W+ >= w)), as
    // scipy does since 1.13 (gh-19872; 1.10 rounded down for both, too small a p for `less`)
    const std::vector<std::uint64_t> counts = wilcoxonCounts(count);
    const std::size_t lo = static_cast<std::size_t>(std::floor(r_plus));
    const std::size_t hi = static_cast<std::size_t>(std::ceil(r_plus));
    const auto tail = [&](std::size_t from, std::size_t to) {  // P(from <= W+ <= to)
      std::uint64_t sum = 0;
      for (std::size_t s = from; s <= to; ++s) sum += counts[s];
      return std::ldexp(static_cast<double>(sum), -static_cast<int>(count));
    };
    const std::size_t max_sum = counts.size() - 1;
    switch (alternative) {
      case Alternative::kLess:
        p = tail(0, hi);
        break;
      case Alternative::kGreater:
        p = tail(lo, max_sum);
        break;
      case Alternative::kTwoSided:
        p = std::min(1.0, 2.0 * std::min(tail(0, hi), tail(lo, max_sum)));
        break;
    }
  } else {
    // normal approximation, the variance corrected for tied |d|, no continuity correction
    const double n = static_cast<double>(count);
    const double mean = n * (n + 1.0) * 0.25;
    double variance = n * (n + 1.0) * (2.0 * n + 1.0);
    for (double t : ranking.ties) variance -= 0.5 * t * (t * t - 1.0);
    const double z = (statistic - mean) / std::sqrt(variance / 24.0);
    switch (alternative) {
      case Alternative::kLess:
        p = normalCdf(z);
        break;
      case Alternative::kGreater:
        p = normalSf(z);
        break;
      case Alternative::kTwoSided:
        p = 2.0 * normalSf(std::abs(z));
        break;
    }
  }

  TestResult result;
  result.test = "Wilcoxon signed-rank";
  result.statistic = statistic;
  result.p_value = clampProbability(p);
  result.method = exact ? "exact" : "asymptotic";
  result.effect_size = (r_plus - r_minus) / (r_plus + r_minus);
  result.effect_name = "matched-pairs rank-biserial correlation";
  result.n = static_cast<int>(count);
  return result;
}

TestResult mannWhitneyU(const std::vector<double>& x, const std::vector<double>& y,
                        Alternative alternative) {
  if (x.empty() || y.empty()) {
    throw std::invalid_argument("mannWhitneyU: x has " + std::to_string(x.size()) +
                                " values and y has " + std::to_string(y.size()) +
                                ", expected at least one in each");
  }
  requireFinite("mannWhitneyU", "x", x);
  requireFinite("mannWhitneyU", "y", y);
  const std::size_t n1 = x.size();
  const std::size_t n2 = y.size();

  // rank the two samples together; U of x from its rank sum
  std::vector<double> xy = x;
  xy.insert(xy.end(), y.begin(), y.end());
  const Ranking ranking = rankAverage(xy);
  const double r1 = std::accumulate(ranking.ranks.begin(), ranking.ranks.begin() + n1, 0.0);
  const double cells = static_cast<double>(n1) * static_cast<double>(n2);
  const double u1 = r1 - static_cast<double>(n1) * (static_cast<double>(n1) + 1.0) / 2.0;
  const double u2 = cells - u1;

  // scipy 1.10's method='auto': exact when one sample has at most 8 values and there are no ties
  const bool exact = std::min(n1, n2) <= kMannWhitneyExactMaxSmallSample && ranking.ties.empty() &&
                     n1 * n2 <= kMannWhitneyExactMaxCells;

  // every alternative is an upper tail: of U1, of U2 (by symmetry), or of the larger, doubled
  double u = std::max(u1, u2);
  double factor = 2.0;
  if (alternative == Alternative::kGreater) {
    u = u1;
    factor = 1.0;
  } else if (alternative == Alternative::kLess) {
    u = u2;
    factor = 1.0;
  }

  double p = 1.0;
  if (exact) {
    // P(U >= u) = P(U <= n1 n2 - u) by symmetry, summed in exact counts
    const std::vector<Count> counts = mannWhitneyCounts(std::min(n1, n2), std::max(n1, n2));
    const std::size_t last = n1 * n2 - static_cast<std::size_t>(u);
    Count below = 0;
    Count total = 0;
    for (std::size_t j = 0; j < counts.size(); ++j) {
      total += counts[j];
      if (j <= last) below += counts[j];
    }
    p = factor * static_cast<double>(static_cast<long double>(below) /
                                     static_cast<long double>(total));
  } else {
    // normal approximation with the tie-corrected variance and the continuity correction
    const double n = static_cast<double>(n1 + n2);
    double tie_term = 0.0;
    for (double t : ranking.ties) tie_term += t * t * t - t;
    const double sd = std::sqrt(cells / 12.0 * ((n + 1.0) - tie_term / (n * (n - 1.0))));
    // all values tied: no spread, U at its mean, and scipy's z = -0.5 / 0 = -inf gives p = 1
    p = sd > 0.0 ? factor * normalSf((u - cells / 2.0 - 0.5) / sd) : 1.0;
  }

  TestResult result;
  result.test = "Mann-Whitney U";
  result.statistic = u1;
  result.p_value = clampProbability(p);
  result.method = exact ? "exact" : "asymptotic";
  result.effect_size = 2.0 * u1 / cells - 1.0;
  result.effect_name = "rank-biserial correlation";
  result.n = static_cast<int>(n1 + n2);
  return result;
}

}  // namespace glissade::analysis
