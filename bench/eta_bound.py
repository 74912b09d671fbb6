"""How well can any ETA do before a UCS's peak? (issue #39 item 6: "an ETA ... within 2x
after the first 10%".) Given run folders of one case on different seeds, an estimator is
told what no run can know of itself: its case's mean peak strain and mean post-peak
length over the seeds, and the exact length of its fast quasi-static phase (it is judged
only after it). Its remaining steps before the peak are then

    R' = (mean peak strain - strain now) / (strain a step at the test's rate) + mean post-peak steps

against the true R = steps to the run's end; and a second estimator that knows the other
seeds' peak strains (leave-one-out) as a normal law and takes the mean of its part above
the strain reached (the peak has not come yet) (a step costs the same whatever the load, so
steps stand for time). Printed: the seed scatter of the peak strain, and per run the share
of its samples (after its first 10% and its fast phase, before its peak) whose R'/R lies
outside [1/2, 2], and where that begins; also the curve's precursors: the tangent modulus
and the crack rate at 90% of the peak stress against their values after the fast phase.

    /usr/bin/python3 bench/eta_bound.py CASE=RUN_DIR[,RUN_DIR...] [CASE=...]
"""
import math
import sys

import h5py
import numpy as np


def load(run):
    h = h5py.File(run + "/run.h5", "r")["history"]
    st = h["step"][:].astype(float)
    st -= st[0]
    cracks = h["cracks_tensile"][:] + h["cracks_shear"][:]
    return dict(run=run, st=st, s=h["stress"][:], u=h["axial_strain"][:], v=h["platen_velocity"][:],
                cracks=cracks.astype(float), ip=int(np.argmax(h["stress"][:])), T=st[-1])


def precursors(r):
    """Tangent modulus and crack rate (per unit strain) near 90% of the peak stress,
    each as a ratio to its value over the first half of the constant-rate part."""
    st, s, u, v, c, ip = r["st"], r["s"], r["u"], r["v"], r["cracks"], r["ip"]
    slow = np.nonzero(v[:ip] <= v[0] * 1.0001)[0]
    slow = slow[slow > np.argmax(v)] if v.max() > v[0] * 1.0001 else slow[slow > 0]
    if len(slow) < 20:
        return None
    a, b = slow[0], slow[len(slow) // 2]
    i90 = a + int(np.argmax(s[a:ip] >= 0.9 * s[ip]))
    w = max(3, (ip - a) // 20)
    lo, hi = max(a, i90 - w), min(ip, i90 + w)
    e0 = np.polyfit(u[a:b], s[a:b], 1)[0]
    e90 = np.polyfit(u[lo:hi], s[lo:hi], 1)[0]
    c0 = (c[b] - c[a]) / (u[b] - u[a])
    c90 = (c[hi] - c[lo]) / (u[hi] - u[lo])
    return e90 / e0, (c90 / c0) if c0 > 0 else float("inf"), s[i90] / s[ip]


def judge(r, estimate_remaining):
    """Samples of run r (after its first 10% and its fast phase, before its peak) and how
    many of them have estimate_remaining(i, rate) / true remaining outside [1/2, 2]."""
    st, u, v, T = r["st"], r["u"], r["v"], r["T"]
    vt = v[0]
    # Judged from the end of the fast phase (its last sample above the test's rate) on.
    fast = np.nonzero(v > vt * 1.0001)[0]
    start = fast[-1] + 1 if len(fast) else 1
    bad, n = [], 0
    for i in range(max(start, 1), r["ip"]):
        if st[i] / T < 0.1 or st[i] == st[i - 1]:
            continue
        rate = (u[i] - u[i - 1]) / (st[i] - st[i - 1])
        n += 1
        if not 0.5 <= estimate_remaining(i, rate) / (T - st[i]) <= 2:
            bad.append(st[i] / T)
    return n, bad


def main():
    for arg in sys.argv[1:]:
        case, dirs = arg.split("=", 1)
        rs = [load(d) for d in dirs.split(",")]
        ups = np.array([r["u"][r["ip"]] for r in rs])
        posts = np.array([r["T"] - r["st"][r["ip"]] for r in rs])
        print(f"{case}: {len(rs)} seeds; peak strain {ups.mean()*100:.3f}% (sd {ups.std(ddof=1)/ups.mean()*100:.1f}%, "
              f"{ups.min()*100:.3f} to {ups.max()*100:.3f}); post-peak {posts.mean():.0f} steps (sd {posts.std(ddof=1):.0f})")
        totals = {"mean": [0, 0], "conditional": [0, 0]}
        for j, r in enumerate(rs):
            u = r["u"]
            # (1) the case's mean peak strain and post-peak length, this run included;
            mean_est = lambda i, rate: max(ups.mean() - u[i], 0) / rate + posts.mean()  # noqa: E731
            # (2) leave-one-out: the other seeds' peak strains as a normal law, and the mean
            # of its part above the strain reached (the peak has not come yet).
            o_up = np.delete(ups, j)
            mu, sd, post = o_up.mean(), o_up.std(ddof=1), np.delete(posts, j).mean()

            def cond_est(i, rate):
                a = (u[i] - mu) / sd
                phi = math.exp(-a * a / 2) / math.sqrt(2 * math.pi)
                tail = 0.5 * math.erfc(a / math.sqrt(2))
                return (mu + sd * phi / max(tail, 1e-12) - u[i]) / rate + post

            line = []
            # The leave-one-out law needs two other seeds at least.
            estimators = (("mean", mean_est), ("conditional", cond_est)) if len(rs) >= 3 else (("mean", mean_est),)
            for name, est in estimators:
                n, bad = judge(r, est)
                totals[name][0] += n
                totals[name][1] += len(bad)
                line.append(f"{name}: {len(bad)} of {n} outside 2x ({100*len(bad)/max(n,1):.0f}%"
                            + (f", the first at {100*min(bad):.0f}% of the run)" if bad else ")"))
            p = precursors(r)
            pre = (f"; at {100*p[2]:.0f}% of the peak stress the tangent modulus is {p[0]:.2f} and the crack rate "
                   f"{p[1]:.1f}x their early values" if p else "")
            print(f"  {r['run']}: peak at {100*r['st'][r['ip']]/r['T']:.0f}% of its steps, strain {ups[j]*100:.3f}%; "
                  + "; ".join(line) + pre)
        print("  all: " + "; ".join(f"{k} {b} of {n} samples outside 2x ({100*b/max(n,1):.0f}%)"
                                   for k, (n, b) in totals.items()))


if __name__ == "__main__":
    main()
