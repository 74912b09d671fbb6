"""The biaxial envelope over seeds (issue #14): reads DIR/seed_*/envelope.json written by
`bpm2d biaxial --confining-stress 0,2,5,10 --seed S --out DIR/seed_S [--material FILE]`,
fits sigma_1 = sigma_c + k sigma_3 per seed and over all points (an implementation of its
own, checking the engine's fit), and writes a markdown table; with --json FILE also the
pooled fit as JSON.

    /usr/bin/python3 bench/biaxial_envelope.py DIR [--material FILE] [--json FILE] > bench/results/biaxial/envelope_25x50.md
"""
import glob, json, math, os, sys


def fit(points):
    n = len(points)
    sx = sum(p[0] for p in points); sy = sum(p[1] for p in points)
    sxx = sum(p[0] ** 2 for p in points); sxy = sum(p[0] * p[1] for p in points)
    k = (n * sxy - sx * sy) / (n * sxx - sx * sx)
    sc = (sy - k * sx) / n
    sin_phi = (k - 1) / (k + 1)
    c = sc * (1 - sin_phi) / (2 * math.sqrt(1 - sin_phi ** 2))
    rms = math.sqrt(sum((p[1] - sc - k * p[0]) ** 2 for p in points) / n)
    return c, math.degrees(math.asin(sin_phi)), sc, k, rms


def main():
    args = sys.argv[1:]
    option = lambda name: args[args.index(name) + 1] if name in args else None
    root, material, json_out = args[0], option("--material"), option("--json")
    rows, pooled = [], []
    flag = " --material %s" % material if material else ""
    lines = ["# Biaxial envelope, %s" % (os.path.basename(material) if material else "Table-1 concrete"), "",
             "`for S in 1 2 3; do bpm2d biaxial --width 25 --height 50 --seed $S --confining-stress 0,2,5,10 "
             "--jobs 2 --out DIR/seed_$S --no-pictures%s; done` (constant rate 0.016 m/s, Rmin 0.27 mm), then "
             "`/usr/bin/python3 bench/biaxial_envelope.py DIR%s`." % (flag, flag), ""]
    by_s3 = {}
    for path in sorted(glob.glob(os.path.join(root, "seed_*", "envelope.json"))):
        seed = path.split(os.sep)[-2]
        env = json.load(open(path))
        pts = [(p["confining_stress_pa"], p["peak_stress_pa"]) for p in env["points"] if p["completed"]]
        pooled += pts
        for s3, s1 in pts:
            by_s3.setdefault(s3, []).append(s1)
        c, phi, sc, k, rms = fit(pts)
        engine = env.get("fit", {})
        rows.append("| %s | %d | %.2f | %.2f | %.1f | %.3f | %.2f | %.2f / %.2f |" % (
            seed, len(pts), c / 1e6, phi, sc / 1e6, k, rms / 1e6, engine.get("cohesion_pa", float("nan")) / 1e6,
            engine.get("friction_angle_deg", float("nan"))))
    lines += ["Peak sigma_1 (MPa) by confining stress and seed:", "",
              "| sigma_3 (MPa) | " + " | ".join("seed %d" % (k + 1) for k in range(len(rows))) + " | mean |",
              "|---|" + "---|" * (len(rows) + 1)]
    for s3 in sorted(by_s3):
        v = by_s3[s3]
        lines.append("| %g | " % (s3 / 1e6) + " | ".join("%.1f" % (x / 1e6) for x in v) +
                     " | %.1f |" % (sum(v) / len(v) / 1e6))
    lines += ["", "| run | points | cohesion (MPa) | friction angle (deg) | sigma_c (MPa) | slope k | RMS residual (MPa) "
              "| engine's fit c (MPa) / phi (deg) |", "|---|---|---|---|---|---|---|---|"] + rows
    c, phi, sc, k, rms = fit(pooled)
    lines.append("| all seeds | %d | %.2f | %.2f | %.1f | %.3f | %.2f | |" % (len(pooled), c / 1e6, phi, sc / 1e6, k,
                                                                         rms / 1e6))
    if json_out:
        with open(json_out, "w") as f:
            json.dump({"material": material or "table1", "points": len(pooled), "cohesion_pa": c,
                       "friction_angle_deg": phi, "sigma_c_pa": sc, "slope_k": k, "rms_residual_pa": rms}, f, indent=1)
    dev = []
    for path in sorted(glob.glob(os.path.join(root, "seed_*", "confining_*MPa", "summary.json"))):
        sm = json.load(open(path))
        if "confining_stress_max_deviation_to_peak" in sm:
            dev.append((sm["confining_stress_pa"] / 1e6, sm["seed"], sm["confining_stress_max_deviation_to_peak"],
                        sm.get("confining_stress_max_instant_deviation_to_peak", float("nan"))))
    lines += ["", "Side stress: largest departure from the target up to the peak (sample mean / instantaneous):", "",
              "| sigma_3 (MPa) | seed | sample mean | instantaneous |", "|---|---|---|---|"]
    lines += ["| %g | %d | %.2f%% | %.2f%% |" % (a, b, 100 * c, 100 * d) for a, b, c, d in sorted(dev)]
    print("\n".join(lines))


if __name__ == "__main__":
    main()
