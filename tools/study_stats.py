"""The study's verdict rule (issue #37 item 1; written down in docs/study/README.md,
"Verdict rule"), apart from the report so that it can be tested on synthetic studies with
a known truth (tests/study/verdict_rule_test.py).

A series is a list of cases, each an x (model width, particle size, ...) and the values
its seeds gave. The trend is a weighted least-squares line through every seed's value,
each weighted by the inverse of its case's variance (the spread of a 3 mm case is ten
times a 54 mm one's, so an unweighted fit lets the small cases decide), the variances
modelled log-linear in x over the cases (a case of 3 seeds alone estimates its own too
poorly to weigh by). The slope's standard error takes the larger of two residual scales,
the seeds about their case means (seeds - cases degrees of freedom) and the case means
about the line (cases - 2: lack of fit), with that scale's degrees of freedom.

A claim of change ("rises", "falls") is confirmed when the slope's 95% interval lies on
the claimed side of zero; refuted when it lies on the other side, or when the two
one-sided tests (TOST, 90% interval) bound the change over the studied range within the
margin (default: 5% of the mean of the fitted line over the range). A claim of no change
is confirmed by that equivalence test and refuted by the slope test. Every decision has a
p-value (the slope test's two-sided p, or the TOST p); Holm's step-down correction over
the claims of a study keeps a decision only where its p passes. Otherwise "not resolved",
with the seeds per case the slope test would need (the present standard error scaled by
sqrt(seeds), against the effect seen or the margin).

Pure Python with math only: the report's interpreter (Debian's python3 with numpy) and
the test's need nothing else.
"""
import functools
import math

ALPHA = 0.05
DEFAULT_MARGIN = 0.05  # of the mean over the studied range


# ---------------------------------------------------------------------------------------
# Student's t distribution (regularized incomplete beta by Lentz's continued fraction).

def _betacf(a, b, x):
    tiny, qab, qap, qam = 1e-300, a + b, a + 1, a - 1
    c, d = 1.0, 1 - qab * x / qap
    d = 1 / (d if abs(d) > tiny else tiny)
    h = d
    for m in range(1, 300):
        m2 = 2 * m
        aa = m * (b - m) * x / ((qam + m2) * (a + m2))
        d = 1 + aa * d
        d = 1 / (d if abs(d) > tiny else tiny)
        c = 1 + aa / c
        c = c if abs(c) > tiny else tiny
        h *= d * c
        aa = -(a + m) * (qab + m) * x / ((a + m2) * (qap + m2))
        d = 1 + aa * d
        d = 1 / (d if abs(d) > tiny else tiny)
        c = 1 + aa / c
        c = c if abs(c) > tiny else tiny
        delta = d * c
        h *= delta
        if abs(delta - 1) < 1e-15:
            break
    return h


def _betainc(a, b, x):
    if x <= 0:
        return 0.0
    if x >= 1:
        return 1.0
    lbeta = math.lgamma(a + b) - math.lgamma(a) - math.lgamma(b) + a * math.log(x) + b * math.log(1 - x)
    if x < (a + 1) / (a + b + 2):
        return math.exp(lbeta) * _betacf(a, b, x) / a
    return 1 - math.exp(lbeta) * _betacf(b, a, 1 - x) / b


def t_sf(t, df):
    """P(T > t) for Student's t with df degrees of freedom."""
    x = df / (df + t * t)
    tail = 0.5 * _betainc(df / 2, 0.5, x)
    return tail if t > 0 else 1 - tail


@functools.lru_cache(maxsize=None)
def t_ppf(p, df):
    """The t with P(T <= t) = p (bisection on t_sf; p in (0, 1))."""
    lo, hi = -1e3, 1e3
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        if 1 - t_sf(mid, df) < p:
            lo = mid
        else:
            hi = mid
    return 0.5 * (lo + hi)


# ---------------------------------------------------------------------------------------

def _mean_var(vals):
    n = len(vals)
    m = sum(vals) / n
    return m, (sum((v - m) ** 2 for v in vals) / (n - 1) if n > 1 else 0.0)


def _chi2_95(k):
    """The 95% quantile of chi-square with k degrees of freedom (Wilson-Hilferty)."""
    a = 2.0 / (9 * k)
    return k * (1 - a + 1.6449 * math.sqrt(a)) ** 3


def _variance_model(stats):
    """Each case's variance as a log-linear function of x fitted over the cases (the
    spread of a series changes smoothly with scale or particle size): a case of 3 seeds
    has a variance estimate of 2 degrees of freedom, too noisy to weigh by alone (it made
    the slope test refute 5-7% of flat series in the synthetic tests). With fewer than 4
    cases, or a case whose seeds agree exactly, the pooled variance."""
    xs = [x for x, _, _, _ in stats]
    if len(stats) < 4 or any(var <= 0 for _, _, _, var in stats):
        pooled = sum((n - 1) * var for _, n, _, var in stats) / sum(n - 1 for _, n, _, _ in stats)
        return [max(pooled, 1e-300)] * len(stats)
    # Weighted by each estimate's degrees of freedom; E[ln s^2] is biased by a constant
    # for equal n, which the residual scale of the slope's error absorbs.
    dof = [n - 1 for _, n, _, _ in stats]
    ls = [math.log(var) for _, _, _, var in stats]
    sw = sum(dof)
    mx = sum(d * x for d, x in zip(dof, xs)) / sw
    ml = sum(d * l for d, l in zip(dof, ls)) / sw
    sxx = sum(d * (x - mx) ** 2 for d, x in zip(dof, xs))
    c1 = sum(d * (x - mx) * (l - ml) for d, x, l in zip(dof, xs, ls)) / sxx
    return [math.exp(ml + c1 * (x - mx)) for x in xs]


def weighted_trend(cases):
    """cases: [(x, [values over seeds]), ...]. The weighted least-squares line (see the
    module's text); None when fewer than 3 cases with 2 or more seeds, or one x."""
    cases = [(float(x), [float(v) for v in vals]) for x, vals in cases if len(vals) >= 2]
    if len(cases) < 3 or len({x for x, _ in cases}) < 2:
        return None
    stats = [(x, len(v), *_mean_var(v)) for x, v in cases]
    # A case far noisier than the model says (its variance above the model's one-sided 95%
    # bound for its seeds: an unstable size) keeps its own, so that it cannot pull the line
    # with a weight it has not earned; below that bound the model's is kept, as chance.
    model = [var if var > mv * _chi2_95(n - 1) / (n - 1) else mv
             for mv, (_, n, _, var) in zip(_variance_model(stats), stats)]
    # Every run weighted by 1 / (its case's modelled variance): the case means carry n / var.
    w = [n / var for (_, n, _, _), var in zip(stats, model)]
    sw = sum(w)
    xbar = sum(wi * x for wi, (x, _, _, _) in zip(w, stats)) / sw
    ybar = sum(wi * m for wi, (_, _, m, _) in zip(w, stats)) / sw
    sxx = sum(wi * (x - xbar) ** 2 for wi, (x, _, _, _) in zip(w, stats))
    slope = sum(wi * (x - xbar) * (m - ybar) for wi, (x, _, m, _) in zip(w, stats)) / sxx
    intercept = ybar - slope * xbar
    k = len(stats)
    n_total = sum(n for _, n, _, _ in stats)
    # The scale of the weighted residuals, from the seeds within the cases and from the
    # case means about the line (lack of fit); the larger is used, with its degrees of
    # freedom, so that a curved or scattered series widens the interval.
    within = sum((n - 1) * var / mv for (_, n, _, var), mv in zip(stats, model)) / (n_total - k)
    lof = (sum(wi * (m - intercept - slope * x) ** 2 for wi, (x, _, m, _) in zip(w, stats)) / (k - 2)
           if k > 2 else 0.0)
    # The within scale's degrees of freedom less the variance model's two parameters.
    scale, df = (within, n_total - k - 2) if within >= lof else (lof, k - 2)
    df = max(df, 1)
    se = math.sqrt(scale / sxx)
    xs = [x for x, _, _, _ in stats]
    x_lo, x_hi = min(xs), max(xs)
    mean_fit = intercept + slope * 0.5 * (x_lo + x_hi)
    t = t_ppf(1 - ALPHA / 2, df)
    return {"slope": slope, "intercept": intercept, "se": se, "df": df, "cases": k, "runs": n_total,
            "x_lo": x_lo, "x_hi": x_hi, "mean_fit": mean_fit, "seeds_per_case": n_total / k,
            "lack_of_fit": lof, "within": within, "lo95": slope - t * se, "hi95": slope + t * se}


def slope_test(tr):
    """Two-sided p of slope = 0."""
    t = tr["slope"] / tr["se"] if tr["se"] > 0 else math.copysign(math.inf, tr["slope"])
    return min(1.0, 2 * t_sf(abs(t), tr["df"]))


def tost(tr, margin_fraction=DEFAULT_MARGIN):
    """Two one-sided tests that the change over the range, slope * (x_hi - x_lo), lies
    within +- margin (margin_fraction of |mean of the fit| over the range). Returns
    (p, margin, change): equivalent at level ALPHA when p < ALPHA."""
    span = tr["x_hi"] - tr["x_lo"]
    margin = margin_fraction * abs(tr["mean_fit"])
    change, se = tr["slope"] * span, tr["se"] * span
    if se <= 0:
        return (0.0 if abs(change) < margin else 1.0), margin, change
    p_low = t_sf((change + margin) / se, tr["df"])   # H0: change <= -margin
    p_high = t_sf((margin - change) / se, tr["df"])  # H0: change >= +margin
    return max(p_low, p_high), margin, change


def seeds_needed(tr, effect):
    """Seeds per case at which the slope test's 95% interval half-width falls to |effect|
    (a slope), from the present standard error scaled as 1/sqrt(seeds)."""
    if effect == 0 or not math.isfinite(effect):
        return math.inf
    half = t_ppf(1 - ALPHA / 2, tr["df"]) * tr["se"]
    return max(tr["seeds_per_case"], math.ceil(tr["seeds_per_case"] * (half / abs(effect)) ** 2))


def decide(tr, claim, margin_fraction=DEFAULT_MARGIN):
    """claim: "rises", "falls" or "constant". Returns a dict: verdict ("confirmed",
    "refuted", "not resolved"), p (of the deciding test, or the smallest when none
    decides), test ("slope" or "TOST"), and the numbers behind it."""
    if tr is None:
        return {"verdict": "not resolved", "p": 1.0, "test": None, "why": "too few cases with two or more seeds"}
    p_slope = slope_test(tr)
    p_eq, margin, change = tost(tr, margin_fraction)
    side = 1 if tr["slope"] > 0 else -1
    out = {"p_slope": p_slope, "p_tost": p_eq, "margin": margin, "change": change, "trend": tr}

    def undecided():
        # The seeds that would decide: the slope test against the slope seen, or the
        # equivalence test against the margin, whichever needs fewer.
        span = tr["x_hi"] - tr["x_lo"]
        need = min(seeds_needed(tr, tr["slope"]), seeds_needed(tr, margin / span / 2))
        return dict(verdict="not resolved", p=min(p_slope, p_eq), test=None, seeds_needed=need)

    if claim in ("rises", "falls"):
        want = 1 if claim == "rises" else -1
        if p_slope < ALPHA and side == want:
            out.update(verdict="confirmed", p=p_slope, test="slope")
        elif p_slope < ALPHA:
            out.update(verdict="refuted", p=p_slope, test="slope")
        elif p_eq < ALPHA:
            out.update(verdict="refuted", p=p_eq, test="TOST")
        else:
            out.update(undecided())
    elif claim == "constant":
        if p_eq < ALPHA:
            out.update(verdict="confirmed", p=p_eq, test="TOST")
        elif p_slope < ALPHA:
            out.update(verdict="refuted", p=p_slope, test="slope")
        else:
            out.update(undecided())
    else:
        raise ValueError("claim must be rises, falls or constant, not %r" % claim)
    return out


def combine_all(decisions):
    """A claim made of several parts that must all hold (claim (e): the end fraction rises
    AND the diagonality falls; (f): both metrics constant): confirmed when every part is,
    with the largest p (intersection-union); refuted when any part is, with the smallest
    refuting p; else not resolved."""
    if all(d["verdict"] == "confirmed" for d in decisions):
        return {"verdict": "confirmed", "p": max(d["p"] for d in decisions), "parts": decisions}
    refuting = [d for d in decisions if d["verdict"] == "refuted"]
    if refuting:
        return {"verdict": "refuted", "p": min(d["p"] for d in refuting), "parts": decisions}
    need = max(d.get("seeds_needed", 0) for d in decisions)
    return {"verdict": "not resolved", "p": max(d["p"] for d in decisions), "parts": decisions,
            "seeds_needed": need}


def holm(decisions, alpha=ALPHA):
    """Holm's step-down correction over a study's claims: returns, in the same order, the
    verdict each keeps ("not resolved" where its p fails its step)."""
    order = sorted(range(len(decisions)), key=lambda i: decisions[i]["p"])
    m = len(decisions)
    kept = ["not resolved"] * m
    for rank, i in enumerate(order):
        if decisions[i]["p"] > alpha / (m - rank):
            break  # this one and every larger p fail
        kept[i] = decisions[i]["verdict"]
    return kept


def describe(d, unit="", x_unit=""):
    """One line of what decided a claim."""
    tr = d.get("trend")
    if tr is None:
        parts = d.get("parts")
        if parts:
            return "; ".join(describe(p, unit, x_unit) for p in parts)
        return d.get("why", "")
    txt = "WLS slope %.3g %s per %s (95%% interval %.3g to %.3g; %d cases, %d runs, p %.2g); change over the range " \
          "%.3g %s against a margin of +-%.3g (TOST p %.2g)" % (
              tr["slope"], unit, x_unit or "unit", tr["lo95"], tr["hi95"], tr["cases"], tr["runs"], d["p_slope"],
              d["change"], unit, d["margin"], d["p_tost"])
    if d["verdict"] == "not resolved" and math.isfinite(d.get("seeds_needed", math.inf)):
        txt += "; about %d seeds per case would decide it" % d["seeds_needed"]
    return txt
