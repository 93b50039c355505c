#!/usr/bin/python3
"""Run `armando validate ...` and check what it did: its exit status, the cases that
summary.json marks failed or passed, and text its stderr must contain.

  check_validate.py --exit 1 --summary DIR/summary.json --failed sod -- armando validate ..."""
import argparse
import json
import subprocess
import sys


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--exit", type=int, required=True, help="expected exit status")
    ap.add_argument("--summary", help="summary.json to read after the run")
    ap.add_argument("--failed", nargs="*", default=[], help="cases summary.json must mark failed")
    ap.add_argument("--passed", nargs="*", default=[], help="cases summary.json must mark passed")
    ap.add_argument("--suite-under", help="summary.json's suite path must start with this")
    ap.add_argument("--stderr", action="append", default=[], help="text stderr must contain")
    ap.add_argument("command", nargs=argparse.REMAINDER)
    a = ap.parse_args()
    cmd = a.command[1:] if a.command[:1] == ["--"] else a.command
    pr = subprocess.run(cmd, capture_output=True, text=True)
    sys.stdout.write(pr.stdout)
    sys.stdout.write(pr.stderr)
    bad = []
    if pr.returncode != a.exit:
        bad.append("exit status %d, expected %d" % (pr.returncode, a.exit))
    for text in a.stderr:
        if text not in pr.stderr:
            bad.append("stderr lacks %r" % text)
    if a.summary:
        with open(a.summary) as fh:
            doc = json.load(fh)
        cases = {c["name"]: c for c in doc["cases"]}
        for name in a.failed + a.passed:
            if name not in cases:
                bad.append("summary.json has no case %s" % name)
            elif cases[name]["passed"] != (name in a.passed):
                bad.append("summary.json marks %s passed=%s" % (name, cases[name]["passed"]))
        if a.suite_under and not doc["suite"].startswith(a.suite_under):
            bad.append("suite %s is not under %s" % (doc["suite"], a.suite_under))
    for b in bad:
        print("check_validate: " + b)
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
