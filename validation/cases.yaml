# Validation cases for validation/report.py.  Paths are relative to the repository root.
# In run and args these are replaced: {armando} the executable (--armando), {config} the
# case file, {out} the case's run folder (REPORT/runs/<name>), {csv} the snapshot found
# with the glob `snapshot` inside {out} (last match in sorted order), {json} and {plot}
# the comparison outputs (REPORT/<name>/metrics.json, REPORT/<name>/<name>.png).
cases:
  - name: sod
    description: >
      Liu & Liu (2003) shock tube: 400 particles on [-0.6, 0.6] (ends closed by 40 wall
      particles), rho 1 / 0.25, p 1 / 0.1795, gamma 1.4, dt 0.005, 40 steps (t = 0.2),
      signal-velocity viscosity; exact Riemann solution (Toro ch. 4).
    config: configs/sod.yaml
    run: ["{armando}", "run", "{config}", "--output", "{out}", "--overwrite"]
    snapshot: "*_000040.csv"        # step 40 = t 0.2, whatever the case is called
    compare: validation/sod/compare_sod.py
    args: ["{csv}", "--t", "0.2", "--max-mean-rho-error", "1.2e-2",
           "--json", "{json}", "--plot", "{plot}", "--case", "sod"]

  - name: sedov2d
    description: >
      Cylindrical Sedov-Taylor blast: E = 1 per unit depth in a uniform gas rho0 = 1,
      gamma 1.4, t = 0.1 (R = 0.3175); shock radius within 5 %.
    config: configs/sedov_2d.yaml
    run: ["{armando}", "run", "{config}", "--output", "{out}", "--overwrite"]
    snapshot: "*.csv"               # the last snapshot (t = 0.1)
    compare: validation/sedov/compare_sedov.py
    args: ["{csv}", "--t", "0.1", "--E", "1.0", "--rho0", "1.0", "--gamma", "1.4", "--dim", "2",
           "--max-shock-radius-error", "0.05",
           "--json", "{json}", "--plot", "{plot}", "--case", "sedov2d"]

  - name: thermal_shock_1d
    description: >
      Planar thermal shock in mercury: a Gaussian deposit (27,800 J/kg, sigma 1 mm = 20 dx)
      at rest splits into two pulses of half the Gamma0 rho0 e amplitude (within 5 %),
      moving at c + u of the isentrope (within 1 %), with u = p/(rho c) (within 5 %).
    config: configs/thermal_shock_1d.yaml
    run: ["{armando}", "run", "{config}", "--output", "{out}"]
    snapshot: "*_001000.csv"
    compare: validation/thermal_shock/compare_thermal_shock.py
    args: ["{out}/thermal_shock_1d_000500.csv", "{csv}", "--t", "5e-6", "1e-5",
           "--json", "{json}", "--plot", "{plot}", "--case", "thermal_shock_1d"]
