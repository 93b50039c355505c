"""VTK's own XML reader opens what `armando convert --to vtu` writes: the .pvd series lists
every step with its time, and each .vtu holds the snapshot's positions and fields exactly.

usage: /usr/bin/python3 test_convert_vtk.py ARMANDO_EXE SOURCE_DIR SCRATCH_DIR"""
import os
import shutil
import subprocess
import sys
import xml.etree.ElementTree as ET

EXE, SOURCE, SCRATCH = sys.argv[1:4]
sys.path.insert(0, os.path.join(SOURCE, "python"))
try:
    import vtk
    from vtk.util.numpy_support import vtk_to_numpy
except ImportError:
    print("SKIP: no vtk module (apt-get install python3-paraview or python3-vtk9)")
    sys.exit(0)
import numpy as np  # noqa: E402

from armando import snapshots  # noqa: E402

shutil.rmtree(SCRATCH, ignore_errors=True)
os.makedirs(SCRATCH)
case = os.path.join(SCRATCH, "gas.yaml")
with open(case, "w") as fh:
    fh.write("""name: gas
dimension: 2
kernel: cubic_spline
density: continuity
time: {dt: 1.0e-4, steps: 4}
materials:
  gas: {eos: ideal_gas, gamma: 1.4}
particles:
  - {shape: box, min: [0, 0], max: [0.1, 0.05], dx: 0.01, rho: 1.0, e: 2.5, h_factor: 1.3}
terms: [{type: pressure}]
output: {checkpoint: false, writers: [{type: hdf5, every: 2}]}
""")
env = dict(os.environ, OMP_NUM_THREADS="1")
run = os.path.join(SCRATCH, "run")
subprocess.run([EXE, "run", case, "--output", run, "--quiet"], check=True, env=env)
vtu_dir = os.path.join(SCRATCH, "vtu")
subprocess.run([EXE, "convert", run, "--to", "vtu", "-o", vtu_dir], check=True, env=env)

sets = ET.parse(os.path.join(vtu_dir, "gas.pvd")).getroot().findall(".//DataSet")
assert [d.get("file") for d in sets] == ["gas_000000.vtu", "gas_000002.vtu", "gas_000004.vtu"]
for d in sets:
    step = int(d.get("file")[4:10])
    snap = snapshots.load(os.path.join(run, "gas_%06d.h5" % step))
    assert float(d.get("timestep")) == snap.time, (d.get("timestep"), snap.time)
    reader = vtk.vtkXMLUnstructuredGridReader()
    reader.SetFileName(os.path.join(vtu_dir, d.get("file")))
    reader.Update()
    grid = reader.GetOutput()
    assert grid.GetNumberOfPoints() == len(snap) == grid.GetNumberOfCells()
    pts = vtk_to_numpy(grid.GetPoints().GetData())
    np.testing.assert_array_equal(pts[:, :2], snap["position"])
    for name in ("rho", "p", "e", "m", "h", "id"):
        np.testing.assert_array_equal(vtk_to_numpy(grid.GetPointData().GetArray(name)),
                                      snap[name].astype(float), name)
    vel = vtk_to_numpy(grid.GetPointData().GetArray("velocity"))
    np.testing.assert_array_equal(vel[:, :2], snap["velocity"])
print("ok: %d VTU snapshots read by VTK %s" % (len(sets), vtk.vtkVersion.GetVTKVersion()))
