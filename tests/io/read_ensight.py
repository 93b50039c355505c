"""Read an EnSight Gold case with VTK's own reader and print what it holds as JSON.

Usage: /usr/bin/python3 read_ensight.py CASE_FILE
Output: {"times": [...], "snapshots": [{"time", "n_points", "n_cells", "points", "arrays"}]}
where arrays maps each point-data array name to its values (lists of tuples for vectors).
"""
import json
import sys

from vtkmodules.vtkIOEnSight import vtkGenericEnSightReader
from vtkmodules.util.numpy_support import vtk_to_numpy


def main(path):
    r = vtkGenericEnSightReader()
    r.SetCaseFileName(path)
    r.ReadAllVariablesOn()
    r.UpdateInformation()
    if not r.CanReadFile(path):
        raise SystemExit("VTK cannot read %s" % path)
    times = r.GetTimeSets().GetItem(0)
    values = [times.GetValue(i) for i in range(times.GetNumberOfTuples())]
    out = {"times": values, "snapshots": []}
    for t in values:
        r.SetTimeValue(t)
        r.Update()
        mb = r.GetOutput()
        if mb.GetNumberOfBlocks() != 1:
            raise SystemExit("expected one part, got %d" % mb.GetNumberOfBlocks())
        d = mb.GetBlock(0)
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
