#!/usr/bin/python3
"""Run (or collect) the validation cases and write an HTML + Markdown report.

    report.py --cases validation/cases.yaml --out report/ [--armando build/bin/armando]

With --armando, each case whose config exists is run with its `run` command into
REPORT/runs/<name>/ (unless --no-run); without it, snapshots already in REPORT/runs/<name>/
(or --runs DIR/<name>/) are compared.  A case with no snapshot is reported "not run".
Writes REPORT/index.html (plots embedded), REPORT/index.md and REPORT/summary.json.
Exit status: 0 when no case that ran failed (1 otherwise; with --strict, "not run"
and errors count as failures too)."""
import argparse
import base64
import glob
import html
import json
import os
import subprocess
import sys
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def load_cases(path):
    with open(path) as fh:
        text = fh.read()
    if path.endswith(".json"):
        doc = json.loads(text)
    else:
        try:
            import yaml
        except ImportError:
            sys.exit("report: error: PyYAML is not available; give the case list as JSON")
        doc = yaml.safe_load(text)
    cases = doc.get("cases") if isinstance(doc, dict) else doc
    if not isinstance(cases, list):
        sys.exit("report: error: %s: expected a list under 'cases'" % path)
    for i, c in enumerate(cases):
        for key in ("name", "compare", "args", "snapshot"):
            if key not in c:
                sys.exit("report: error: %s: case %d lacks '%s'" % (path, i + 1, key))
    return cases


def subst(items, values):
    return [str(s).format(**values) for s in items]


def rel_root(p):
    return p if os.path.isabs(p) else os.path.join(ROOT, p)


def tail(text, n=25):
    return "\n".join(text.splitlines()[-n:])


def run_case(case, a, out_dir):
    name = case["name"]
    runs = os.path.join(os.path.abspath(a.runs) if a.runs else os.path.join(out_dir, "runs"), name)
    res_dir = os.path.join(out_dir, name)
    config = rel_root(case["config"]) if case.get("config") else ""
    values = {"armando": os.path.abspath(a.armando) if a.armando else "", "config": config,
              "out": runs, "root": ROOT, "json": os.path.join(res_dir, "metrics.json"),
              "plot": os.path.join(res_dir, name + ".png"), "csv": ""}
    rec = {"name": name, "description": " ".join(str(case.get("description", "")).split()),
           "status": "not run", "reason": "", "checks": [], "metrics": {}, "plots": [],
           "log": ""}

    if a.armando and not a.no_run and case.get("run"):
        if not config or not os.path.exists(config):
            rec["reason"] = "config %s does not exist" % case.get("config")
        elif not os.path.exists(values["armando"]):
            rec["reason"] = "armando executable %s does not exist" % a.armando
        else:
            os.makedirs(runs, exist_ok=True)
            cmd = subst(case["run"], values)
            t0 = time.time()
            try:
                proc = subprocess.run(cmd, cwd=ROOT, capture_output=True, text=True, timeout=a.timeout)
                rc, log = proc.returncode, proc.stdout + proc.stderr
            except subprocess.TimeoutExpired as exc:
                rc, log = "timeout", "timed out after %ss\n%s" % (a.timeout, exc.stdout or "")
            rec["run_seconds"] = round(time.time() - t0, 2)
            rec["run_command"] = " ".join(cmd)
            with open(os.path.join(runs, "armando.log"), "w") as fh:
                fh.write(log if isinstance(log, str) else str(log))
            if rc != 0:
                rec.update(status="run failed", reason="armando exit status %s" % rc, log=tail(log))
                return rec
    matches = sorted(glob.glob(os.path.join(runs, case["snapshot"])))
    if not matches:
        if not rec["reason"]:
            rec["reason"] = "no snapshot %s in %s%s" % (case["snapshot"], runs,
                                                       "" if a.armando else " (no --armando given)")
        return rec
    rec["reason"] = ""
    values["csv"] = matches[-1]
    os.makedirs(res_dir, exist_ok=True)
    if os.path.exists(values["json"]):
        os.remove(values["json"])
    cmd = [sys.executable, rel_root(case["compare"])] + subst(case["args"], values)
    rec["compare_command"] = " ".join(cmd)
    proc = subprocess.run(cmd, cwd=ROOT, capture_output=True, text=True)
    rec["log"] = tail(proc.stdout + proc.stderr)
    if not os.path.exists(values["json"]):
        rec.update(status="error", reason="comparison exit status %d, no metrics written" % proc.returncode)
        return rec
    with open(values["json"]) as fh:
        doc = json.load(fh)
    rec["checks"], rec["metrics"] = doc.get("checks", []), doc.get("metrics", {})
    rec["plots"] = [os.path.normpath(os.path.join(res_dir, p)) for p in doc.get("plots", [])]
    rec["snapshot"] = values["csv"]
    rec["status"] = "pass" if doc.get("pass") and proc.returncode == 0 else "fail"
    if proc.returncode not in (0, 1):
        rec.update(status="error", reason="comparison exit status %d" % proc.returncode)
    return rec


def fmt(v):
    if v is None:
        return "-"
    if isinstance(v, float):
        return "%.4g" % v
    return str(v)


def write_reports(records, out_dir, cases_path):
    stamp = time.strftime("%Y-%m-%d %H:%M:%S")
    # Markdown
    md = ["# armando validation report", "", "Generated %s from `%s`." % (stamp, os.path.relpath(cases_path, ROOT)), "",
          "| case | metric | value | tolerance | result |", "|---|---|---|---|---|"]
    for r in records:
        if r["checks"]:
            for c in r["checks"]:
                md.append("| %s | %s | %s | %s | %s |" % (r["name"], c["metric"], fmt(c["value"]), fmt(c["tolerance"]),
                                                          "pass" if c["pass"] else "**FAIL**"))
        else:
            md.append("| %s | - | - | - | %s: %s |" % (r["name"], r["status"], r["reason"]))
    for r in records:
        md += ["", "## %s: %s" % (r["name"], r["status"]), "", r["description"], ""]
        if r["metrics"]:
            md += ["| metric | value |", "|---|---|"] + ["| %s | %s |" % (k, fmt(v)) for k, v in r["metrics"].items()]
        for p in r["plots"]:
            md += ["", "![%s](%s)" % (r["name"], os.path.relpath(p, out_dir))]
    with open(os.path.join(out_dir, "index.md"), "w") as fh:
        fh.write("\n".join(md) + "\n")

    # HTML with the plots inlined so the file can be mailed or archived on its own
    colour = {"pass": "#d4edda", "fail": "#f8d7da", "error": "#f8d7da", "run failed": "#f8d7da",
              "not run": "#eeeeee"}
    h = ["<!doctype html><html><head><meta charset='utf-8'><title>armando validation</title>",
         "<style>body{font-family:sans-serif;margin:2em;max-width:1400px}table{border-collapse:collapse}"
         "td,th{border:1px solid #bbb;padding:3px 8px;text-align:left}pre{background:#f5f5f5;padding:6px}"
         "img{max-width:100%}</style></head><body>",
         "<h1>armando validation report</h1><p>Generated %s from <code>%s</code>.</p>"
         % (stamp, html.escape(os.path.relpath(cases_path, ROOT))),
         "<table><tr><th>case</th><th>metric</th><th>value</th><th>tolerance</th><th>result</th></tr>"]
    for r in records:
        if r["checks"]:
            for c in r["checks"]:
                st = "pass" if c["pass"] else "fail"
                h.append("<tr style='background:%s'><td>%s</td><td>%s</td><td>%s</td><td>%s</td><td>%s</td></tr>"
                         % (colour[st], html.escape(r["name"]), html.escape(c["metric"]), fmt(c["value"]),
                            fmt(c["tolerance"]), st.upper() if st == "fail" else st))
        else:
            h.append("<tr style='background:%s'><td>%s</td><td colspan=3>%s</td><td>%s</td></tr>"
                     % (colour.get(r["status"], "#fff"), html.escape(r["name"]), html.escape(r["reason"]),
                        html.escape(r["status"])))
    h.append("</table>")
    for r in records:
        h.append("<h2>%s: %s</h2><p>%s</p>" % (html.escape(r["name"]), html.escape(r["status"]),
                                               html.escape(r["description"])))
        if r["metrics"]:
            h.append("<table>" + "".join("<tr><td>%s</td><td>%s</td></tr>" % (html.escape(k), fmt(v))
                                         for k, v in r["metrics"].items()) + "</table>")
        for p in r["plots"]:
            if os.path.exists(p):
                with open(p, "rb") as fh:
                    b64 = base64.b64encode(fh.read()).decode()
                h.append("<p><img alt='%s' src='data:image/png;base64,%s'></p>" % (html.escape(r["name"]), b64))
        if r.get("log"):
            h.append("<details><summary>log</summary><pre>%s</pre></details>" % html.escape(r["log"]))
    h.append("</body></html>")
    with open(os.path.join(out_dir, "index.html"), "w") as fh:
        fh.write("\n".join(h) + "\n")
    with open(os.path.join(out_dir, "summary.json"), "w") as fh:
        json.dump({"generated": stamp, "cases": records}, fh, indent=2)
        fh.write("\n")


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--cases", default=os.path.join(ROOT, "validation", "cases.yaml"))
    ap.add_argument("--out", default="report", help="report folder (default report/)")
    ap.add_argument("--armando", help="armando executable; when given, the cases are run")
    ap.add_argument("--no-run", action="store_true", help="never run armando, only compare existing outputs")
    ap.add_argument("--runs", help="folder holding <case>/ run outputs (default OUT/runs)")
    ap.add_argument("--case", action="append", help="only this case (repeatable)")
    ap.add_argument("--timeout", type=float, default=3600.0, help="seconds per armando run")
    ap.add_argument("--strict", action="store_true", help="'not run' and errors also fail")
    a = ap.parse_args(argv)
    cases = load_cases(a.cases)
    if a.case:
        unknown = set(a.case) - {c["name"] for c in cases}
        if unknown:
            sys.exit("report: error: unknown case(s) %s" % ", ".join(sorted(unknown)))
        cases = [c for c in cases if c["name"] in a.case]
    out_dir = os.path.abspath(a.out)
    os.makedirs(out_dir, exist_ok=True)
    records = []
    for c in cases:
        rec = run_case(c, a, out_dir)
        records.append(rec)
        print("%-12s %-10s %s" % (rec["name"], rec["status"], rec["reason"]))
    write_reports(records, out_dir, os.path.abspath(a.cases))
    print("report: wrote %s" % os.path.join(out_dir, "index.html"))
    bad = {"fail", "run failed"} | ({"not run", "error"} if a.strict else set())
    return 1 if any(r["status"] in bad for r in records) else 0


if __name__ == "__main__":
    sys.exit(main())
