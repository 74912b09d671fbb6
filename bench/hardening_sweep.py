"""Issue #16 input sweep: every scene key given a set of bad values, each checked with
`bpm2d check` (and the accepted extremes run briefly), classified as a clear rejection
(exit 2 naming the key or the line), accepted, unclear (exit 2 without the key), crash
(any other exit) or hang (timeout). Writes bench/results/hardening/sweep.md.

    /usr/bin/python3 bench/hardening_sweep.py build/bin/bpm2d [--run-accepted]
"""
import collections, os, subprocess, sys, tempfile

BASE = {
    "specimen": {"shape": '"rectangle"', "width": '"3 mm"', "height": '"6 mm"'},
}
KEYS = {
    "material": ["density", "friction", "contact_modulus", "kn_over_ks", "pb_radius_multiplier", "pb_modulus",
                 "pb_kn_over_ks", "pb_tensile_mean", "pb_tensile_std", "pb_shear_mean", "pb_shear_std",
                 "contact_model", "name"],
    "specimen": ["width", "height", "particle_size", "size_ratio", "porosity", "isotropic_stress", "stress_tolerance",
                 "ufr_tolerance", "min_contacts", "size_meaning", "shape"],
    "bonds": ["mode", "gap"],
    "test": ["kind", "platen_velocity", "stop_fraction", "strain_limit", "modulus_from", "modulus_to",
             "history_every", "max_steps", "max_speedup", "kinetic_ratio_limit", "crack_onset", "auto_min_discs",
             "ramp_transits", "max_closure_per_transit",
             "loading"],
    "run": ["threads", "seed", "timestep_factor", "fixed_timestep", "damping", "thickness", "gravity_y",
            "track_energy", "density_scaling", "check_timestep", "steps"],
    "output": ["frames", "frames_every", "vtp", "vdb", "pictures"],
}
VALUES = ["-1", "0", "1e-308", "1e308", "-1e308", "nan", "inf", "-inf", "10000000000000000",
          "9223372036854775807", "-9223372036854775808", "true", '""', '"nan"', '"3 MPa"', '"1e999 mm"',
          '"-0 mm"', "[1, 2]", "{ a = 1 }", '"\\u0000"', '"' + "x" * 5000 + '"']


def scene_text(section, key, value):
    tables = {s: dict(v) for s, v in BASE.items()}
    tables.setdefault(section, {})[key] = value
    return "".join("[%s]\n" % s + "".join("%s = %s\n" % kv for kv in t.items()) for s, t in tables.items())


def main():
    bpm2d = os.path.abspath(sys.argv[1])
    run_accepted = "--run-accepted" in sys.argv
    tmp = tempfile.mkdtemp()
    counts = collections.Counter()
    rows = []
    for section, keys in KEYS.items():
        for key in keys:
            for value in VALUES:
                path = os.path.join(tmp, "s.toml")
                open(path, "w").write(scene_text(section, key, value))
                try:
                    p = subprocess.run([bpm2d, "check", path], capture_output=True, text=True, timeout=20)
                    rc, msg = p.returncode, (p.stdout + p.stderr).strip()
                except subprocess.TimeoutExpired:
                    rc, msg = None, "timeout"
                if rc is None:
                    kind = "hang"
                elif rc == 2:
                    kind = "clear" if (key in msg or "s.toml:" in msg) else "unclear"
                elif rc == 0:
                    kind = "accepted"
                else:
                    kind = "crash"
                if kind == "accepted" and run_accepted:
                    out = os.path.join(tmp, "o")
                    try:
                        p = subprocess.run([bpm2d, "run", path, "--out", out, "--overwrite", "--quiet",
                                            "--no-pictures", "--threads", "1"], capture_output=True, text=True,
                                           timeout=120)
                        rc2, msg2 = p.returncode, (p.stdout + p.stderr).strip()
                    except subprocess.TimeoutExpired:
                        rc2, msg2 = None, "timeout"
                    if rc2 is None:
                        kind = "hang (run)"
                    elif rc2 not in (0, 1, 2):
                        kind = "crash (run)"
                    elif rc2 == 2 and key not in msg2 and "s.toml" not in msg2:
                        kind = "unclear (run)"
                    else:
                        kind = "accepted, run exit %d" % rc2
                    msg = msg2 if rc2 else msg
                counts[kind] += 1
                rows.append((section, key, value[:30], kind, msg.splitlines()[-1][:150] if msg else ""))
    total = sum(counts.values())
    lines = ["# Issue #16 input sweep", "", "`/usr/bin/python3 bench/hardening_sweep.py build/bin/bpm2d%s`: %d scene "
             "files (%d keys x %d values)." % (" --run-accepted" if run_accepted else "", total,
                                               sum(map(len, KEYS.values())), len(VALUES)), "",
             "| outcome | count |", "|---|---|"]
    lines += ["| %s | %d |" % kv for kv in sorted(counts.items())]
    lines += ["", "| table | key | value | outcome | message (last line) |", "|---|---|---|---|---|"]
    for r in rows:
        if not r[3].startswith("clear"):
            lines.append("| %s | %s | `%s` | %s | %s |" % (r[0], r[1], r[2].replace("|", "\\|"), r[3],
                                                          r[4].replace("|", "\\|")))
    out = "bench/results/hardening/sweep.md"
    open(out, "w").write("\n".join(lines) + "\n")
    print("\n".join(lines[:12]))
    bad = sum(v for k, v in counts.items() if k.startswith(("crash", "hang", "unclear")))
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
