"""scripts/render.py writes a PNG of a snapshot's field without a display (DISPLAY unset):
a real PNG (signature, size) whose picture is not blank, and bad input exits 2 naming the
valid fields (or asking for a wider slice when the slice holds no particle).

usage: /usr/bin/python3 test_render.py ARMANDO_EXE SOURCE_DIR SCRATCH_DIR"""
import os
import shutil
import subprocess
import sys

EXE, SOURCE, SCRATCH = sys.argv[1:4]
try:
    import matplotlib  # noqa: F401
except ImportError:
    print("SKIP: matplotlib is not installed (apt-get install python3-matplotlib)")
    sys.exit(0)

shutil.rmtree(SCRATCH, ignore_errors=True)
os.makedirs(SCRATCH)
case = os.path.join(SCRATCH, "blob.yaml")
with open(case, "w") as fh:
    fh.write("""name: blob
dimension: 3
kernel: cubic_spline
density: continuity
time: {dt: 1.0e-4, steps: 2}
materials:
  gas: {eos: ideal_gas, gamma: 1.4}
particles:
  - {shape: sphere, centre: [0, 0, 0], radius: 0.05, dx: 0.01, rho: 1.0, e: 2.5, h_factor: 1.3}
terms: [{type: pressure}]
output: {checkpoint: false, writers: [{type: hdf5, every: 2}]}
""")
env = {k: v for k, v in os.environ.items() if k not in ("DISPLAY", "WAYLAND_DISPLAY")}
env["OMP_NUM_THREADS"] = "1"
out = os.path.join(SCRATCH, "out")
subprocess.run([EXE, "run", case, "--output", out, "--quiet"], check=True, env=env)
render = [sys.executable, os.path.join(SOURCE, "scripts", "render.py")]
png = os.path.join(SCRATCH, "blob.png")
subprocess.run(render + [os.path.join(out, "blob_000002.h5"), "--field", "p", "-o", png],
               check=True, env=env)
with open(png, "rb") as fh:
    data = fh.read()
assert data[:8] == b"\x89PNG\r\n\x1a\n", "not a PNG"
assert len(data) > 5000, "PNG of %d bytes" % len(data)
import matplotlib.image as mpimg  # noqa: E402

img = mpimg.imread(png)
assert img.shape[0] == 400 and img.shape[1] == 600, img.shape
assert img[..., :3].std() > 0.05, "blank picture"

bad = subprocess.run(render + [os.path.join(out, "blob_000002.h5"), "--field", "rhoo", "-o", png],
                     env=env, capture_output=True, text=True)
assert bad.returncode == 2, bad.returncode
assert "rho" in bad.stderr and "fields:" in bad.stderr, bad.stderr
# A slice that holds no particle is refused, not drawn as an empty picture.
empty = subprocess.run(render + [os.path.join(out, "blob_000002.h5"), "--slice", "1e-9", "-o",
                                 os.path.join(SCRATCH, "empty.png")],
                       env=env, capture_output=True, text=True)
assert empty.returncode == 2, empty.returncode
assert "widen the slice" in empty.stderr, empty.stderr
assert not os.path.exists(os.path.join(SCRATCH, "empty.png"))
print("ok: %s, %d bytes" % (png, len(data)))
