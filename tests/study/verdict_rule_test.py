"""The study's verdict rule (tools/study_stats.py) on synthetic studies with a known
truth (issue #37, "Tests it must pass"): a rising, a falling, a flat, a noisy and a
heteroscedastic series, each drawn over many synthetic seeds; every verdict that
contradicts the truth is a false decision, and each rate must stay below 5%. A decision
that the truth allows is counted too, so that the rule is seen to decide at all.

    python3 tests/study/verdict_rule_test.py [REPLICATIONS]   (any python3: math only)
"""
import os
import random
import sys

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "..", "tools"))
import study_stats as st  # noqa: E402

# The scale series' shape: five cases on ln(width) from 3 to 54 mm, a spread falling from
# 10.9 MPa at 3 mm to 0.57 MPa at 54 mm as the Table-1 study measured it, about 40 MPa.
X = [1.0986, 1.7918, 2.4849, 3.2189, 3.9890]
SD = [10.9, 5.0, 2.4, 1.2, 0.57]
MEAN = 40.0


def series(rng, slope, sd, seeds, outlier_case=None):
    cases = []
    for i, (x, s) in enumerate(zip(X, sd)):
        scale = 8.0 if i == outlier_case else 1.0
        cases.append((x, [MEAN + slope * (x - X[0]) + rng.gauss(0, s * scale) for _ in range(seeds)]))
    return cases


def rates(rng, reps, slope, sd, seeds, claim, false_verdict, good_verdict, outlier_case=None):
    false = good = 0
    for _ in range(reps):
        d = st.decide(st.weighted_trend(series(rng, slope, sd, seeds, outlier_case)), claim)
        false += d["verdict"] == false_verdict
        good += d["verdict"] == good_verdict
    return false / reps, good / reps


def main():
    reps = int(sys.argv[1]) if len(sys.argv) > 1 else 2000
    rng = random.Random(37)
    span = X[-1] - X[0]
    big = 0.20 * MEAN / span  # a change of 20% of the mean over the range: four times the margin
    scenarios = [
        # name, slope, sd per case, seeds, claim, false verdict, verdict the truth allows
        ("rising, claim rises", big, SD, 5, "rises", "refuted", "confirmed"),
        ("rising, claim constant", big, SD, 5, "constant", "confirmed", "refuted"),
        ("falling, claim rises", -big, SD, 5, "rises", "confirmed", "refuted"),
        ("falling, claim falls", -big, SD, 5, "falls", "refuted", "confirmed"),
        ("flat, claim rises", 0.0, SD, 10, "rises", "confirmed", "refuted"),
        ("flat, claim constant", 0.0, SD, 10, "constant", "refuted", "confirmed"),
        ("flat, claim constant, 3 seeds", 0.0, SD, 3, "constant", "refuted", "confirmed"),
        ("noisy flat, claim rises", 0.0, [4 * s for s in SD], 3, "rises", "confirmed", "refuted"),
        ("noisy flat, claim constant", 0.0, [4 * s for s in SD], 3, "constant", "refuted", "confirmed"),
        ("heteroscedastic flat (one case 8x), claim constant", 0.0, SD, 5, "constant", "refuted", "confirmed", 2),
        ("heteroscedastic rising (one case 8x), claim rises", big, SD, 5, "rises", "refuted", "confirmed", 2),
        ("equal spreads, flat, claim rises", 0.0, [2.0] * 5, 5, "rises", "confirmed", "refuted"),
        ("flat, a third of the spread, claim constant", 0.0, [s / 3 for s in SD], 10, "constant", "refuted",
         "confirmed"),
    ]
    failures = 0
    print("%-52s %8s %8s" % ("scenario (%d replications each)" % reps, "false", "decided"))
    for sc in scenarios:
        name, slope, sd, seeds, claim, false_v, good_v = sc[:7]
        outlier = sc[7] if len(sc) > 7 else None
        false, good = rates(rng, reps, slope, sd, seeds, claim, false_v, good_v, outlier)
        ok = false < 0.05
        failures += not ok
        print("%-52s %7.1f%% %7.1f%%%s" % (name, 100 * false, 100 * good, "" if ok else "   <- above 5%"))
    # The rule decides where the data allow it: a change of four margins at 5 seeds is
    # confirmed most of the time, and a flat series whose change over the range has a
    # standard error near a third of the margin is shown equivalent most of the time (at
    # the Table-1 spread itself the 5% margin needs far more seeds; the report says how many).
    _, power = rates(rng, reps, big, SD, 5, "rises", "refuted", "confirmed")
    _, equivalence = rates(rng, reps, 0.0, [s / 3 for s in SD], 10, "constant", "refuted", "confirmed")
    print("power: rising confirmed %.0f%%; flat shown constant %.0f%%" % (100 * power, 100 * equivalence))
    if power < 0.8 or equivalence < 0.5:
        print("FAIL: the rule decides too little")
        failures += 1
    # Holm: with six claims whose p are 0.001, 0.01, 0.02, 0.03, 0.04, 0.2, steps
    # 0.05/6 = 0.0083 (kept), 0.05/5 = 0.01 (kept), 0.05/4 = 0.0125 (0.02 fails: it and
    # all after it are not resolved).
    ds = [{"verdict": "confirmed", "p": p} for p in (0.02, 0.001, 0.2, 0.01, 0.04, 0.03)]
    kept = st.holm(ds)
    expect = ["not resolved", "confirmed", "not resolved", "confirmed", "not resolved", "not resolved"]
    if kept != expect:
        print("FAIL: holm gave %s, expected %s" % (kept, expect))
        failures += 1
    # An exact line through case means with equal spreads: the slope and intercept are the
    # line's (1.5 and 2), whatever the seeds' symmetric scatter about each mean.
    exact = st.weighted_trend([(x, [2 + 1.5 * x - 0.3, 2 + 1.5 * x + 0.3]) for x in (1.0, 2.0, 4.0, 8.0)])
    if abs(exact["slope"] - 1.5) > 1e-12 or abs(exact["intercept"] - 2) > 1e-12 or exact["lack_of_fit"] > 1e-20:
        print("FAIL: exact line read as slope %r, intercept %r" % (exact["slope"], exact["intercept"]))
        failures += 1
    # Equal spreads: the weighted slope is the ordinary least-squares slope of the case means,
    # by hand for x = 0, 1, 2 and means 1, 3, 4 (mean 8/3): (5/3 + 0 + 4/3) / (1 + 0 + 1) = 1.5.
    ols = st.weighted_trend([(0, [0.5, 1.5]), (1, [2.5, 3.5]), (2, [3.5, 4.5])])
    if abs(ols["slope"] - 1.5) > 1e-12:
        print("FAIL: equal-spread slope %r, by hand 1.5" % ols["slope"])
        failures += 1
    # The t distribution against tabulated values (two-sided 95%: 12.706 at 1, 2.571 at 5, 2.042 at 30).
    for df, t in ((1, 12.706), (5, 2.571), (30, 2.042)):
        if abs(st.t_ppf(0.975, df) - t) > 2e-3:
            print("FAIL: t_ppf(0.975, %d) = %.4f, table %.3f" % (df, st.t_ppf(0.975, df), t))
            failures += 1
    if failures:
        sys.exit("%d check(s) failed" % failures)
    print("all checks passed")


if __name__ == "__main__":
    main()
