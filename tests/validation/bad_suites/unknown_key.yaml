# A suite whose second case misspells a key (line 13): armando validate must refuse it
# with exit 2, the file, the line, the key and the valid keys.
cases:
  - name: sod
    config: configs/sod.yaml
    snapshot: "*_000040.csv"
    compare: validation/sod/compare_sod.py
    args: ["{csv}", "--json", "{json}"]
    tolerance: "a test"
  - name: sod_again
    config: configs/sod.yaml
    snapshot: "*_000040.csv"
    comparison: validation/sod/compare_sod.py
    args: ["{csv}", "--json", "{json}"]
    tolerance: "a test"
