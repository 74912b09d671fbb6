"""Opens a run's outputs with ParaView's own readers (issue #17): run.xmf through the
Xdmf3 readers (Xdmf3ReaderS, Xdmf3ReaderT) and the legacy XDMF reader, and checks point
counts, time steps and the velocity vector against run.h5.

    /usr/bin/python3 tests/paraview/open_outputs.py OUTDIR
"""
import os, sys

import h5py
import numpy as np
from paraview import servermanager
from paraview.simple import UpdatePipeline, Xdmf3ReaderS, Xdmf3ReaderT, XDMFReader
from vtk.numpy_interface import dataset_adapter as dsa


def main():
    out = sys.argv[1]
    xmf = os.path.join(out, "run.xmf")
    with h5py.File(os.path.join(out, "run.h5"), "r") as f:
        names = sorted(f["frames"].keys())
        n = [len(f["frames"][k]["x"]) for k in names]
        times = [float(f["frames"][k].attrs["time"]) for k in names]
        last = f["frames"][names[-1]]
        v_last = np.stack([last["vx"][:], last["vy"][:], np.zeros(len(last["vx"]))], axis=1)
        x_last = np.stack([last["x"][:], last["y"][:]], axis=1)
    readers = {"Xdmf3ReaderS": lambda: Xdmf3ReaderS(FileName=[xmf]),
               "Xdmf3ReaderT": lambda: Xdmf3ReaderT(FileName=[xmf]),
               "XDMFReader (legacy)": lambda: XDMFReader(FileNames=[xmf])}
    for label, make in readers.items():
        r = make()
        steps = list(r.TimestepValues)
        assert len(steps) == len(times) and np.allclose(steps, times, rtol=1e-5), (label, steps[:3], times[:3])
        UpdatePipeline(time=steps[-1], proxy=r)
        data = dsa.WrapDataObject(servermanager.Fetch(r))
        points = np.asarray(data.Points)
        if points.ndim != 2:  # a composite dataset: its one block
            points = np.concatenate([np.asarray(p) for p in data.Points.Arrays])
        assert points.shape == (n[-1], 3), (label, points.shape, n[-1])
        assert np.allclose(points[:, :2], x_last) and np.all(points[:, 2] == 0), label
        v = np.asarray(data.PointData["velocity"])
        if v.ndim != 2:
            v = np.concatenate([np.asarray(a) for a in data.PointData["velocity"].Arrays])
        assert v.shape == (n[-1], 3) and np.allclose(v, v_last), (label, v.shape)
        print("%s: %d time steps, %d points, velocity (%d, 3) as in run.h5" % (label, len(steps), n[-1], len(v)))


if __name__ == "__main__":
    main()
