"""Opens a run's outputs with ParaView's own readers (issue #17): run.xmf through the
Xdmf3 readers (Xdmf3ReaderS, Xdmf3ReaderT) and the legacy XDMF reader, the one-block files
run_discs.xmf, run_walls.xmf and run_cracks.xmf through Xdmf3ReaderS, and the binary
VTP series (series.pvd and one discs_*.vtp); checks point counts, the time steps, the
velocity vector, the walls and the cracks against run.h5.

    /usr/bin/python3 tests/paraview/open_outputs.py OUTDIR   (a run with --vtp)
"""
import glob, os, sys

import h5py
import numpy as np
from paraview import servermanager
from paraview.simple import PVDReader, UpdatePipeline, XMLPolyDataReader, Xdmf3ReaderS, Xdmf3ReaderT, XDMFReader
from vtk.numpy_interface import dataset_adapter as dsa
from vtkmodules.vtkCommonDataModel import vtkCompositeDataSet


def blocks(data):
    """The leaf datasets of a reader's output, in order (a multiblock: discs, walls, cracks)."""
    if not data.IsA("vtkCompositeDataSet"):
        return [data]
    out, it = [], data.NewIterator()
    it.InitTraversal()
    while not it.IsDoneWithTraversal():
        out.append(it.GetCurrentDataObject())
        it.GoToNextItem()
    return out


def block_names(data):
    """The names a multiblock gives its leaves (None where it gives none)."""
    if not data.IsA("vtkMultiBlockDataSet"):
        return [None]
    names = []
    for i in range(data.GetNumberOfBlocks()):
        meta = data.GetMetaData(i) if data.HasMetaData(i) else None
        names.append(meta.Get(vtkCompositeDataSet.NAME()) if meta is not None and meta.Has(vtkCompositeDataSet.NAME()) else None)
    return names


def array(block, where, name):
    data = dsa.WrapDataObject(block)
    return np.asarray((data.PointData if where == "point" else data.CellData)[name])


def main():
    out = sys.argv[1]
    xmf = os.path.join(out, "run.xmf")
    with h5py.File(os.path.join(out, "run.h5"), "r") as f:
        names = sorted(k for k in f["frames"].keys())
        times = [float(f["frames"][k].attrs["time"]) for k in names]
        last = f["frames"][names[-1]]
        n = len(last["x"])
        x_last = np.stack([last["x"][:], last["y"][:]], axis=1)
        v_last = np.stack([last["vx"][:], last["vy"][:], np.zeros(n)], axis=1)
        walls = len(last["walls"]["x0"])
        wall_force = np.stack([last["walls"]["force_x"][:], last["walls"]["force_y"][:]], axis=1)
        cracks = int(last.attrs["n_cracks"])
        crack_type = f["cracks"]["type"][:cracks]
    assert walls == 2 and cracks > 0, (walls, cracks)
    readers = {"Xdmf3ReaderS": lambda: Xdmf3ReaderS(FileName=[xmf]),
               "Xdmf3ReaderT": lambda: Xdmf3ReaderT(FileName=[xmf]),
               "XDMFReader (legacy)": lambda: XDMFReader(FileNames=[xmf])}
    for label, make in readers.items():
        r = make()
        steps = list(r.TimestepValues)
        assert len(steps) == len(times) and np.allclose(steps, times, rtol=1e-12), (label, steps[:3], times[:3])
        UpdatePipeline(time=steps[-1], proxy=r)
        data = servermanager.Fetch(r)
        if label != "Xdmf3ReaderS":
            # Named as in run.xmf; the Xdmf3 reader numbers a name repeated over time (discs[39]).
            names = [n.split("[")[0] if n else n for n in block_names(data)]
            assert names == ["discs", "walls", "cracks"], (label, block_names(data))
        discs, wall_grid, crack_grid = blocks(data)
        points = dsa.WrapDataObject(discs).Points
        assert points.shape == (n, 3), (label, points.shape, n)
        assert np.array_equal(points[:, :2], x_last) and np.all(points[:, 2] == 0), label
        v = array(discs, "point", "velocity")
        assert v.shape == (n, 3) and np.array_equal(v, v_last), (label, v.shape)
        assert wall_grid.GetNumberOfCells() == walls and wall_grid.GetNumberOfPoints() == 2 * walls, label
        assert np.array_equal(array(wall_grid, "cell", "force")[:, :2], wall_force), label
        assert crack_grid.GetNumberOfCells() == cracks, (label, crack_grid.GetNumberOfCells(), cracks)
        assert np.array_equal(array(crack_grid, "cell", "type"), crack_type), label
        print("%s: %d time steps; discs %d points, velocity (%d, 3) equal to run.h5; %d walls with their force; "
              "%d cracks with their type" % (label, len(steps), n, len(v), walls, cracks))

    # Xdmf3ReaderS flattens any file into unnamed pieces: each block has a file of its own,
    # read as one dataset over the frames that hold it.
    expect = {"discs": (len(times), n, None), "walls": (len(times) - first_with(f_walls(out)), 2 * walls, walls),
              "cracks": (len(times) - first_with(f_cracks(out)), 2 * cracks, cracks)}
    for block, (n_steps, n_points, n_cells) in expect.items():
        r = Xdmf3ReaderS(FileName=[os.path.join(out, "run_%s.xmf" % block)])
        steps = list(r.TimestepValues)
        assert len(steps) == n_steps and np.allclose(steps, times[len(times) - n_steps:], rtol=1e-12), (block, len(steps), n_steps)
        UpdatePipeline(time=steps[-1], proxy=r)
        data = servermanager.Fetch(r)
        assert data.IsA("vtkUnstructuredGrid"), (block, data.GetClassName())
        assert data.GetNumberOfPoints() == n_points, (block, data.GetNumberOfPoints(), n_points)
        if n_cells is not None:
            assert data.GetNumberOfCells() == n_cells, (block, data.GetNumberOfCells(), n_cells)
        print("Xdmf3ReaderS run_%s.xmf: one dataset, %d time steps, %d points at the last" % (block, n_steps, n_points))

    pvd = PVDReader(FileName=os.path.join(out, "series.pvd"))
    steps = list(pvd.TimestepValues)
    assert len(steps) == len(times) and np.allclose(steps, times, rtol=1e-12), ("series.pvd", steps[:3], times[:3])
    vtps = sorted(glob.glob(os.path.join(out, "discs_*.vtp")))
    with open(vtps[-1], "rb") as fh:
        head = fh.read(2000)
    assert b'format="appended"' in head and b'encoding="raw"' in fh_tail(vtps[-1]), "the VTP is not binary appended"
    vtp = XMLPolyDataReader(FileName=[vtps[-1]])
    UpdatePipeline(proxy=vtp)
    data = servermanager.Fetch(vtp)
    points = dsa.WrapDataObject(data).Points
    assert points.shape == (n, 3) and np.array_equal(points[:, :2], x_last), ("vtp", points.shape)
    v = array(data, "point", "velocity")
    assert np.array_equal(v, v_last), "vtp velocity"
    assert data.GetNumberOfVerts() == n, "vtp vertices"
    print("series.pvd: %d time steps; %s (binary appended): %d points, velocity (%d, 3) equal to run.h5"
          % (len(steps), os.path.basename(vtps[-1]), n, len(v)))


def f_walls(out):
    with h5py.File(os.path.join(out, "run.h5"), "r") as f:
        return [len(f["frames"][k]["walls"]["x0"]) if "walls" in f["frames"][k] else 0 for k in sorted(f["frames"].keys())]


def f_cracks(out):
    with h5py.File(os.path.join(out, "run.h5"), "r") as f:
        return [int(f["frames"][k].attrs["n_cracks"]) for k in sorted(f["frames"].keys())]


def first_with(counts):
    """Index of the first frame with a non-zero count."""
    return next(i for i, c in enumerate(counts) if c > 0)


def fh_tail(path):
    with open(path, "rb") as fh:
        data = fh.read()
    return data[data.find(b"<AppendedData"):][:64]


if __name__ == "__main__":
    main()
