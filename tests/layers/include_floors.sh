#!/usr/bin/env bash
# The floors of the build (docs/engine-design.md "Floors"): every include in every header
# and source of a floor names only that floor or one below it. Prints the edges that run
# upward and exits 1 when there is one. (cmake/LayerCheck.cmake also compiles each
# floor's headers alone against what it may see; this covers the sources too.)
# Usage: include_floors.sh SOURCE_DIR
set -euo pipefail
cd "$1"
exec python3 - <<'PY'
import os, re, sys
# What each folder may include (besides itself and the system).
base = {"kernels": set()}
base["engine"] = {"kernels"}
base["engine/io"] = {"kernels", "engine"}
base["specimens"] = {"kernels", "engine"}
base["tools/scene"] = {"kernels", "engine", "engine/io", "specimens"}
faces = {"kernels", "engine", "engine/io", "specimens", "tools/scene"}
for face in ("tools/bpm2d", "tools/capi", "tools/python"):
    base[face] = faces
base["bench"] = {"kernels", "engine", "engine/io", "specimens"}
folders = sorted(base, key=len, reverse=True)

def folder_of(path):
    for f in folders:
        if path == f or path.startswith(f + "/"):
            return f
    return None

include = re.compile(r'^\s*#\s*include\s+"([^"]+)"')
edges = checked = 0
bad = []
for top in ("kernels", "engine", "specimens", "tools", "bench"):
    for root, _, files in os.walk(top):
        for name in files:
            if not name.endswith((".hpp", ".cpp", ".h", ".cu")):
                continue
            path = os.path.join(root, name)
            own = folder_of(os.path.dirname(path))
            if own is None:
                continue
            checked += 1
            for line in open(path, encoding="utf-8", errors="replace"):
                m = include.match(line)
                if not m:
                    continue
                target = m.group(1)
                if "/" not in target:  # the same folder
                    continue
                target = os.path.normpath(os.path.join(os.path.dirname(path), target)) if target.startswith("..") else target
                to = folder_of(os.path.dirname(target))
                if to is None or to == own:
                    continue
                edges += 1
                if to not in base[own]:
                    bad.append(f"{path}: includes {target} ({to} is not below {own})")
print(f"include_floors: {checked} files, {edges} includes across folders, {len(bad)} upward")
for b in bad:
    print("  " + b)
sys.exit(1 if bad else 0)
PY
