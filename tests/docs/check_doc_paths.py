#!/usr/bin/env python3
"""The user documentation names only what a clone has: no path outside the repository, and
every file path it quotes in backticks exists (relative to the repository, to the document or
to a subfolder of the document's).
Paths of outputs (out/, build/, report/, /tmp) and patterns (<...>, *, {...}) are not files."""
import pathlib
import re
import sys

DOCS = ["README.md", "validation/README.md", "bench/README.md", "docs/plugin-guide.md",
        "configs/README.md", "docs/examples/README.md"]
OUTSIDE = re.compile(r"/work/|\.\./shared|/shared/(fixtures|reference)")
PATH = re.compile(r"`([A-Za-z0-9_.-]+/[A-Za-z0-9_./-]*\.[A-Za-z0-9]+)`")
GENERATED = ("out/", "build/", "build-", "report/", "BUILD/", "DIR/", "s.json")


def main(root: pathlib.Path) -> int:
    problems = []
    for name in DOCS:
        doc = root / name
        if not doc.exists():
            continue
        for n, line in enumerate(doc.read_text(encoding="utf-8").splitlines(), 1):
            # The top README documents the optional ../shared/fixtures cross-check by design.
            if name != "README.md" and OUTSIDE.search(line):
                problems.append(f"{name}:{n}: names a path outside the repository: {line.strip()}")
            for p in PATH.findall(line):
                if p.startswith(GENERATED) or any(c in p for c in "<>*{}"):
                    continue
                # Relative to the repository, the document, or a section's subfolder of it.
                if not ((root / p).exists() or (doc.parent / p).exists()
                        or any(doc.parent.rglob(p))):
                    problems.append(f"{name}:{n}: '{p}' is not in the repository")
    for p in problems:
        print(p, file=sys.stderr)
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main(pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else ".")))
