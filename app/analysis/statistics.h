// Descriptive statistics and the non-parametric tests of a within- and between-subject user
// study (Friedman, sign, Wilcoxon signed-rank, Mann-Whitney U).
//
// Every test reproduces scipy 1.10 (Debian 12's python3-scipy 1.10.1), including the choice
// its method='auto' makes between the exact null distribution and the normal or chi-square
// approximation, so that a result can be checked against scipy to 1e-6; tests/app/analysis/
// statistics_test.cc does exactly that. Bad input (too few values, unequal sizes, NaN or
// infinity, data that leave nothing to test) throws std::invalid_argument naming the function,
// the argument and the value: wherever scipy raises or answers NaN, these functions throw.
#pragma once

#include <string>
#include <vector>

namespace glissade::analysis {

// The alternative hypothesis, with scipy's meaning: kLess says the first sample (x, or the
// differences x - y) tends to be smaller, kGreater that it tends to be larger.
enum class Alternative { kTwoSided, kLess, kGreater };

// The descriptive statistics of one sample, in the sample's own unit.
struct Summary {
  int n = 0;            // number of values
  double mean = 0.0;    // arithmetic mean
  double sd = 0.0;      // sample standard deviation (divides by n - 1)
  double median = 0.0;  // middle value, or the mean of the two middle values for even n
  double min = 0.0;     // smallest value
  double max = 0.0;     // largest value
};

// The outcome of one hypothesis test.
struct TestResult {
  std::string test;          // which test, e.g. "Wilcoxon signed-rank"
  double statistic = 0.0;    // the test statistic, exactly as scipy reports it
  double p_value = 1.0;      // p-value for the alternative asked for, in [0, 1]
  std::string method;        // "exact" (exact null distribution) or "asymptotic"
  double effect_size = 0.0;  // see effect_name and each function's comment
  std::string effect_name;   // e.g. "Kendall's W"
  int n = 0;                 // observations the test used (blocks, non-zero pairs, or n1 + n2)
};

// Returns the summary of `values`; needs at least two finite values (the sample standard
// deviation divides by n - 1).
Summary summarize(const std::vector<double>& values);

// Friedman's test that k >= 3 related conditions have the same distribution; data[block]
// [condition], one block (participant) per row, each with the same number of conditions.
// The statistic is the tie-corrected chi-square of scipy.stats.friedmanchisquare, its p-value
// from the chi-square distribution with k - 1 degrees of freedom (method "asymptotic"). The
// effect size is Kendall's W = chi2 / (n (k - 1)) in [0, 1], 1 when every block ranks the
// conditions alike. Throws when every block is all ties (scipy answers NaN).
TestResult friedman(const std::vector<std::vector<double>>& data);

// The paired sign test, as scipy.stats.binomtest(k, n, 0.5, alternative): the differences
// x - y, zeros dropped, n the number left and the statistic k the number of positive ones; the
// p-value is exact (binomial). The effect size is Cohen's g = k / n - 0.5 in [-0.5, 0.5],
// positive when x tends to be larger. Throws when every difference is zero.
TestResult signTest(const std::vector<double>& x, const std::vector<double>& y,
                    Alternative alternative);

// The Wilcoxon signed-rank test on the paired differences x - y, as scipy 1.10's
// wilcoxon(x, y, zero_method='wilcox', correction=False, alternative, method='auto'). That
// picks the exact null distribution of W+ when there are at most 50 pairs and no zero
// difference, and otherwise the normal approximation, with the zeros dropped and the variance
// corrected for ties. With ties but no zeros scipy 1.10 stays exact and looks W+ up truncated to
// an integer (an approximation scipy makes, reproduced here). The statistic is min(W+, W-) for
// kTwoSided and W+ otherwise. The effect size is the matched-pairs rank-biserial correlation
// (W+ - W-) / (W+ + W-) in [-1, 1], positive when x tends to be larger. Throws when every
// difference is zero.
TestResult wilcoxonSignedRank(const std::vector<double>& x, const std::vector<double>& y,
                              Alternative alternative);

// The Mann-Whitney U test on two independent samples, as scipy 1.10's
// mannwhitneyu(x, y, use_continuity=True, alternative, method='auto'). That picks the exact
// null distribution of U when one sample has at most 8 values and no value occurs twice in the
// two samples together, and otherwise the normal approximation with the tie-corrected variance
// and the continuity correction (also past n1 n2 = 10^6, where the exact counts are not built
// here and scipy's own exact method runs out of memory). The statistic is U of x (pairs with x above y, ties counting
// one half). The effect size is the rank-biserial correlation r = 2 U / (n1 n2) - 1 in [-1, 1],
// positive when x tends to be larger.
TestResult mannWhitneyU(const std::vector<double>& x, const std::vector<double>& y,
                        Alternative alternative);

}  // namespace glissade::analysis
