"""Issue #38 input sweep: damaged checkpoints, HDF5 and CSV packings and bad flag values,
each given to bpm2d under a timeout and classified:
  refused   exit 2 (a clear error; for checkpoints it must name the file)
  diagnosed exit 1 (a run failure with its diagnosis)
  accepted  exit 0 with a value that is a valid input
  silent    exit 0 with a value that is not a valid input (NaN, inf, an empty item, ...)
  broken    exit 0 but an output that does not open or holds NaN
  crash     killed by a signal or aborted (exit >= 128, or 134/139)
  hang      past the timeout
Writes bench/results/hardening_38/sweep.md.

    /usr/bin/python3 bench/hardening2_sweep.py build/bin/bpm2d [--jobs 2]
"""
import collections, concurrent.futures, json, math, os, shutil, subprocess, sys, tempfile

import h5py
import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
NASTY = [("nan", float("nan")), ("inf", float("inf")), ("-inf", float("-inf")), ("-1", -1.0), ("0", 0.0),
         ("1e300", 1e300), ("2^31", 2.0 ** 31), ("-2^31-1", -2.0 ** 31 - 1)]
NON_FINITE = {"nan", "inf", "-inf"}


def run(cmd, cwd, timeout=120):
    try:
        p = subprocess.run(cmd, cwd=cwd, capture_output=True, text=True, timeout=timeout)
        return p.returncode, (p.stdout + p.stderr).strip()
    except subprocess.TimeoutExpired:
        return None, "timeout"


def outputs_whole(folder):
    """Every run.h5 float dataset finite and summary.json readable (True when absent)."""
    try:
        if os.path.exists(os.path.join(folder, "summary.json")):
            json.load(open(os.path.join(folder, "summary.json")))
        h5 = os.path.join(folder, "run.h5")
        if not os.path.exists(h5):
            return True
        bad = []
        with h5py.File(h5, "r") as f:
            def visit(name, obj):
                if isinstance(obj, h5py.Dataset) and obj.dtype.kind == "f" and obj.size and not np.isfinite(obj[()]).all():
                    bad.append(name)
            f.visititems(visit)
        return not bad
    except Exception:
        return False


def classify(rc, msg, invalid, folder, must_name=None):
    if rc is None:
        return "hang"
    if rc >= 128 or rc < 0 or rc in (134, 139):
        return "crash"
    if rc == 2:
        # A missing input is the sweep's own fault, never counted as a refusal.
        if "no such file" in msg or "does not exist" in msg:
            return "unclear"
        return "refused" if must_name is None or must_name in msg else "unclear"
    if rc == 1:
        return "diagnosed"
    if rc == 0:
        if not outputs_whole(folder):
            return "broken"
        return "silent" if invalid else "accepted"
    return "crash"


def numeric_targets(path):
    out = []
    with h5py.File(path, "r") as f:
        def visit(name, obj):
            if isinstance(obj, h5py.Dataset) and obj.dtype.kind in "fiu" and obj.ndim == 1 and obj.size:
                out.append((name, None))
            for k, v in obj.attrs.items():
                if np.asarray(v).dtype.kind in "fiu" and np.asarray(v).size == 1:
                    out.append((name, k))
        for k, v in f["/"].attrs.items():
            if np.asarray(v).dtype.kind in "fiu":
                out.append(("/", k))
        f.visititems(visit)
    return out


def as_int(value, dtype):
    """value clipped into the integer type (its ends exactly, as Python ints)."""
    info = np.iinfo(dtype)
    if value >= float(info.max):
        return np.array(info.max, dtype=dtype)
    if value <= float(info.min):
        return np.array(info.min, dtype=dtype)
    return np.array(int(value), dtype=dtype)


def poke(src, dst, name, attr, value):
    shutil.copy(src, dst)
    with h5py.File(dst, "r+") as f:
        if attr is None:
            d = f[name][()]
            if d.dtype.kind in "iu" and not (math.isfinite(value) and value == int(value)):
                return False  # an integer dataset cannot hold it (HDF5 would truncate it)
            d = d.astype(np.float64) if d.dtype.kind == "f" else d
            d[0] = as_int(value, d.dtype) if d.dtype.kind in "iu" else value
            f[name][...] = d
        else:
            a = f[name].attrs
            old = np.asarray(a[attr])
            if old.dtype.kind in "iu":
                if not (math.isfinite(value) and value == int(value)):
                    return False
                a[attr] = as_int(value, old.dtype)
            else:
                a[attr] = np.array(value, dtype=old.dtype)
    return True


def checkpoint_cases(bpm2d, work):
    cases = []
    for seed in ("ucs_mid.h5", "free_mid.h5"):
        src = os.path.join(ROOT, "tests/fuzz/corpus_checkpoint", seed)
        for name, attr in numeric_targets(src):
            for label, value in NASTY:
                tag = "%s:%s%s=%s" % (seed, name, "@" + attr if attr else "", label)
                dst = os.path.join(work, "ck%05d.h5" % len(cases))
                if not poke(src, dst, name, attr, value):
                    continue
                out = dst[:-3] + "_out"
                # Paused after 2000 steps: long enough to step what was loaded.
                cmd = [bpm2d, "resume", os.path.basename(dst), "--out", os.path.basename(out), "--quiet",
                       "--no-pictures", "--steps", "2000", "--checkpoint", os.path.basename(dst[:-3] + "_p.h5")]
                cases.append(("checkpoint", tag, cmd, label in NON_FINITE, out, os.path.basename(dst)))
    return cases


def packing_cases(bpm2d, work):
    cases = []
    for seed in ("lattice.h5", "fixed_clumps.h5"):
        src = os.path.join(ROOT, "tests/fuzz/corpus_packing", seed)
        for name, attr in numeric_targets(src):
            for label, value in NASTY + [("0.5", 0.5), ("1.5", 1.5)]:
                k = len(cases)
                dst = os.path.join(work, "p%05d.h5" % k)
                if not poke(src, dst, name, attr, value):
                    continue
                toml = os.path.join(work, "p%05d.toml" % k)
                open(toml, "w").write('[specimen]\nshape = "file"\npacking_file = "%s"\n[bonds]\nmode = "none"\n'
                                      '[test]\nkind = "none"\n[run]\nsteps = 20\n' % dst)
                invalid = label in NON_FINITE or (name in ("fixed", "clump") and label not in ("0",)) or \
                    (name == "radius" and label in ("-1", "0", "1e300", "2^31", "-2^31-1"))
                cases.append(("hdf5 packing", "%s:%s=%s" % (seed, name, label), [bpm2d, "check", toml], invalid,
                              None, None))
    csv = ["x,y,radius\n0,0,0.001\n0.003,0,0.001\n", "radius,x,y\n0.001,0,0\n0.001,0.003,0\n",
           "x,y,r\n0,0,0.001\n", "x,y,radius,\n0,0,0.001\n", "0,,0.001\n", "0,0,0.001,\n", "0,0,0.001 junk\n",
           "x,y\n0,0\n", "x,y,radius,radius\n0,0,1,1\n", "0,0,nan\n", "0,0,inf\n", "nan,0,0.001\n", "0,0,-0.001\n",
           "0,0,0.001,2\n", "0,0,0.001,0.5\n", "0x1p-10,0,0.001\n", "1e999,0,0.001\n", "\n\n", "# only a comment\n",
           "x,y,radius\n", "0 0 0.001\n0.003 0 0.001\n", "0,0,0.001,1,1\n", "X,Y,RADIUS\n0,0,0.001\n"]
    valid = {0, 1, 15, 20, 22}
    for k, text in enumerate(csv):
        path = os.path.join(work, "c%05d.csv" % k)
        open(path, "w").write(text)
        toml = path[:-4] + ".toml"
        open(toml, "w").write('[specimen]\nshape = "file"\npacking_file = "%s"\n[bonds]\nmode = "none"\n'
                              '[test]\nkind = "none"\n[run]\nsteps = 20\n' % path)
        cases.append(("csv packing", repr(text[:30]), [bpm2d, "check", toml], k not in valid, None, None))
    return cases


FLAGS = {
    "ucs": ["--width", "--height", "--particle-size", "--seed", "--clump-fraction", "--velocity", "--stop-fraction",
            "--strain-limit", "--history-every", "--frames", "--checkpoint-every", "--timestep-factor", "--threads"],
    "brazilian": ["--diameter", "--particle-size", "--velocity", "--threads"],
    "shear": ["--normal-stress", "--displacement-limit", "--width", "--height"],
    "biaxial": ["--confining-stress", "--jobs"],
}
FLAG_VALUES = [("nan", True), ("inf", True), ("-inf", True), ("", True), ("abc", True), ("1,,2", True),
               ("99999999999999999999", True), ("-1", None), ("0", None), ("1e300", True)]


def flag_cases(bpm2d, work):
    cases = []
    small = ["--width", "3", "--height", "6", "--quiet", "--no-pictures", "--frames", "2"]
    for cmd, flags in FLAGS.items():
        for flag in flags:
            for value, invalid in FLAG_VALUES:
                k = len(cases)
                out = os.path.join(work, "f%05d" % k)
                base = small if cmd in ("ucs", "biaxial") else ["--quiet", "--no-pictures", "--frames", "2"]
                if cmd == "brazilian":
                    base = base + ["--diameter", "6"]
                if cmd == "shear":
                    base = base + ["--width", "15", "--height", "20"]
                args = [a for a in base if True]
                if flag in args:  # the swept flag replaces the base's value
                    i = args.index(flag)
                    del args[i:i + 2]
                extra = ["--checkpoint", os.path.join(work, "f%05d.h5" % k)] if flag == "--checkpoint-every" else []
                cases.append(("flag", "%s %s %r" % (cmd, flag, value), [bpm2d, cmd] + args + [flag, value, "--out", out] + extra,
                              invalid, out, None))
    return cases


def main():
    bpm2d = os.path.abspath(sys.argv[1])
    jobs = int(sys.argv[sys.argv.index("--jobs") + 1]) if "--jobs" in sys.argv else 2
    work = tempfile.mkdtemp(prefix="bpm2d-sweep38-")
    cases = checkpoint_cases(bpm2d, work) + packing_cases(bpm2d, work) + flag_cases(bpm2d, work)

    def one(case):
        kind, tag, cmd, invalid, out, must_name = case
        rc, msg = run(cmd, work)
        # A value that is fine for one flag (0 threads) and not another: exit 0 with an
        # ambiguous value counts as accepted.
        verdict = classify(rc, msg, bool(invalid), out or work, must_name)
        return kind, tag, rc, verdict, msg.splitlines()[-1][:200] if msg else ""

    with concurrent.futures.ThreadPoolExecutor(jobs) as ex:
        results = list(ex.map(one, cases))
    shutil.rmtree(work, ignore_errors=True)
    counts = collections.Counter((r[0], r[3]) for r in results)
    kinds = sorted({r[0] for r in results})
    verdicts = ["refused", "diagnosed", "accepted", "silent", "broken", "unclear", "crash", "hang"]
    lines = ["# Issue #38 input sweep", "",
             "`/usr/bin/python3 bench/hardening2_sweep.py build/bin/bpm2d`: %d inputs." % len(results), "",
             "| input | " + " | ".join(verdicts) + " |", "|---|" + "---|" * len(verdicts)]
    for k in kinds:
        lines.append("| %s | " % k + " | ".join(str(counts[(k, v)]) for v in verdicts) + " |")
    lines.append("| all | " + " | ".join(str(sum(counts[(k, v)] for k in kinds)) for v in verdicts) + " |")
    lines += ["", "Every input that was not refused or accepted:", "", "| input | case | exit | verdict | message |",
              "|---|---|---|---|---|"]
    for kind, tag, rc, verdict, msg in results:
        if verdict not in ("refused", "accepted", "diagnosed"):
            lines.append("| %s | `%s` | %s | %s | %s |" % (kind, tag, rc, verdict, msg.replace("|", "/")))
    diagnosed = [r for r in results if r[3] == "diagnosed"]
    lines += ["", "Diagnosed run failures (exit 1), first 40:", "", "| input | case | message |", "|---|---|---|"]
    for kind, tag, rc, verdict, msg in diagnosed[:40]:
        lines.append("| %s | `%s` | %s |" % (kind, tag, msg.replace("|", "/")))
    os.makedirs(os.path.join(ROOT, "bench/results/hardening_38"), exist_ok=True)
    open(os.path.join(ROOT, "bench/results/hardening_38/sweep.md"), "w").write("\n".join(lines) + "\n")
    print("\n".join(lines[:12 + len(kinds)]))
    bad = sum(counts[(k, v)] for k in kinds for v in ("silent", "broken", "unclear", "crash", "hang"))
    sys.exit(1 if bad else 0)


if __name__ == "__main__":
    main()
