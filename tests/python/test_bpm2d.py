"""The Python module (import bpm2d): the README's examples as written, numpy views that
are views, a UCS equal bit for bit to the command's, and external forces against
Newton's law. Run by ctest with Debian's python3 and pytest."""
import json
import math
import os
import pathlib
import re
import subprocess
import sys

import numpy as np
import pytest

import bpm2d

ROOT = pathlib.Path(__file__).resolve().parents[2]


def readme_block(marker):
    """The ```python block of README.md that follows the line holding `marker`."""
    text = (ROOT / "README.md").read_text()
    at = text.index(marker)
    match = re.search(r"```python\n(.*?)```", text[at:], re.S)
    return match.group(1)


def test_the_readme_five_line_run():
    code = readme_block("five lines")
    assert len(code.strip().splitlines()) == 5
    scope = {}
    exec(code, scope)
    result = scope["result"]
    assert result["completed"] and result["peak_stress_pa"] > 1e6
    assert result["n_bonds_broken"] > 0
    assert len(result["history"]["stress"]) > 10


def test_column_arrays_are_views_not_copies():
    sim = bpm2d.Simulation(threads=2, seed=3)
    sim.build_specimen(width=0.004, height=0.008)
    sim.add_wall("floor", -1, 0.0, 1, 0.0, vy=0.5)
    x = sim.column("x")
    vy = sim.column("vy")
    address = x.__array_interface__["data"][0]
    before = x.copy()
    sim.step(300)
    again = sim.column("x")
    assert again.__array_interface__["data"][0] == address  # the same memory after a step
    assert np.shares_memory(x, again)
    assert not np.array_equal(x, before)  # and the old array sees the new values
    assert np.array_equal(x, again)
    assert not x.flags.writeable  # the engine's own state is read-only
    with pytest.raises(ValueError):
        vy[0] = 1.0
    ids = sim.ids
    assert len(ids) == sim.n_particles and len(np.unique(ids)) == len(ids)


def test_ucs_from_python_equals_the_command_bit_for_bit(tmp_path):
    cli = os.environ.get("BPM2D_CLI")
    if not cli:
        pytest.skip("BPM2D_CLI not set (ctest sets it)")
    out_cli, out_py = tmp_path / "cli", tmp_path / "py"
    subprocess.run([cli, "ucs", "--width", "6", "--height", "12", "--seed", "2", "--threads", "2",
                    "--out", str(out_cli), "--no-pictures", "--quiet"], check=True)
    from_cli = json.loads((out_cli / "summary.json").read_text())
    from_py = bpm2d.ucs(width=6, height=12, seed=2, threads=2, out=str(out_py))
    assert from_py.pop("exit_code") == 0
    timing = {"wall_time_s", "particle_steps_per_s", "genesis_seconds"}
    assert set(from_py) == set(from_cli)
    for key in from_cli:
        if key not in timing:
            assert from_py[key] == from_cli[key], key
    assert from_cli["status"] == "completed" and from_cli["peak_stress_pa"] > 1e6


def test_a_free_disc_under_a_constant_external_force_follows_newton():
    dt, force, steps = 1e-7, 0.3, 4000
    sim = bpm2d.Simulation(damping=0, fixed_timestep=dt)
    sim.add_material(bpm2d.table1_concrete())
    ids = sim.add_discs(x=[0.0], y=[0.0], radius=[1e-3])
    sim.set_external_forces(ids, [force], [0.0])
    sim.step(steps)
    mass = 3000 * math.pi * 1e-3 ** 2 * 1.0
    t = sim.time
    x = sim.disc(ids[0])["x"]
    # Leapfrog from rest: v(n + 1/2) = (n + 1) F dt / m, so x(n) = F dt^2 n (n + 1) / (2 m)
    assert x == pytest.approx(force * dt * dt * steps * (steps + 1) / (2 * mass), rel=1e-12)
    assert x == pytest.approx(force * t * t / (2 * mass), rel=2.0 / steps)  # x = F t^2 / 2m
    assert sim.disc(ids[0])["vx"] == pytest.approx(force * t / mass, rel=1e-12)


def test_the_readme_coupling_loop():
    code = readme_block("coupling loop")
    assert len(code.strip().splitlines()) <= 10
    scope = {}
    exec(code, scope)
    sim, ids, drag = scope["sim"], scope["ids"], scope["drag"]
    mass = 3000 * math.pi * 1e-3 ** 2
    # A drag updated every 100 steps decays the speed as exp(-c t / m), to a sampling error.
    assert sim.disc(ids[0])["vx"] == pytest.approx(math.exp(-drag * sim.time / mass), rel=2e-3)


def test_bad_input_raises_with_the_field_named():
    with pytest.raises(ValueError, match="radius = -1"):
        bpm2d.Simulation().add_discs(x=[0.0], y=[0.0], radius=[-1.0])
    with pytest.raises(ValueError, match="no such column"):
        sim = bpm2d.Simulation()
        sim.add_material(bpm2d.table1_concrete())
        sim.add_discs(x=[0.0], y=[0.0], radius=[1e-3])
        sim.column("no_such")
    with pytest.raises(ValueError, match="is not a material parameter"):
        bpm2d.Material(no_such=1)
    with pytest.raises(ValueError, match="not a setting"):
        bpm2d.Simulation(steps=3)
    with pytest.raises(ValueError, match="loading"):
        sim = bpm2d.Simulation(threads=1, seed=3)
        sim.build_specimen(width=0.003, height=0.006)
        bpm2d.run_ucs(sim, loading="fast")


def test_loading_modes_from_python(tmp_path):
    fast = bpm2d.ucs(width=3, height=6, seed=2, threads=1, out=str(tmp_path / "q"), loading="quasi_static")
    paper = bpm2d.ucs(width=3, height=6, seed=2, threads=1, out=str(tmp_path / "c"), loading="constant")
    auto = bpm2d.ucs(width=3, height=6, seed=2, threads=1, out=str(tmp_path / "a"))
    assert fast["loading_quasi_static"] == 1 and paper["loading_quasi_static"] == 0
    assert "fast_phase_end_strain" not in paper
    assert fast["steps"] < paper["steps"]
    # 40 discs, under auto's 3000: the paper's constant rate, the same run bit for bit.
    assert auto["loading_quasi_static"] == 0 and auto["peak_stress_pa"] == paper["peak_stress_pa"]


def test_biaxial_from_python_and_a_reused_folder(tmp_path):
    # The biaxial shortcut (issue #14) and the output-folder rule (issue #16): a folder that
    # holds a run is refused unless overwrite=True.
    out = str(tmp_path / "bx")
    r = bpm2d.biaxial(width=6, height=12, seed=2, threads=1, confining_stress=2, out=out)
    assert r["exit_code"] == 0 and r["status"] == "completed", r
    assert r["confining_stress_pa"] == 2e6 and r["peak_deviatoric_stress_pa"] > 1e6
    assert isinstance(r["seed"], int) and isinstance(r["n_particles"], int)
    with pytest.raises(Exception, match="holds a previous run"):
        bpm2d.biaxial(width=6, height=12, seed=2, threads=1, confining_stress=2, out=out)
    again = bpm2d.biaxial(width=6, height=12, seed=2, threads=1, confining_stress=2, out=out, overwrite=True)
    assert again["peak_stress_pa"] == r["peak_stress_pa"]


def test_a_clump_from_python_falls_as_one_body():
    # A lopsided three-disc clump under gravity, alone: its centre of mass falls as
    # g t^2 / 2 and it does not turn (gravity acts at the centre of mass).
    sim = bpm2d.Simulation(damping=0, gravity_y=-9.81)
    sim.add_material(bpm2d.table1_concrete())
    k = sim.add_clump(x=[0.0, 0.0015, 0.0004], y=[0.0, 0.0, 0.0012], radius=[0.001, 0.0006, 0.0008])
    sim.add_discs(x=[1.0], y=[1.0], radius=[0.001])  # a free disc far away
    c0 = sim.clump(k)
    assert len(c0["members"]) == 3 and c0["mass"] > 0 and c0["inertia"] > 0
    sim.step(1000)
    c1 = sim.clump(k)
    t = sim.time
    assert abs(c1["vy"] + 9.81 * t) < 1e-9
    assert abs((c1["y"] - c0["y"]) + 0.5 * 9.81 * t * t) < 2e-3 * 0.5 * 9.81 * t * t
    assert c1["omega"] == 0 and c1["x"] == c0["x"]


def test_a_periodic_cell_from_python_holds_the_stress_asked():
    # A periodic specimen, then both axes servo-controlled to 1 MPa: the cell's Love-Weber
    # stress settles on it (docs/physics.md "Periodic cell").
    sim = bpm2d.Simulation(threads=1)
    r = sim.build_specimen(shape="periodic_cell", width=0.006, height=0.006)
    assert r["particles"] > 50 and r["bonds"] > r["particles"]
    c0 = sim.periodic_cell()
    assert c0["on"] and abs(c0["stress_xx"]) < 5e3 and abs(c0["stress_yy"]) < 5e3
    for axis in ("x", "y"):
        sim.set_cell_control(axis, stress=1e6, max_strain_rate=100.0)
    sim.step(20000)
    c = sim.periodic_cell()
    assert abs(c["stress_xx"] / 1e6 - 1) < 1e-2 and abs(c["stress_yy"] / 1e6 - 1) < 1e-2
    assert c["lx"] < c0["lx"] and c["ly"] < c0["ly"]
    with pytest.raises(Exception, match="axis"):
        sim.set_cell_control("z", strain_rate=1.0)


def test_shortcut_errors_name_the_keyword_not_the_flag(tmp_path):
    # Issue #39 item 3: Python's spelling of each value in its messages; a negative size is
    # refused, not read as "the default" (it once ran a 25 x 12 mm specimen).
    with pytest.raises(ValueError, match=re.escape("width=-6: must be > 0 mm")):
        bpm2d.ucs(width=-6, height=12, out=str(tmp_path / "neg"))
    with pytest.raises(ValueError, match=re.escape("velocity=0: must be > 0 m/s")):
        bpm2d.ucs(width=3, height=6, velocity=0, out=str(tmp_path / "v"))
    with pytest.raises(ValueError, match=re.escape("threads=2000: must be at most 1024")):
        bpm2d.ucs(width=3, height=6, threads=2000, out=str(tmp_path / "t"))
    out = str(tmp_path / "twice")
    bpm2d.ucs(width=3, height=6, seed=2, threads=1, out=out)
    with pytest.raises(ValueError) as err:
        bpm2d.ucs(width=3, height=6, seed=2, threads=1, out=out)
    assert ("out = " + out) in str(err.value) and "overwrite=True" in str(err.value), str(err.value)
    assert "--out" not in str(err.value) and "--overwrite" not in str(err.value), str(err.value)


def test_a_python_without_numpy_is_told_at_import(tmp_path):
    # Issue #39 item 8: numpy hidden from the import system; importing bpm2d says what is
    # missing and how to get it, instead of failing later inside a call.
    hide = tmp_path / "hide"
    hide.mkdir()
    (hide / "numpy.py").write_text("raise ImportError('numpy hidden for this test')\n")
    env = dict(os.environ, PYTHONPATH=str(hide) + os.pathsep + os.environ.get("PYTHONPATH", ""))
    r = subprocess.run([sys.executable, "-c", "import bpm2d"], env=env, capture_output=True, text=True)
    assert r.returncode != 0
    assert "bpm2d needs numpy" in r.stderr and "python3-numpy" in r.stderr, r.stderr
