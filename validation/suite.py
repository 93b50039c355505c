"""The validation suite file (validation/cases.yaml): reading and checking it.

Every mistake is reported as "FILE:LINE: where: what; valid choices" (SuiteError), so a
researcher adding a case sees which key of which entry is wrong. The format is documented in
validation/README.md ("The suite file"); KEYS below is its machine-readable form."""
import difflib
import os
import re
import string

import yaml

# Keys of one case; those in VARIANT may also appear under quick:, full: and in a
# convergence level, where they override the case's own (set: is appended, env: merged).
CASE_KEYS = {
    "name": "case name (letters, digits, _ -)",
    "description": "what the case is and what it verifies",
    "config": "case file for armando run (path)",
    "run": "command list; default: armando run {config} --output {out} --overwrite ...",
    "set": "KEY=VALUE overrides passed to armando run as --set",
    "snapshot": "glob in the run folder; its last match is {csv}",
    "compare": "comparison script (path), run with Python",
    "args": "arguments of the comparison script",
    "tolerance": "one line: what the literature reports for SPH on this case",
    "expected": "pass (default) or fail (a known issue, named in known_issue)",
    "known_issue": "why the case is expected to fail",
    "env": "environment variables for the run",
    "timeout_s": "seconds a run may take (default 3600)",
    "quick": "overrides for --quick, or false to leave the case out of --quick",
    "full": "overrides for the full suite",
    "convergence": "resolutions for an error-convergence study (full suite)",
}
REQUIRED = ("name", "snapshot", "compare", "args", "tolerance")
VARIANT_KEYS = ("set", "args", "snapshot", "run", "env", "timeout_s", "tolerance", "description")
CONVERGENCE_KEYS = {
    "metric": "metric (a key of the comparison's metrics), or a list of them (the first is judged)",
    "resolution": "name of the resolution measure on the plot's axis (default dx)",
    "levels": "list of resolutions: dx: value plus overrides like a variant's",
    "min_order": "observed order below this fails the case (optional)",
    "quick": "true: the study runs under --quick too (default false)",
}
LEVEL_KEYS = ("dx",) + VARIANT_KEYS
PLACEHOLDERS = ("armando", "config", "out", "csv", "json", "plot", "summary", "root", "name")
DEFAULT_RUN = ["{armando}", "run", "{config}", "--output", "{out}", "--overwrite",
               "--summary-json", "{summary}", "--quiet"]


class SuiteError(Exception):
    pass


class _Loader(yaml.SafeLoader):
    pass


def _plain(node, path, marks, file):
    """YAML node -> Python value; marks[path] = 1-based line of each value."""
    marks[path] = node.start_mark.line + 1
    if isinstance(node, yaml.MappingNode):
        out = {}
        for knode, vnode in node.value:
            key = knode.value if isinstance(knode, yaml.ScalarNode) else None
            if not isinstance(key, str):
                raise SuiteError("%s:%d: keys must be plain words" % (file, knode.start_mark.line + 1))
            if key in out:
                raise SuiteError("%s:%d: key '%s' given twice (first on line %d)"
                                 % (file, knode.start_mark.line + 1, key, marks[path + (key,)]))
            out[key] = _plain(vnode, path + (key,), marks, file)
            marks[path + (key,)] = knode.start_mark.line + 1
        return out
    if isinstance(node, yaml.SequenceNode):
        return [_plain(v, path + (i,), marks, file) for i, v in enumerate(node.value)]
    return _Loader("").construct_object(node, deep=True)


class Suite:
    """The parsed suite: cases (list of dicts, in file order), their marks and source text."""

    def __init__(self, path, root):
        self.path = os.path.abspath(path)
        self.root = os.path.abspath(root)
        self.dir = os.path.dirname(self.path)
        try:
            with open(self.path, encoding="utf-8") as fh:
                self.text = fh.read()
        except OSError as exc:
            raise SuiteError("%s: cannot read the suite file: %s" % (path, exc.strerror))
        try:
            nodes = list(yaml.compose_all(self.text, Loader=_Loader))
        except yaml.YAMLError as exc:
            mark = getattr(exc, "problem_mark", None)
            where = "%s:%d" % (path, mark.line + 1) if mark else path
            raise SuiteError("%s: not valid YAML: %s" % (where, getattr(exc, "problem", exc)))
        if len(nodes) != 1 or nodes[0] is None:
            raise SuiteError("%s: expected one YAML document with a 'cases' list" % path)
        self.marks = {}
        self._case_nodes = None
        doc = _plain(nodes[0], (), self.marks, path)
        if not isinstance(doc, dict) or set(doc) != {"cases"}:
            extra = sorted(set(doc) - {"cases"}) if isinstance(doc, dict) else []
            line = self.marks.get((extra[0],), 1) if extra else 1
            raise SuiteError("%s:%d: the suite has one top-level key, 'cases'%s"
                             % (path, line, "; unknown key '%s'" % extra[0] if extra else ""))
        if not isinstance(doc["cases"], list) or not doc["cases"]:
            raise SuiteError("%s:%d: 'cases' must be a non-empty list" % (path, self.marks[("cases",)]))
        seq = nodes[0].value[0][1]
        self.cases = doc["cases"]
        self.case_text = {}
        lines = self.text.splitlines()
        for i, (case, node) in enumerate(zip(self.cases, seq.value)):
            self._check_case(i, case)
            # The entry as written (from its first line to the line before the next entry).
            first = node.start_mark.line
            last = seq.value[i + 1].start_mark.line if i + 1 < len(seq.value) else node.end_mark.line + 1
            self.case_text[case["name"]] = "\n".join(lines[first:last]).rstrip()
        names = [c["name"] for c in self.cases]
        for i, n in enumerate(names):
            if n in names[:i]:
                raise SuiteError("%s:%d: case name '%s' used twice"
                                 % (path, self.marks[("cases", i, "name")], n))

    # -- checks -------------------------------------------------------------------------------
    def _err(self, path, msg):
        return SuiteError("%s:%d: %s" % (self.path, self.marks.get(path, 0), msg))

    def _keys(self, path, value, allowed, what):
        if not isinstance(value, dict):
            raise self._err(path, "%s must be a mapping" % what)
        for k in value:
            if k not in allowed:
                near = difflib.get_close_matches(k, list(allowed), n=1)
                raise self._err(path + (k,), "%s: unknown key '%s'%s; valid keys: %s"
                                % (what, k, " (did you mean '%s'?)" % near[0] if near else "",
                                   ", ".join(allowed)))

    def _string_list(self, path, value, key):
        if not isinstance(value, list) or not all(isinstance(v, (str, int, float)) for v in value):
            raise self._err(path, "'%s' must be a list of strings" % key)
        for j, v in enumerate(value):
            self._placeholders(path + (j,), str(v))

    def _placeholders(self, path, text):
        try:
            fields = [f for _, f, _, _ in string.Formatter().parse(text) if f is not None]
        except ValueError as exc:
            raise self._err(path, "bad placeholder in '%s': %s (write {{ for a brace)" % (text, exc))
        for f in fields:
            if f not in PLACEHOLDERS:
                raise self._err(path, "unknown placeholder {%s} in '%s'; valid: %s"
                                % (f, text, ", ".join("{%s}" % p for p in PLACEHOLDERS)))

    def _overrides(self, path, value, what):
        for k in ("set", "args", "run"):
            if k in value:
                self._string_list(path + (k,), value[k], k)
        for k in value.get("set", []):
            if "=" not in str(k):
                raise self._err(path + ("set",), "set entry '%s' is not KEY=VALUE" % k)
        if "env" in value and (not isinstance(value["env"], dict)
                               or not all(isinstance(v, (str, int, float)) for v in value["env"].values())):
            raise self._err(path + ("env",), "'env' must map names to values")
        if "timeout_s" in value and (not isinstance(value["timeout_s"], (int, float)) or value["timeout_s"] <= 0):
            raise self._err(path + ("timeout_s",), "'timeout_s' must be a positive number")
        for k in ("snapshot", "tolerance", "description"):
            if k in value and not isinstance(value[k], str):
                raise self._err(path + (k,), "'%s' must be a string" % k)

    def _check_case(self, i, case):
        path = ("cases", i)
        self._keys(path, case, CASE_KEYS, "case %d" % (i + 1))
        for k in REQUIRED:
            if k not in case:
                raise self._err(path, "case %d%s lacks '%s' (%s)"
                                % (i + 1, " ('%s')" % case["name"] if "name" in case else "", k, CASE_KEYS[k]))
        if not isinstance(case["name"], str) or not re.fullmatch(r"[A-Za-z0-9_-]+", case["name"]):
            raise self._err(path + ("name",), "case name must be letters, digits, _ or -")
        what = "case '%s'" % case["name"]
        self._overrides(path, case, what)
        tol = case["tolerance"].strip()
        if not tol or "\n" in tol:
            raise self._err(path + ("tolerance",), "%s: 'tolerance' is one line of justification" % what)
        for k in ("config", "compare"):
            if k in case:
                self.locate(case[k], path + (k,))
        if case.get("expected", "pass") not in ("pass", "fail"):
            raise self._err(path + ("expected",), "%s: expected must be pass or fail, not '%s'"
                            % (what, case["expected"]))
        if case.get("expected") == "fail" and not str(case.get("known_issue", "")).strip():
            raise self._err(path + ("expected",), "%s: expected: fail needs known_issue (why)" % what)
        if "run" not in case and "config" not in case:
            raise self._err(path, "%s: needs 'config' (or its own 'run' command)" % what)
        for v in ("quick", "full"):
            if v not in case:
                continue
            if v == "quick" and case[v] is False:
                continue
            self._keys(path + (v,), case[v], VARIANT_KEYS, "%s, %s" % (what, v))
            self._overrides(path + (v,), case[v], what)
        if "convergence" in case:
            cp = path + ("convergence",)
            conv = case["convergence"]
            self._keys(cp, conv, CONVERGENCE_KEYS, "%s, convergence" % what)
            for k in ("metric", "levels"):
                if k not in conv:
                    raise self._err(cp, "%s, convergence lacks '%s' (%s)" % (what, k, CONVERGENCE_KEYS[k]))
            if not isinstance(conv["levels"], list) or len(conv["levels"]) < 2:
                raise self._err(cp + ("levels",), "%s: convergence needs two or more levels" % what)
            for j, lev in enumerate(conv["levels"]):
                lp = cp + ("levels", j)
                self._keys(lp, lev, LEVEL_KEYS, "%s, convergence level %d" % (what, j + 1))
                if not isinstance(lev.get("dx"), (int, float)) or lev["dx"] <= 0:
                    raise self._err(lp, "%s, convergence level %d needs dx: a positive number" % (what, j + 1))
                self._overrides(lp, lev, what)
            m = conv["metric"]
            if not (isinstance(m, str) or (isinstance(m, list) and m and all(isinstance(x, str) for x in m))):
                raise self._err(cp + ("metric",), "%s: convergence metric must be a name or a list of names" % what)
            if "min_order" in conv and not isinstance(conv["min_order"], (int, float)):
                raise self._err(cp + ("min_order",), "min_order must be a number")

    # -- use ----------------------------------------------------------------------------------
    def locate(self, rel, path=None):
        """A path of the suite: absolute, else beside the suite file, else under the root."""
        tried = [rel] if os.path.isabs(rel) else [os.path.join(self.dir, rel), os.path.join(self.root, rel)]
        for p in tried:
            if os.path.exists(p):
                return os.path.normpath(p)
        if path is None:
            raise SuiteError("%s: file %s not found" % (self.path, rel))
        raise self._err(path, "file '%s' not found (looked in %s)" % (rel, ", ".join(tried)))

    def names(self):
        return [c["name"] for c in self.cases]

    def select(self, names):
        known = self.names()
        for n in names:
            if n not in known:
                near = difflib.get_close_matches(n, known, n=1)
                raise SuiteError("%s: unknown case '%s'%s; cases: %s"
                                 % (self.path, n, " (did you mean '%s'?)" % near[0] if near else "",
                                    ", ".join(known)))
        return [c for c in self.cases if not names or c["name"] in names]


def resolve(case, variant):
    """The case's settings under a variant mapping (quick:, full: or a convergence level)."""
    out = {k: case[k] for k in case if k not in ("quick", "full", "convergence")}
    out.setdefault("run", DEFAULT_RUN)
    out.setdefault("set", [])
    out.setdefault("env", {})
    for k, v in (variant or {}).items():
        if k == "set":
            out["set"] = list(out["set"]) + list(v)
        elif k == "env":
            out["env"] = dict(out["env"], **v)
        else:
            out[k] = v
    return out
