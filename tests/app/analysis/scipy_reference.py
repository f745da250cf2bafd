#!/usr/bin/env python3
"""scipy's answers for the cases statistics_test.cc writes: python3 scipy_reference.py IN OUT.

IN holds cases, each a header line `ID TEST ALTERNATIVE ROWS METHOD` and then ROWS lines
`COUNT V1 ... VCOUNT`. TEST is one of
  summary       row 0: the values (numpy: mean, std with ddof=1, median, min, max)
  friedman      row b: block b, one value per condition (scipy.stats.friedmanchisquare)
  sign          rows x, y (scipy.stats.binomtest on the positive and non-zero x - y)
  wilcoxon      rows x, y (scipy.stats.wilcoxon, zero_method='wilcox', correction=False)
  mannwhitneyu  rows x, y (scipy.stats.mannwhitneyu, use_continuity=True)
and ALTERNATIVE is two-sided, less or greater. METHOD (exact or asymptotic) is the method the
statistic and p-value are computed with, named to scipy, so that they do not depend on the
version's 'auto' rules; `-` means method='auto'.

OUT gets the line `scipy VERSION`, then one line per case:
  ID n mean sd median min max                   for summary
  ID statistic p-value auto-method              for the tests
  ID error EXCEPTION                            when scipy raises
where method is the one 'auto' chose (exact or asymptotic), found by rerunning the test with
each method named, or `either` where both give the same p-value. Floats are written with
repr(), which reads back to the same double.
"""

import sys
import warnings

try:
    import numpy as np
    import scipy
    from scipy import stats
except ImportError as error:
    sys.exit(f"scipy_reference.py: {error}: install it with apt-get install python3-scipy")


def read_cases(path):
    """The cases of IN as (id, test, alternative, rows)."""
    with open(path) as f:
        lines = [line.split() for line in f if line.strip()]
    cases = []
    i = 0
    while i < len(lines):
        case_id, test, alternative, row_count, method = lines[i]
        rows = []
        for line in lines[i + 1:i + 1 + int(row_count)]:
            count = int(line[0])
            if len(line) != count + 1:
                raise ValueError(f"case {case_id}: a row says {count} values and has {len(line) - 1}")
            rows.append([float(v) for v in line[1:]])
        cases.append((case_id, test, alternative, rows, None if method == "-" else method))
        i += 1 + int(row_count)
    return cases


def method_by_rerun(auto_p, exact_p, asymptotic_p):
    """Which method 'auto' used, from the p-values each method names."""
    if auto_p == exact_p and auto_p != asymptotic_p:
        return "exact"
    if auto_p == asymptotic_p and auto_p != exact_p:
        return "asymptotic"
    return "either"


def wilcoxon(x, y, alternative, named):
    def run(method):
        with warnings.catch_warnings(record=True) as caught:
            warnings.simplefilter("always")
            result = stats.wilcoxon(x, y, zero_method="wilcox", correction=False,
                                    alternative=alternative, method=method)
        switched = any("Switching to normal approximation" in str(w.message) for w in caught)
        return result, switched

    auto, switched = run("auto")
    if switched:
        # zeros: scipy 1.10 gives up the exact distribution it picked first
        method = "asymptotic"
    else:
        method = method_by_rerun(auto.pvalue, run("exact")[0].pvalue, run("approx")[0].pvalue)
    chosen = auto if named is None else run({"exact": "exact", "asymptotic": "approx"}[named])[0]
    values = [chosen.statistic, chosen.pvalue]
    if named == "exact" and old_exact_rounding():
        values[1] = conservative_exact_p(x, y, alternative)
    return values, method


def old_exact_rounding():
    """Whether this scipy rounds a tied W+ down for every tail (before 1.13, gh-19872)."""
    major, minor = (int(part) for part in scipy.__version__.split(".")[:2])
    return (major, minor) < (1, 13)


def conservative_exact_p(x, y, alternative):
    """The exact p-value with a tied (half-integer) W+ rounded up for P(W+ <= w) and down for
    P(W+ >= w), as scipy 1.13 and later compute it, from the null distribution of W+ counted
    here: the number of subsets of 1..n with each sum."""
    d = np.asarray(x, dtype=float) - np.asarray(y, dtype=float)
    d = d[d != 0]
    n = len(d)
    ranks = stats.rankdata(np.abs(d))
    r_plus = float(np.sum(ranks[d > 0]))
    counts = [1]
    for k in range(1, n + 1):
        grown = counts + [0] * k
        for s in range(len(counts)):
            grown[s + k] += counts[s]
        counts = grown
    total = float(2 ** n)
    lo, hi = int(np.floor(r_plus)), int(np.ceil(r_plus))
    cdf = sum(counts[:hi + 1]) / total
    sf = sum(counts[lo:]) / total
    if alternative == "less":
        return cdf
    if alternative == "greater":
        return sf
    return min(1.0, 2 * min(cdf, sf))


def mannwhitneyu(x, y, alternative, named):
    def run(method):
        return stats.mannwhitneyu(x, y, use_continuity=True, alternative=alternative,
                                  method=method)

    auto = run("auto")
    method = method_by_rerun(auto.pvalue, run("exact").pvalue, run("asymptotic").pvalue)
    chosen = auto if named is None else run(named)
    return [chosen.statistic, chosen.pvalue], method


def sign(x, y, alternative):
    d = np.asarray(x) - np.asarray(y)
    result = stats.binomtest(int(np.sum(d > 0)), int(np.sum(d != 0)), 0.5, alternative)
    return [result.k, result.pvalue], "exact"


def friedman(rows, alternative):
    columns = np.asarray(rows, dtype=float).T
    result = stats.friedmanchisquare(*columns)
    return [result.statistic, result.pvalue], "asymptotic"


def summary(values):
    v = np.asarray(values, dtype=float)
    return [len(v), np.mean(v), np.std(v, ddof=1), np.median(v), np.min(v), np.max(v)]


def answer(test, alternative, rows, named):
    """The output fields for one case, after the id."""
    if test == "summary":
        return [repr(float(v)) for v in summary(rows[0])]
    if test == "friedman":
        values, method = friedman(rows, alternative)
    elif test == "sign":
        values, method = sign(rows[0], rows[1], alternative)
    elif test == "wilcoxon":
        values, method = wilcoxon(rows[0], rows[1], alternative, named)
    elif test == "mannwhitneyu":
        values, method = mannwhitneyu(rows[0], rows[1], alternative, named)
    else:
        raise SystemExit(f"scipy_reference.py: unknown test {test!r}")
    return [repr(float(v)) for v in values] + [method]


def main():
    if len(sys.argv) != 3:
        sys.exit("usage: scipy_reference.py IN OUT")
    out = [f"scipy {scipy.__version__}"]
    for case_id, test, alternative, rows, named in read_cases(sys.argv[1]):
        try:
            fields = answer(test, alternative, rows, named)
        except (ValueError, ZeroDivisionError, FloatingPointError) as error:
            fields = ["error", type(error).__name__]
        out.append(" ".join([case_id] + fields))
    with open(sys.argv[2], "w") as f:
        f.write("\n".join(out) + "\n")


if __name__ == "__main__":
    warnings.simplefilter("ignore")
    np.seterr(all="ignore")
    main()
