"""Read an XDMF time series with ParaView (pvpython) and print what it holds as JSON.

Usage: pvpython --force-offscreen-rendering read_xdmf.py XDMF_FILE
Output: {"reader", "times", "snapshots": [{"time", "n_points", "n_cells", "points", "arrays"}]}
"""
import json
import os
import sys

from paraview.simple import OpenDataFile, servermanager
from vtkmodules.util.numpy_support import vtk_to_numpy


def first_dataset(d):
    while d.IsA("vtkMultiBlockDataSet"):
        d = d.GetBlock(0)
    return d


def main(path):
    path = os.path.abspath(path)  # the reader resolves HDF5 names against the XDMF's folder
    r = OpenDataFile(path)
    if r is None:
        raise SystemExit("ParaView cannot open %s" % path)
    times = list(r.TimestepValues) if r.TimestepValues else []
    out = {"reader": r.GetXMLName(), "times": times, "snapshots": []}
    for t in times:
        r.UpdatePipeline(t)
        d = first_dataset(servermanager.Fetch(r))
        pd = d.GetPointData()
        arrays = {}
        for i in range(pd.GetNumberOfArrays()):
            a = pd.GetArray(i)
            arrays[a.GetName()] = vtk_to_numpy(a).tolist()
        out["snapshots"].append({
            "time": t,
            "n_points": d.GetNumberOfPoints(),
            "n_cells": d.GetNumberOfCells(),
            "points": vtk_to_numpy(d.GetPoints().GetData()).tolist() if d.GetNumberOfPoints() else [],
            "arrays": arrays,
        })
    json.dump(out, sys.stdout)


if __name__ == "__main__":
    main(sys.argv[1])
