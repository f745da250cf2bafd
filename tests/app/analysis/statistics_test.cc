// The user-study statistics, case by case against scipy 1.10 (scipy_reference.py, run with
// Debian's python3-scipy), against textbook values, and on their error paths.
#include "analysis/statistics.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace glissade::analysis {
namespace {

// Agreement asked of every statistic and p-value (absolute; for p < 1e-3 relative as well).
constexpr double kTolerance = 1e-6;

enum class Kind { kSummary, kFriedman, kSign, kWilcoxon, kMannWhitney };

// One comparison with scipy: a function, its input and a name for the failure message.
struct Case {
  std::string name;
  Kind kind = Kind::kSummary;
  Alternative alternative = Alternative::kTwoSided;
  std::vector<std::vector<double>> rows;  // summary: {values}; friedman: blocks; else {x, y}
};

// What scipy answered for one case.
struct Reference {
  bool error = false;          // scipy raised
  std::vector<double> values;  // statistic and p-value, or the summary's six numbers
  std::string method;          // what method='auto' chose: exact, asymptotic or either
};

// The outcome of one run of scipy_reference.py.
struct ScipyAnswers {
  std::string failure;                // why there are no answers; empty when scipy ran
  std::string version;                // scipy.__version__
  std::vector<Reference> references;  // one per case, in order
};

std::string kindName(Kind kind) {
  switch (kind) {
    case Kind::kSummary: return "summary";
    case Kind::kFriedman: return "friedman";
    case Kind::kSign: return "sign";
    case Kind::kWilcoxon: return "wilcoxon";
    case Kind::kMannWhitney: return "mannwhitneyu";
  }
  return "";
}

std::string alternativeName(Alternative alternative) {
  switch (alternative) {
    case Alternative::kTwoSided: return "two-sided";
    case Alternative::kLess: return "less";
    case Alternative::kGreater: return "greater";
  }
  return "";
}

std::string quoted(const std::string& s) { return "'" + s + "'"; }

// The first interpreter that can import scipy: Debian's (where apt-get puts python3-scipy), then
// whatever python3 the PATH finds; empty if none can.
std::string pythonWithScipy() {
  for (const std::string python : {"/usr/bin/python3", "python3"}) {
    const std::string probe = quoted(python) + " -c 'import scipy' >/dev/null 2>&1";
    if (std::system(probe.c_str()) == 0) return python;
  }
  return "";
}

std::string readFile(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

TestResult compute(const Case& c) {
  switch (c.kind) {
    case Kind::kFriedman: return friedman(c.rows);
    case Kind::kSign: return signTest(c.rows.at(0), c.rows.at(1), c.alternative);
    case Kind::kWilcoxon: return wilcoxonSignedRank(c.rows.at(0), c.rows.at(1), c.alternative);
    case Kind::kMannWhitney: return mannWhitneyU(c.rows.at(0), c.rows.at(1), c.alternative);
    case Kind::kSummary: break;
  }
  throw std::logic_error("compute: a summary is not a test");
}

// Writes the cases, runs scipy_reference.py on them and reads its answers back.
ScipyAnswers runScipy(const std::vector<Case>& cases) {
  ScipyAnswers answers;
  const std::string python = pythonWithScipy();
  if (python.empty()) {
    answers.failure =
        "no python3 that can import scipy (tried /usr/bin/python3 and python3 on the PATH): "
        "install it with apt-get install python3-scipy";
    return answers;
  }
  // files of this process and test, so that tests run side by side do not share them
  const ::testing::TestInfo* test = ::testing::UnitTest::GetInstance()->current_test_info();
  const std::string stem = "glissade_statistics_" + std::to_string(::getpid()) + "_" +
                           test->test_suite_name() + "_" + test->name();
  const std::filesystem::path dir = std::filesystem::temp_directory_path();
  const std::filesystem::path in = dir / (stem + ".in");
  const std::filesystem::path out = dir / (stem + ".out");
  const std::filesystem::path err = dir / (stem + ".err");
  {
    std::ofstream file(in);
    file.precision(17);  // every double reads back as itself
    for (std::size_t i = 0; i < cases.size(); ++i) {
      const Case& c = cases[i];
      // the method our function chose: scipy computes the same one, named, so that its
      // answer does not depend on the version's 'auto' rules
      std::string method = "-";
      if (c.kind != Kind::kSummary) {
        try {
          method = compute(c).method;
        } catch (const std::invalid_argument&) {
        }
      }
      file << i << ' ' << kindName(c.kind) << ' ' << alternativeName(c.alternative) << ' '
           << c.rows.size() << ' ' << method << '\n';
      for (const std::vector<double>& row : c.rows) {
        file << row.size();
        for (double v : row) file << ' ' << v;
        file << '\n';
      }
    }
  }
  const std::string command = quoted(python) + " " + quoted(GLISSADE_SCIPY_REFERENCE) + " " +
                              quoted(in.string()) + " " + quoted(out.string()) + " 2>" +
                              quoted(err.string());
  const int status = std::system(command.c_str());
  const std::string errors = readFile(err);
  const std::string text = readFile(out);
  std::filesystem::remove(in);
  std::filesystem::remove(out);
  std::filesystem::remove(err);
  if (status != 0) {
    answers.failure = command + " failed (status " + std::to_string(status) + "): " + errors +
                      " (is scipy installed? apt-get install python3-scipy)";
    return answers;
  }

  // "scipy VERSION", then "ID error NAME" or "ID VALUE... METHOD" per case
  std::istringstream lines(text);
  std::string line;
  std::getline(lines, line);
  if (line.rfind("scipy ", 0) != 0) {
    answers.failure = "scipy_reference.py wrote " + line + ", expected scipy VERSION";
    return answers;
  }
  answers.version = line.substr(6);
  answers.references.resize(cases.size());
  std::size_t answered = 0;
  while (std::getline(lines, line)) {
    std::istringstream fields(line);
    std::size_t id = 0;
    fields >> id;
    if (id >= cases.size()) {
      answers.failure = "scipy_reference.py answered an unknown case: " + line;
      return answers;
    }
    Reference& reference = answers.references[id];
    const std::size_t numbers = cases[id].kind == Kind::kSummary ? 6 : 2;
    std::string field;
    for (std::size_t k = 0; k < numbers && fields >> field; ++k) {
      if (field == "error") {
        reference.error = true;
        break;
      }
      reference.values.push_back(std::strtod(field.c_str(), nullptr));
    }
    if (!reference.error && reference.values.size() != numbers) {
      answers.failure = "scipy_reference.py wrote a short line: " + line;
      return answers;
    }
    fields >> reference.method;
    ++answered;
  }
  if (answered != cases.size()) {
    answers.failure = "scipy_reference.py answered " + std::to_string(answered) + " of " +
                      std::to_string(cases.size()) + " cases";
  }
  return answers;
}


void expectProbability(double actual, double expected, const std::string& what) {
  EXPECT_NEAR(actual, expected, kTolerance) << what;
  // tiny p-values agree in relative terms too
  if (expected < 1e-3) {
    EXPECT_NEAR(actual, expected, kTolerance * expected) << what;
  }
}

// Expects our answer to `c` to be scipy's; where we throw, scipy must raise or answer NaN.
void expectAgreement(const Case& c, const Reference& reference, const std::string& version) {
  const std::string what = c.name + " (scipy " + version + ")";
  const bool scipy_rejects =
      reference.error || std::any_of(reference.values.begin(), reference.values.end(),
                                     [](double v) { return std::isnan(v); });
  try {
    if (c.kind == Kind::kSummary) {
      const Summary s = summarize(c.rows.at(0));
      ASSERT_FALSE(scipy_rejects) << what << ": scipy rejects it, summarize did not";
      const double ours[] = {static_cast<double>(s.n), s.mean, s.sd, s.median, s.min, s.max};
      const char* names[] = {"n", "mean", "sd", "median", "min", "max"};
      for (int k = 0; k < 6; ++k) {
        EXPECT_NEAR(ours[k], reference.values[k], kTolerance) << what << ": " << names[k];
      }
      return;
    }
    const TestResult r = compute(c);
    ASSERT_FALSE(scipy_rejects) << what << ": scipy rejects it, we answered p = " << r.p_value;
    EXPECT_NEAR(r.statistic, reference.values[0], kTolerance) << what << ": statistic";
    expectProbability(r.p_value, reference.values[1], what + ": p-value");
    // the method 'auto' chose: our rules are scipy 1.10's (Debian 12), which later versions
    // change (1.15, Debian 13, takes the exact distribution further): compared on 1.10 only,
    // the p-values above on every version
    if (reference.method != "either" && version.rfind("1.10.", 0) == 0) {
      EXPECT_EQ(r.method, reference.method) << what;
    }
  } catch (const std::invalid_argument& e) {
    EXPECT_TRUE(scipy_rejects) << what << ": we threw (" << e.what() << "), scipy answered";
  }
}

// Runs every case past scipy and expects agreement on each.
void expectScipyAgrees(const std::vector<Case>& cases) {
  const ScipyAnswers answers = runScipy(cases);
  ASSERT_TRUE(answers.failure.empty()) << answers.failure;
  for (std::size_t i = 0; i < cases.size(); ++i) {
    expectAgreement(cases[i], answers.references[i], answers.version);
  }
  ::testing::Test::RecordProperty("cases", static_cast<int>(cases.size()));
}

// Seeded samples: normal, and Likert ratings 1..levels as user studies collect them.
std::vector<double> normalSample(std::mt19937& rng, int n, double mean, double sd) {
  std::normal_distribution<double> normal(mean, sd);
  std::vector<double> v(n);
  for (double& x : v) x = normal(rng);
  return v;
}

std::vector<double> likertSample(std::mt19937& rng, int n, int levels) {
  std::uniform_int_distribution<int> rating(1, levels);
  std::vector<double> v(n);
  for (double& x : v) x = rating(rng);
  return v;
}

std::vector<double> plus(const std::vector<double>& a, const std::vector<double>& b) {
  std::vector<double> sum(a.size());
  for (std::size_t i = 0; i < a.size(); ++i) sum[i] = a[i] + b[i];
  return sum;
}

constexpr Alternative kAlternatives[] = {Alternative::kTwoSided, Alternative::kLess,
                                         Alternative::kGreater};

// A paired data set: x and y with a name.
struct Pairs {
  std::string name;
  std::vector<double> x, y;
};

// Hollander & Wolfe (1973), Nonparametric Statistical Methods, p. 29f (the example of R's
// wilcox.test): Hamilton depression scale factor of 9 patients at the first (x) and second (y)
// visit after the start of a therapy.
const Pairs kHamilton{"Hollander-Wolfe Hamilton depression",
                      {1.83, 0.50, 1.62, 2.48, 1.68, 1.88, 1.55, 3.06, 1.30},
                      {0.878, 0.647, 0.598, 2.05, 1.06, 1.29, 1.06, 3.14, 1.29}};

// Darwin's Zea mays, as in Fisher (1935), The Design of Experiments, section 17: height of the
// cross- minus the self-fertilised plant of 15 pairs [1/8 inch].
const Pairs kDarwin{"Darwin Zea mays (Fisher 1935)",
                    {49, -67, 8, 16, 6, 23, 28, 41, 14, 29, 56, 24, 75, 60, -48},
                    std::vector<double>(15, 0.0)};

// The paired data sets both paired tests are run on.
std::vector<Pairs> pairedDataSets() {
  std::vector<Pairs> sets = {kHamilton, kDarwin};
  // continuous differences (no ties), across the exact/asymptotic border at 50 pairs
  for (int n : {1, 2, 3, 5, 9, 10, 16, 20, 25, 26, 30, 40, 49, 50, 51, 60, 80, 120}) {
    std::mt19937 rng(100 + n);
    const std::vector<double> y = normalSample(rng, n, 10.0, 2.0);
    sets.push_back({"continuous n=" + std::to_string(n), plus(y, normalSample(rng, n, 0.3, 1.0)), y});
  }
  // Likert ratings of two conditions: ties and zero differences
  for (int n : {5, 8, 12, 20, 30, 50, 51, 75}) {
    std::mt19937 rng(200 + n);
    const std::vector<double> x = likertSample(rng, n, 7);
    std::uniform_int_distribution<int> change(-2, 1);
    std::vector<double> y(n);
    for (int i = 0; i < n; ++i) y[i] = std::clamp(x[i] + change(rng), 1.0, 7.0);
    sets.push_back({"Likert n=" + std::to_string(n), x, y});
  }
  // whole-number differences without zeros: ties that scipy 1.10 still counts exactly
  for (int n : {4, 7, 12, 20, 33, 50, 64}) {
    std::mt19937 rng(300 + n);
    std::uniform_int_distribution<int> base(0, 20);
    std::uniform_int_distribution<int> step(-4, 5);
    std::vector<double> x(n), y(n);
    for (int i = 0; i < n; ++i) {
      int d = 0;
      while (d == 0) d = step(rng);
      y[i] = base(rng);
      x[i] = y[i] + d;
    }
    sets.push_back({"integer differences n=" + std::to_string(n), x, y});
  }
  // continuous, with every fifth pair equal: zeros force the approximation
  for (int n : {6, 15, 40, 55}) {
    std::mt19937 rng(400 + n);
    std::vector<double> y = normalSample(rng, n, 5.0, 1.0);
    std::vector<double> x = plus(y, normalSample(rng, n, -0.4, 1.0));
    for (int i = 0; i < n; i += 5) x[i] = y[i];
    sets.push_back({"continuous with zeros n=" + std::to_string(n), x, y});
  }
  // differences of equal magnitude: one tie group
  for (int n : {12, 60}) {
    std::vector<double> x(n, 3.0), y(n);
    for (int i = 0; i < n; ++i) y[i] = i % 3 == 0 ? 4.0 : 2.0;
    sets.push_back({"one tie group n=" + std::to_string(n), x, y});
  }
  // a single non-zero difference among zeros
  {
    std::vector<double> x(10, 1.0), y(10, 1.0);
    x[4] = 2.5;
    sets.push_back({"one non-zero of 10", x, y});
  }
  // strong effects: tiny p-values, exact and asymptotic
  {
    std::mt19937 rng(500);
    const std::vector<double> y40 = normalSample(rng, 40, 0.0, 1.0);
    std::vector<double> x40 = y40;
    for (double& v : x40) v += 5.0;
    sets.push_back({"all 40 positive", x40, y40});
    const std::vector<double> y45 = normalSample(rng, 45, 0.0, 1.0);
    sets.push_back({"strong shift n=45", plus(y45, normalSample(rng, 45, 1.5, 1.0)), y45});
    const std::vector<double> y200 = normalSample(rng, 200, 0.0, 1.0);
    sets.push_back({"strong shift n=200", plus(y200, normalSample(rng, 200, 1.0, 1.0)), y200});
    const std::vector<double> y300 = normalSample(rng, 300, 0.0, 1.0);
    sets.push_back({"strong shift n=300", plus(y300, normalSample(rng, 300, -1.2, 1.0)), y300});
  }
  return sets;
}

std::vector<Case> pairedCases(Kind kind) {
  std::vector<Case> cases;
  for (const Pairs& p : pairedDataSets()) {
    for (Alternative a : kAlternatives) {
      cases.push_back({kindName(kind) + "/" + p.name + "/" + alternativeName(a), kind, a, {p.x, p.y}});
    }
  }
  return cases;
}

TEST(SignTest, AgreesWithScipyBinomtest) { expectScipyAgrees(pairedCases(Kind::kSign)); }

TEST(WilcoxonSignedRank, AgreesWithScipy) { expectScipyAgrees(pairedCases(Kind::kWilcoxon)); }

TEST(MannWhitneyU, AgreesWithScipy) {
  std::vector<Pairs> sets;
  // Hollander & Wolfe (1973), p. 69f (R's wilcox.test example): permeability constants of the
  // human chorioamnion at term (x) and at 12 to 26 weeks of gestation (y)
  sets.push_back({"Hollander-Wolfe permeability",
                  {0.80, 0.83, 1.89, 1.04, 1.45, 1.38, 1.91, 1.64, 0.73, 1.46},
                  {1.15, 0.88, 0.90, 0.74, 1.21}});
  // Shier (2004), Statistics: 2.3 The Mann-Whitney U Test: age at diagnosis, men and women
  sets.push_back({"Shier diagnosis age", {19, 22, 16, 29, 24}, {20, 11, 17, 12}});
  // continuous samples, on both sides of the exact rule (one sample of at most 8 values)
  const std::pair<int, int> sizes[] = {{1, 1}, {1, 6},  {2, 3},   {3, 4},   {5, 5},
                                       {4, 9}, {8, 8},  {8, 9},   {9, 8},   {9, 9},
                                       {7, 30}, {30, 3}, {12, 15}, {25, 30}, {60, 50}, {8, 200}};
  for (const auto& [n1, n2] : sizes) {
    std::mt19937 rng(1000 + 31 * n1 + n2);
    sets.push_back({"continuous " + std::to_string(n1) + "x" + std::to_string(n2),
                    normalSample(rng, n1, 0.5, 1.0), normalSample(rng, n2, 0.0, 1.5)});
  }
  // Likert ratings of two groups: many ties
  const std::pair<int, int> likert_sizes[] = {{3, 4}, {6, 8}, {8, 8}, {10, 12}, {30, 30}};
  for (const auto& [n1, n2] : likert_sizes) {
    std::mt19937 rng(2000 + 31 * n1 + n2);
    sets.push_back({"Likert " + std::to_string(n1) + "x" + std::to_string(n2),
                    likertSample(rng, n1, 5), likertSample(rng, n2, 7)});
  }
  // one value tied across the samples in otherwise continuous data: no longer exact
  {
    std::mt19937 rng(3000);
    std::vector<double> x = normalSample(rng, 5, 0.0, 1.0);
    std::vector<double> y = normalSample(rng, 6, 0.0, 1.0);
    y[2] = x[3];
    sets.push_back({"one tie 5x6", x, y});
  }
  // every value the same: no spread at all
  sets.push_back({"all tied", {3, 3}, {3, 3, 3}});
  // strong effects: tiny p-values, exact and asymptotic
  {
    std::mt19937 rng(4000);
    std::vector<double> x = normalSample(rng, 8, 10.0, 1.0);
    sets.push_back({"separated 8x40", x, normalSample(rng, 40, 0.0, 1.0)});
    sets.push_back({"strong shift 30x30", normalSample(rng, 30, 0.0, 1.0),
                    normalSample(rng, 30, 2.5, 1.0)});
  }
  std::vector<Case> cases;
  for (const Pairs& p : sets) {
    for (Alternative a : kAlternatives) {
      cases.push_back({"mannwhitneyu/" + p.name + "/" + alternativeName(a), Kind::kMannWhitney, a,
                       {p.x, p.y}});
    }
  }
  expectScipyAgrees(cases);
}

// Hollander & Wolfe (1973), p. 140ff (R's friedman.test example): time [s] to round first base
// of 22 players, by the round-out, narrow-angle and wide-angle methods.
const std::vector<std::vector<double>> kRoundingTimes = {
    {5.40, 5.50, 5.55}, {5.85, 5.70, 5.75}, {5.20, 5.60, 5.50}, {5.55, 5.50, 5.40},
    {5.90, 5.85, 5.70}, {5.45, 5.55, 5.60}, {5.40, 5.40, 5.35}, {5.45, 5.50, 5.35},
    {5.25, 5.15, 5.00}, {5.85, 5.80, 5.70}, {5.25, 5.20, 5.10}, {5.65, 5.55, 5.45},
    {5.60, 5.35, 5.45}, {5.05, 5.00, 4.95}, {5.50, 5.50, 5.40}, {5.45, 5.55, 5.50},
    {5.55, 5.55, 5.35}, {5.45, 5.50, 5.55}, {5.50, 5.45, 5.25}, {5.65, 5.60, 5.40},
    {5.70, 5.65, 5.55}, {6.30, 6.30, 6.25}};

TEST(Friedman, AgreesWithScipy) {
  std::vector<Case> cases;
  cases.push_back({"friedman/Hollander-Wolfe rounding first base", Kind::kFriedman,
                   Alternative::kTwoSided, kRoundingTimes});
  const auto add = [&](const std::string& name, std::vector<std::vector<double>> data) {
    cases.push_back({"friedman/" + name, Kind::kFriedman, Alternative::kTwoSided, std::move(data)});
  };
  for (int k : {3, 4, 5}) {
    for (int n : {1, 2, 5, 12, 30}) {
      const std::string size = " n=" + std::to_string(n) + " k=" + std::to_string(k);
      // task times [s], the later conditions a little slower
      std::mt19937 rng(5000 + 10 * n + k);
      std::vector<std::vector<double>> times(n), ratings(n);
      for (int b = 0; b < n; ++b) {
        const double participant = normalSample(rng, 1, 30.0, 8.0)[0];
        times[b] = normalSample(rng, k, 0.0, 3.0);
        for (int c = 0; c < k; ++c) times[b][c] += participant + 0.8 * c;
        ratings[b] = likertSample(rng, k, 5);
      }
      add("continuous" + size, times);
      add("Likert" + size, ratings);
    }
  }
  // one participant who rated every condition alike, among others who did not
  add("one all-tied block", {{3, 3, 3, 3}, {1, 2, 4, 3}, {2, 2, 5, 1}, {4, 1, 3, 2}});
  // everyone ranks the conditions alike: Kendall's W = 1 and a tiny p-value
  {
    std::mt19937 rng(6000);
    std::vector<std::vector<double>> data(30);
    for (auto& block : data) {
      block = normalSample(rng, 4, 0.0, 0.1);
      for (int c = 0; c < 4; ++c) block[c] += c;
    }
    add("concordant n=30 k=4", data);
  }
  expectScipyAgrees(cases);
}

TEST(Summarize, AgreesWithNumpy) {
  std::vector<Case> cases;
  const auto add = [&](const std::string& name, std::vector<double> values) {
    cases.push_back({"summary/" + name, Kind::kSummary, Alternative::kTwoSided, {std::move(values)}});
  };
  add("two values", {1.0, 4.0});
  add("odd count", {5.0, -1.0, 2.5, 8.0, 2.5});
  add("Likert ratings", {4, 5, 5, 3, 6, 7, 5, 4, 2, 5});
  add("Hamilton first visit", kHamilton.x);
  for (int n : {3, 20, 101}) {
    std::mt19937 rng(7000 + n);
    add("normal n=" + std::to_string(n), normalSample(rng, n, 12.0, 4.0));
  }
  std::mt19937 rng(7500);
  add("large offset", normalSample(rng, 50, 1e6, 0.01));
  expectScipyAgrees(cases);
}

// Where our functions throw, scipy raises or answers NaN as well.
TEST(Statistics, RejectsWhatScipyRejects) {
  expectScipyAgrees({
      {"wilcoxon/all zeros n=60", Kind::kWilcoxon, Alternative::kLess,
       {std::vector<double>(60, 2.0), std::vector<double>(60, 2.0)}},
      {"sign/all zeros", Kind::kSign, Alternative::kGreater, {{1, 2, 3}, {1, 2, 3}}},
      {"friedman/two conditions", Kind::kFriedman, Alternative::kTwoSided, {{1, 2}, {2, 1}, {1, 2}}},
      {"friedman/all blocks tied", Kind::kFriedman, Alternative::kTwoSided, {{1, 1, 1}, {4, 4, 4}}},
      {"summary/one value", Kind::kSummary, Alternative::kTwoSided, {{3.5}}},
  });
  // all differences zero under 50 pairs: scipy 1.10 raises, 1.15 answers p = 1 (and NaN above
  // 50 pairs); there is nothing to test, and we say so
  EXPECT_THROW(wilcoxonSignedRank({1, 2, 3, 4, 5}, {1, 2, 3, 4, 5}, Alternative::kTwoSided),
               std::invalid_argument);
}

// A tied W+ (a half-integer) rounded the conservative way for each tail: the exact p-values of
// a 4-pair sample with |d| = 1, 2, 2, 3 counted by hand over the 16 sign patterns.
TEST(WilcoxonSignedRank, RoundsATiedStatisticConservatively) {
  // d = +1, -2, +2, -3: ranks 1, 2.5, 2.5, 4, so W+ = 3.5. The subsets of {1, 2, 3, 4} (the
  // integer distribution) by sum: 0:1 1:1 2:1 3:2 4:2 5:2 6:2 7:2 8:1 9:1 10:1.
  const std::vector<double> x = {1, 0, 2, 0}, y = {0, 2, 0, 3};
  const TestResult less = wilcoxonSignedRank(x, y, Alternative::kLess);
  const TestResult greater = wilcoxonSignedRank(x, y, Alternative::kGreater);
  EXPECT_EQ(less.method, "exact");
  EXPECT_EQ(less.statistic, 3.5);
  EXPECT_DOUBLE_EQ(less.p_value, 7.0 / 16.0);      // P(W+ <= 4): rounded up
  EXPECT_DOUBLE_EQ(greater.p_value, 13.0 / 16.0);  // P(W+ >= 3): rounded down
  EXPECT_DOUBLE_EQ(wilcoxonSignedRank(x, y, Alternative::kTwoSided).p_value, 14.0 / 16.0);
}

// Textbook values, independent of scipy.

TEST(WilcoxonSignedRank, MatchesHollanderWolfeHamiltonExample) {
  // Hollander & Wolfe (1973), p. 29f, as printed by R's wilcox.test: V = 40, p-value = 0.01953;
  // exactly 10 of the 2^9 sign patterns have W+ >= 40
  const TestResult r = wilcoxonSignedRank(kHamilton.x, kHamilton.y, Alternative::kGreater);
  EXPECT_EQ(r.statistic, 40.0);
  EXPECT_NEAR(r.p_value, 10.0 / 512.0, 1e-15);
  EXPECT_NEAR(r.p_value, 0.01953, 5e-6);
  EXPECT_EQ(r.method, "exact");
  EXPECT_EQ(r.n, 9);
  EXPECT_NEAR(r.effect_size, (40.0 - 5.0) / 45.0, 1e-15);
}

TEST(SignTest, MatchesBinomialTableForHamiltonExample) {
  // 7 of the 9 differences are positive: P(X >= 7) for X ~ B(9, 1/2) = (36 + 9 + 1) / 512
  const TestResult r = signTest(kHamilton.x, kHamilton.y, Alternative::kGreater);
  EXPECT_EQ(r.statistic, 7.0);
  EXPECT_NEAR(r.p_value, 46.0 / 512.0, 1e-15);
  EXPECT_NEAR(r.effect_size, 7.0 / 9.0 - 0.5, 1e-15);
  EXPECT_EQ(r.n, 9);
}

TEST(MannWhitneyU, MatchesHollanderWolfePermeabilityExample) {
  // Hollander & Wolfe (1973), p. 69f, as printed by R's wilcox.test: W = 35, p-value = 0.1272
  // (382 of the C(15, 5) = 3003 arrangements have U >= 35)
  const TestResult r = mannWhitneyU({0.80, 0.83, 1.89, 1.04, 1.45, 1.38, 1.91, 1.64, 0.73, 1.46},
                                    {1.15, 0.88, 0.90, 0.74, 1.21}, Alternative::kGreater);
  EXPECT_EQ(r.statistic, 35.0);
  EXPECT_NEAR(r.p_value, 0.1272, 5e-5);
  EXPECT_NEAR(r.p_value, 382.0 / 3003.0, 1e-15);
  EXPECT_EQ(r.method, "exact");
  EXPECT_NEAR(r.effect_size, 2.0 * 35.0 / 50.0 - 1.0, 1e-15);
}

TEST(MannWhitneyU, MatchesShierExample) {
  // Shier (2004): U_M = 17, U_F = 3, two-sided p = 0.11 (exactly 2 * 7 / C(9, 4))
  const TestResult r = mannWhitneyU({19, 22, 16, 29, 24}, {20, 11, 17, 12}, Alternative::kTwoSided);
  EXPECT_EQ(r.statistic, 17.0);
  EXPECT_NEAR(r.p_value, 14.0 / 126.0, 1e-15);
}

TEST(Friedman, MatchesHollanderWolfeRoundingFirstBase) {
  // Hollander & Wolfe (1973), p. 140ff, as printed by R's friedman.test: Friedman chi-squared =
  // 11.143, df = 2, p-value = 0.003805 (the statistic is 78 / 7)
  const TestResult r = friedman(kRoundingTimes);
  EXPECT_NEAR(r.statistic, 78.0 / 7.0, 1e-9);
  EXPECT_NEAR(r.p_value, 0.003805, 5e-7);
  EXPECT_EQ(r.n, 22);
  EXPECT_NEAR(r.effect_size, 78.0 / 7.0 / 44.0, 1e-9);
}

TEST(Friedman, ConcordantRankingsGiveKendallsWOfOne) {
  // every block ranks the 3 conditions alike: chi2 = n (k - 1) = 12, and the chi-square
  // distribution with 2 degrees of freedom has the upper tail exp(-chi2 / 2)
  const TestResult r = friedman({{1, 2, 3}, {10, 20, 30}, {0.1, 0.2, 0.3}, {5, 6, 7}, {-3, -2, -1},
                                 {1, 1.5, 9}});
  EXPECT_NEAR(r.statistic, 12.0, 1e-12);
  EXPECT_NEAR(r.p_value, std::exp(-6.0), 1e-15);
  EXPECT_NEAR(r.effect_size, 1.0, 1e-12);
  EXPECT_EQ(r.effect_name, "Kendall's W");
  EXPECT_EQ(r.method, "asymptotic");
}

TEST(Statistics, EffectSizesOfCompleteSeparation) {
  // x above y in every pair and every comparison: all three effect sizes at their maximum
  const std::vector<double> x = {5, 6, 7, 8}, y = {1, 2, 3, 4.5};
  EXPECT_EQ(wilcoxonSignedRank(x, y, Alternative::kTwoSided).effect_size, 1.0);
  EXPECT_EQ(signTest(x, y, Alternative::kTwoSided).effect_size, 0.5);
  const TestResult u = mannWhitneyU(x, y, Alternative::kTwoSided);
  EXPECT_EQ(u.statistic, 16.0);
  EXPECT_EQ(u.effect_size, 1.0);
  EXPECT_EQ(mannWhitneyU(y, x, Alternative::kTwoSided).effect_size, -1.0);
}

// Error paths: bad input is rejected with a message that names it.

std::string messageOf(const std::function<void()>& call) {
  try {
    call();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "(nothing thrown)";
}

TEST(Statistics, RejectsUnequalPairs) {
  const std::vector<double> three = {1, 2, 3}, two = {1, 2};
  EXPECT_NE(messageOf([&] { signTest(three, two, Alternative::kTwoSided); })
                .find("signTest: x has 3 values and y has 2"),
            std::string::npos);
  EXPECT_NE(messageOf([&] { wilcoxonSignedRank(two, three, Alternative::kLess); })
                .find("wilcoxonSignedRank: x has 2 values and y has 3"),
            std::string::npos);
  EXPECT_THROW(wilcoxonSignedRank({}, {}, Alternative::kTwoSided), std::invalid_argument);
}

TEST(Statistics, RejectsNanAndInfinity) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_NE(messageOf([&] { wilcoxonSignedRank({1, nan, 3}, {1, 2, 3}, Alternative::kTwoSided); })
                .find("x[1] is nan"),
            std::string::npos);
  EXPECT_NE(messageOf([&] { signTest({1, 2, 3}, {1, 2, inf}, Alternative::kTwoSided); })
                .find("y[2] is inf"),
            std::string::npos);
  EXPECT_NE(messageOf([&] { mannWhitneyU({1, 2}, {nan}, Alternative::kGreater); }).find("y[0] is nan"),
            std::string::npos);
  EXPECT_NE(messageOf([&] { friedman({{1, 2, 3}, {1, nan, 3}}); }).find("data[1][1] is nan"),
            std::string::npos);
  EXPECT_NE(messageOf([&] { summarize({1, 2, nan}); }).find("values[2] is nan"), std::string::npos);
}

TEST(Statistics, RejectsTooFewValues) {
  EXPECT_NE(messageOf([] { summarize({4.0}); }).find("expected at least 2"), std::string::npos);
  EXPECT_THROW(summarize({}), std::invalid_argument);
  EXPECT_THROW(mannWhitneyU({}, {1, 2}, Alternative::kTwoSided), std::invalid_argument);
  EXPECT_THROW(mannWhitneyU({1, 2}, {}, Alternative::kTwoSided), std::invalid_argument);
  EXPECT_THROW(friedman({}), std::invalid_argument);
  EXPECT_NE(messageOf([] { friedman({{1, 2}, {2, 1}}); }).find("expected at least 3"),
            std::string::npos);
  EXPECT_NE(messageOf([] { friedman({{1, 2, 3}, {2, 1}}); }).find("data[1] has 2 conditions"),
            std::string::npos);
}

TEST(Statistics, RejectsDataWithNothingToTest) {
  EXPECT_THROW(signTest({1, 2}, {1, 2}, Alternative::kTwoSided), std::invalid_argument);
  EXPECT_NE(messageOf([] { wilcoxonSignedRank({1, 2}, {1, 2}, Alternative::kTwoSided); })
                .find("differences x - y are zero"),
            std::string::npos);
  EXPECT_THROW(friedman({{2, 2, 2}, {1, 1, 1}}), std::invalid_argument);
}

}  // namespace
}  // namespace glissade::analysis
