# A suite naming a case file that does not exist (line 5).
cases:
  - name: sod
    description: the config path is wrong
    config: configs/no_such_case.yaml
    snapshot: "*_000040.csv"
    compare: validation/sod/compare_sod.py
    args: ["{csv}", "--json", "{json}"]
    tolerance: "a test"
