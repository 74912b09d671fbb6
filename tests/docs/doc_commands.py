"""The docs that run (issue #39 item 2): every command in README.md and docs/tutorial.md
is run here, in order, in a scratch folder, and every figure the tutorial quotes is
checked against what those runs give, to the digits it prints.

    /usr/bin/python3 tests/docs/doc_commands.py BPM2D_BINARY SOURCE_DIR WORK_DIR

Commands are the indented code blocks whose first word is a command (`bash`, `cp`, `sed`,
`ls`, `./build/bin/bpm2d`, `bpm2d`); a block whose lines start with `bpm2d:` is output the
main job must print. Not run, and checked instead: `bash tools/setup.sh ...` (CI's
.ci/run runs the same set-up and test command), `git clone` (a placeholder address).
Where the page says so, a command runs at a smaller size (SMALLER below). The README's
Python and C++ examples are run by tests/python and tests/consumer.
"""
import json
import os
import re
import subprocess
import sys

BIN, ROOT, WORK = (os.path.abspath(a) for a in sys.argv[1:4])
PAGES = ["README.md", "docs/tutorial.md"]
COMMANDS = ("bash", "cp", "sed", "ls", "./build/bin/bpm2d", "bpm2d")
# What a page says it is run at by this test (the tutorial names both).
SMALLER = [("--width 54 --height 108", "--width 6 --height 12"), ("--checkpoint-every 200000", "--checkpoint-every 20000")]
failures = []


def fail(what):
    failures.append(what)
    print("FAIL " + what)


def blocks(text):
    """(kind, lines) of each indented block ("shell" or "output") and fenced python block."""
    out, lines, fence, buf, prev_blank = [], text.splitlines(), None, [], True
    for line in lines + [""]:
        if line.startswith("```"):
            if fence is None:
                fence, buf = line[3:].strip(), []
            else:
                if fence == "python":
                    out.append(("python", buf))
                fence = None
            continue
        if fence is not None:
            buf.append(line)
            continue
        if line.startswith("    ") and (buf or prev_blank):
            buf.append(line[4:])
        elif buf:
            first = buf[0].split()[0] if buf[0].split() else ""
            if buf[0].startswith("bpm2d:"):
                out.append(("output", buf))
            elif first in COMMANDS or first == "git":
                out.append(("shell", buf))
            buf = []
        prev_blank = not line.strip()
    return out


def run_shell(cmd, log):
    for a, b in SMALLER:
        cmd = cmd.replace(a, b)
    cmd = cmd.replace("./build/bin/bpm2d", BIN)
    cmd = re.sub(r"(^|&& |\| )bpm2d ", lambda m: m.group(1) + BIN + " ", cmd)
    r = subprocess.run(["bash", "-c", "set -o pipefail; " + cmd], cwd=WORK, capture_output=True, text=True)
    log.append((cmd, r.returncode, r.stdout + r.stderr))
    if r.returncode != 0:
        fail("`%s` exited %d: %s" % (cmd, r.returncode, (r.stdout + r.stderr)[-600:]))
    return r


def main():
    os.makedirs(WORK, exist_ok=True)
    if not os.path.exists(os.path.join(WORK, "specimens")):
        os.symlink(os.path.join(ROOT, "specimens"), os.path.join(WORK, "specimens"))
    ci = open(os.path.join(ROOT, ".ci/run")).read()
    log, ran, checked, skipped, outputs, pythons = [], 0, 0, 0, [], []
    for page in PAGES:
        for kind, lines in blocks(open(os.path.join(ROOT, page)).read()):
            if kind == "output":
                outputs.append((page, lines))
                continue
            if kind == "python":
                if page != "README.md":
                    pythons.append((page, "\n".join(lines)))
                continue
            for line in lines:
                cmd = line.strip()
                if not cmd:
                    continue
                if cmd.startswith("git clone"):
                    skipped += 1
                    continue
                if cmd.startswith("bash tools/setup.sh"):
                    # The set-up and the test command are what CI runs; the part of a line
                    # after the set-up (the main job) is run here.
                    head, _, rest = cmd.partition(" && ")
                    if head.split("#")[0].strip() not in ("bash tools/setup.sh", "bash tools/setup.sh --tests"):
                        fail("%s: unknown set-up line `%s`" % (page, cmd))
                    if "--tests" in head and rest and rest not in ci:
                        fail("%s: the test command `%s` is not the one .ci/run runs" % (page, rest))
                    if "bash tools/setup.sh --tests" not in ci:
                        fail(".ci/run does not run `bash tools/setup.sh --tests`")
                    checked += 1
                    if rest and "--tests" not in head:
                        run_shell(rest, log)
                        ran += 1
                    continue
                run_shell(cmd, log)
                ran += 1
    # Output the pages quote: the main job's last line, up to the timing.
    main_job = next((o for c, rc, o in log if "ucs --out out/ucs" in c), "")
    for page, lines in outputs:
        for line in lines:
            want = line.split(" in ...")[0].strip()
            if want not in main_job:
                fail("%s quotes `%s`; the main job printed: %s" % (page, want, main_job[-400:]))
    for page, code in pythons:
        r = subprocess.run([sys.executable, "-c", code], cwd=WORK, capture_output=True, text=True)
        if r.returncode != 0:
            fail("%s: its python block failed: %s" % (page, r.stderr[-600:]))
        ran += 1
    figures()
    print("doc commands: %d run, %d checked against .ci/run, %d not run (git clone); %d failures" %
          (ran, checked, skipped, len(failures)))
    sys.exit(1 if failures else 0)


def summary(name):
    with open(os.path.join(WORK, name, "summary.json")) as fh:
        return json.load(fh)


def figures():
    """Every figure the tutorial and README quote, against the runs above."""
    tut = open(os.path.join(ROOT, "docs/tutorial.md")).read()
    readme = open(os.path.join(ROOT, "README.md")).read()
    main = summary("out/ucs")
    steps = [summary("step%d" % k) for k in range(3)]
    seeds = [steps[2]["peak_stress_pa"] / 1e6] + [summary(s)["peak_stress_pa"] / 1e6 for s in ("seed2", "seed3")]
    mean = sum(seeds) / 3
    se = (sum((v - mean) ** 2 for v in seeds) / 2) ** 0.5 / 3 ** 0.5

    def expect(text, pattern, value, fmt, page="docs/tutorial.md"):
        m = re.search(pattern, text, re.S)
        if not m:
            fail("%s: no longer says %r (this test and the page must change together)" % (page, pattern))
            return
        if m.group(1) != fmt % value:
            fail("%s quotes %s where the run gives %s (%r)" % (page, m.group(1), fmt % value, pattern))

    for text, page in ((tut, "docs/tutorial.md"), (readme, "README.md")):
        m = re.search(r"\(([\d,]+)\s+discs, Rmin 0\.27 mm\)", text)
        if not m or int(m.group(1).replace(",", "")) != main["n_particles"]:
            fail("%s: the main job's disc count %s against %d" % (page, m and m.group(1), main["n_particles"]))
    expect(tut, r"`peak_stress_pa` ([\d.]+)\)", main["peak_stress_pa"], "%.17g")
    expect(tut, r"`youngs_modulus_pa` ([\d.]+) GPa", main["youngs_modulus_pa"] / 1e9, "%.2f")
    expect(tut, r"`poisson_ratio` ([\d.]+),", main["poisson_ratio"], "%.3f")
    expect(tut, r"the platens' stress gives\s+([\d.]+) GPa", main["youngs_modulus_platen_stress_pa"] / 1e9, "%.2f")
    expect(tut, r"\((\d+) tensile, \d+ shear\)", main["cracks_tensile"], "%d")
    expect(tut, r"\(\d+ tensile, (\d+) shear\)", main["cracks_shear"], "%d")
    for k, s in enumerate(steps):
        row = r"\| step%d:[^|]*\|[^|]*\| ([\d.]+) \|" % k
        expect(tut, row, s["peak_stress_pa"] / 1e6, "%.2f")
        expect(tut, r"\| step%d:[^|]*\|[^|]*\| [\d.]+ \| ([\d.]+) \|" % k, s["youngs_modulus_pa"] / 1e9, "%.2f")
    expect(tut, r"scaled by 60 / ([\d.]+)", steps[0]["peak_stress_pa"] / 1e6, "%.2f")
    expect(tut, r"scaled again by 60 / ([\d.]+)", steps[1]["peak_stress_pa"] / 1e6, "%.2f")
    expect(tut, r"\(12 x 24 mm,\s+(\d+) discs", steps[0]["n_particles"], "%d")
    for k, before in enumerate(("", r"[\d.]+, ", r"[\d.]+, [\d.]+ and ")):
        expect(tut, r"Seeds 1, 2 and 3 give " + before + r"([\d.]+)", seeds[k], "%.2f")
    expect(tut, r"a mean of ([\d.]+) MPa", mean, "%.2f")
    expect(tut, r"standard\s+error of ([\d.]+) MPa", se, "%.2f")


if __name__ == "__main__":
    main()
