#!/usr/bin/python3
"""Copy a validation report without its runs: index.html, index.md, summary.json and the plots that
summary.json lists (validation/report/ holds the last full run, committed).

  /usr/bin/python3 validation/publish_report.py validation-report/ validation/report/"""
import json
import os
import shutil
import sys


def main(src, dst):
    with open(os.path.join(src, "summary.json")) as fh:
        doc = json.load(fh)
    if os.path.isdir(dst):
        shutil.rmtree(dst)
    os.makedirs(dst)
    for name in ("index.html", "index.md", "summary.json"):
        shutil.copy2(os.path.join(src, name), os.path.join(dst, name))
    for case in doc["cases"]:
        for p in case.get("plots", []):
            os.makedirs(os.path.join(dst, os.path.dirname(p)), exist_ok=True)
            shutil.copy2(os.path.join(src, p), os.path.join(dst, p))
    return 0


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit("usage: publish_report.py REPORT_DIR DEST_DIR")
    sys.exit(main(sys.argv[1], sys.argv[2]))
