#!/usr/bin/env python3
"""End-to-end bad-input suite for oFreq and oFreqDiff (issue 2, "Bad input gets one clear message ...").

Usage: python3 tests/errors/test_bad_input.py --bin BUILD_DIR      (BUILD_DIR holds oFreq and oFreqDiff)

The suite writes a valid two-body base case into a temporary directory (float: six DOFs with a hydroData
database, user reactive/active/tabulated-active/crossBody forces; spar: three DOFs, a reactive force and a
crossBody force back to float), checks that it runs, and then breaks it in many ways, one at a time.

For every broken variant it checks, from the specification and from the line it broke (never from what the
program happens to print):
  * exit status exactly 1, no sign of a crash (signal, "terminate called", "Segmentation", "Aborted", ...);
  * exactly one error message on stderr;
  * the message names the file relative to the case (constant/bodies, not /tmp/.../constant/bodies), the
    line (as FILE:LINE, FILE:FIRST-LAST or "FILE, line LINE"), the keyword path where there is one
    (float/mass, written with any prefix such as bodies/float/mass), and the offending text that was found;
  * where the message indexes an element in the keyword path (inertia[3]), the index points at the offending
    element, the error about a whole list carries no index, and one convention (0- or 1-based) is used
    throughout the run (a final summary check);
  * for errors found later than their cause (a missing ';', an unclosed bracket), the cause's line may be
    given in the text ("opened at line 24") instead of after the file name;
  * nothing was written into the case: a snapshot of the whole tree (every file's bytes, size and mtime, every
    directory's mtime, so that a staging folder created and removed again is seen too) is the same after.
A re-run variant checks that a failing run leaves a previous successful run's output byte for byte unchanged.
oFreqDiff's exit statuses (0 same, 1 differ, 2 unreadable) are checked on the base case's output.

Prints one line per variant and ends with "N passed, M failed"; exit status 1 when anything failed.
"""

from __future__ import annotations

import argparse
import hashlib
import os
import re
import shutil
import subprocess
import sys
import tempfile
import time

# --------------------------------------------------------------------------------------------------------------
# The base case. Every file is a literal (or generated line by line) so that every line is known; variants
# locate the line they break by a unique piece of its text (line_of), in the text they actually write.
# --------------------------------------------------------------------------------------------------------------

CONTROL = """\
FoamFile
{
    version     2.0;
    format      ascii;
    class       dictionary;
    location    "system";
    object      controlDict;
}
// Base case of the bad-input suite.

application     oFreq;
frequencies     (0.2 0.4 0.6);                  // rad/s
directions      (0 45 90);                      // degrees
writePrecision  10;
outputs         (motion velocity acceleration);
"""

BODIES = """\
FoamFile
{
    version     2.0;
    format      ascii;
    class       dictionary;
    location    "constant";
    object      bodies;
}
// Two bodies: float (six DOFs, hydrodynamic database) and spar (three DOFs).

float
{
    mass            1000;                           // kg
    inertia         (100 0 0 200 0 300);            // kg m^2 about the centre of mass
    centreOfMass    (0 0 -0.5);
    referencePoint  (0 0 0);
    dofs            (surge sway heave roll pitch yaw);
    hydroBody       float;
    forces          (mooring wind pump);
    crossBodyForces { pto spar; }
}

spar
{
    mass            500;
    inertia         (50 0 0 60 0 20);
    centreOfMass    (2 0 -1);
    referencePoint  (2 0 -1);
    dofs            (heave surge pitch);
    forces          (tether);
    crossBodyForces { link float; }
}
"""

FORCES = """\
FoamFile
{
    version     2.0;
    format      ascii;
    class       dictionary;
    location    "constant";
    object      forces;
}
// User forces of the base case.

mooring
{
    type        reactive;
    order0
    (
        (4000 0 0 0 0 0)        // row surge
        (0 4000 0 0 0 0)        // row sway
        (0 0 9000 0 0 0)        // row heave
        (0 0 0 3000 0 0)        // row roll
        (0 0 0 0 3500 0)        // row pitch
        (0 0 0 0 0 2500)        // row yaw
    );
    order1      { heave { heave 100; pitch 2; } }
    order3      { yaw { yaw 0.5; } }
}

wind
{
    type        active;
    values      { surge (1200 0); pitch (0 -35); }
}

pump
{
    type        active;
    frequencies (0.1 0.5 5);
    values      { heave ((1 0) (2 0.5) (3 1)); }
}

pto
{
    type        crossBody;
    order1      { heave { heave -50; } }
}

tether
{
    type        reactive;
    stiffness
    (
        (3000 0 0)              // tether heave
        (0 1000 0)              // tether surge
        (0 0 800)               // tether pitch
    );
    damping     { heave { heave 20; } }
}

link
{
    type        crossBody;
    order1      { heave { heave -50; } }
}
"""

HYDRO_DOFS = ["surge", "sway", "heave", "roll", "pitch", "yaw"]
HYDRO_FREQS = ["0.1", "0.5", "1", "2"]
# 89.99999999999999 on purpose: the run's direction 90 must find it (the 1e-9 relative tolerance of the spec).
HYDRO_DIRS = ["0", "89.99999999999999", "180"]


def g(x: float) -> str:
    return repr(float(x)) if x != int(x) else str(int(x))


def make_hydro(dofs=tuple(HYDRO_DOFS)) -> str:
    L = [
        "FoamFile",
        "{",
        "    version     2.0;",
        "    format      ascii;",
        "    class       hydroData;",
        '    location    "constant/hydroData";',
        "    object      float;",
        "}",
        "// Hydrodynamic database of the base case's float (hand-made numbers).",
        'metadata        { program handWritten; rho 1025; g 9.81; timeConvention "exp(+i omega t)"; }',
        "dofs            (" + " ".join(dofs) + ");",
        "referencePoint  (0 0 0);",
        "frequencies     (" + " ".join(HYDRO_FREQS) + ");",
        "directions      (" + " ".join(HYDRO_DIRS) + ");",
        "",
    ]
    n = len(dofs)
    khs = [0, 0, 30000, 2000, 2500, 0]
    L.append("hydrostaticStiffness")
    L.append("(")
    for i in range(n):
        L.append("    (" + " ".join(g(khs[i]) if i == j else "0" for j in range(n)) + ")    // hs r%d" % i)
    L.append(");")
    L.append("")
    for name, base in (("addedMass", 200.0), ("damping", 40.0)):
        L.append(name)
        L.append("(")
        for f, w in enumerate(HYDRO_FREQS):
            L.append("    (   // %s omega %s" % (name, w))
            for i in range(n):
                row = []
                for j in range(n):
                    if i == j:
                        row.append(g(base * (1 + 0.25 * i) * (1 + 0.1 * f)))
                    elif {i, j} == {0, 4}:
                        row.append(g(5 + f))
                    else:
                        row.append("0")
                L.append("        (" + " ".join(row) + ")    // %s f%d r%d" % (name, f, i))
            L.append("    )")
        L.append(");")
        L.append("")
    L.append("excitation")
    L.append("(")
    for d, b in enumerate(HYDRO_DIRS):
        L.append("    (   // direction %s" % b)
        for f, w in enumerate(HYDRO_FREQS):
            cells = []
            for i in range(n):
                re_ = 100.0 * (i + 1) * (1 + 0.1 * f) * (1 - 0.3 * d)
                im_ = 10.0 * (d + 1) - 2.0 * f + i
                cells.append("(%s %s)" % (g(re_), g(im_)))
            L.append("        (" + " ".join(cells) + ")    // exc d%d f%d" % (d, f))
        L.append("    )")
    L.append(");")
    return "\n".join(L) + "\n"


HYDRO = make_hydro()

BASE = {
    "system/controlDict": CONTROL,
    "constant/bodies": BODIES,
    "constant/forces": FORCES,
    "constant/hydroData/float": HYDRO,
}

BODIES_F = "constant/bodies"
FORCES_F = "constant/forces"
CONTROL_F = "system/controlDict"
HYDRO_F = "constant/hydroData/float"

# --------------------------------------------------------------------------------------------------------------
# Helpers to edit the case text and find line numbers.
# --------------------------------------------------------------------------------------------------------------


def line_of(text: str, marker: str, after: int = 0) -> int:
    """1-based line of the unique line containing marker (searching lines > after)."""
    hits = [i + 1 for i, l in enumerate(text.splitlines()) if marker in l and i + 1 > after]
    if len(hits) != 1:
        raise AssertionError("test bug: marker %r found on lines %s" % (marker, hits))
    return hits[0]


def exact_line(text: str, content: str) -> int:
    hits = [i + 1 for i, l in enumerate(text.splitlines()) if l.strip() == content]
    if len(hits) != 1:
        raise AssertionError("test bug: line %r found on lines %s" % (content, hits))
    return hits[0]


def first_line_of(text: str, marker: str, after: int = 0) -> int:
    for i, l in enumerate(text.splitlines()):
        if i + 1 > after and marker in l:
            return i + 1
    raise AssertionError("test bug: marker %r not found after line %d" % (marker, after))


def dict_span(text: str, name: str) -> set[int]:
    """Lines of the top-level sub-dictionary `name` (its name line to its closing brace)."""
    start = [i + 1 for i, l in enumerate(text.splitlines()) if l.strip() == name]
    if len(start) != 1:
        raise AssertionError("test bug: dictionary %r found on lines %s" % (name, start))
    end = first_line_of(text, "}", after=start[0] + 1)
    lines = text.splitlines()
    while lines[end - 1].strip() != "}":
        end = first_line_of(text, "}", after=end)
    return set(range(start[0], end + 1))


def span(text: str, first_marker: str, last_marker: str) -> set[int]:
    a = line_of(text, first_marker)
    b = first_line_of(text, last_marker, after=a)
    return set(range(a, b + 1))


def sub(files: dict, fname: str, old: str, new: str) -> dict:
    text = files[fname]
    n = text.count(old)
    if n != 1:
        raise AssertionError("test bug: %r occurs %d times in %s" % (old, n, fname))
    out = dict(files)
    out[fname] = text.replace(old, new)
    return out


def base() -> dict:
    return dict(BASE)


# --------------------------------------------------------------------------------------------------------------
# Expectations.
# --------------------------------------------------------------------------------------------------------------


class Loc:
    """One acceptable location of the message: the file (relative to the case), the acceptable lines (None:
    no line needed) and the keyword path inside the file (None: no path needed)."""

    def __init__(self, file, lines=None, path=None, line_in_text=False, index=None):
        self.file = file
        # index: None (not checked); () the error concerns the whole value at path, so the path must carry
        # no element index; (i, j, ...) the 0-based position of the offending element below path, which the
        # path may name as path[i][j] (0-based) or path[i+1][j+1] (1-based), or leave out.
        self.index = index
        # line_in_text: for errors necessarily detected later than their cause (a missing ';', an unclosed
        # bracket), naming the cause's line in the text ("opened at line 24", "end of line 29") also counts.
        self.line_in_text = line_in_text
        self.lines = None if lines is None else ({lines} if isinstance(lines, int) else set(lines))
        self.path = path

    def __repr__(self):
        ln = "" if self.lines is None else ":" + (
            str(min(self.lines)) if len(self.lines) == 1 else "%d..%d" % (min(self.lines), max(self.lines)))
        return "%s%s%s" % (self.file, ln, (" path " + self.path) if self.path else "")


def word(s: str):
    """A regular expression for s as a whole token (not part of a longer number or name)."""
    return re.compile(r"(?<![\w.+-])" + re.escape(s) + r"(?![\w.])")


class Expect:
    """where: acceptable locations (any one); found, mentions: all required. alternatives: other complete
    expectations, any one of which may be met instead (for inputs that may be rejected at two places)."""

    def __init__(self, where=None, found=(), mentions=(), alternatives=()):
        self.alternatives = list(alternatives)
        self.where = [] if where is None else (where if isinstance(where, list) else [where])
        self.found = list(found)        # what was found: each a str (substring) or a compiled regex
        self.mentions = list(mentions)  # other things the message must name (body, DOF, range, ...)


def has(text: str, what) -> bool:
    if isinstance(what, re.Pattern):
        return what.search(text) is not None
    return what in text


def show(what) -> str:
    return what.pattern if isinstance(what, re.Pattern) else repr(what)


def reported_lines(msg: str, file: str):
    """(relative-name-found, [(first, last), ...]) for every mention of file in msg."""
    rel = False
    out = []
    for m in re.finditer(re.escape(file), msg):
        before = msg[m.start() - 1] if m.start() > 0 else " "
        after = msg[m.end()] if m.end() < len(msg) else " "
        if re.match(r"[\w/.]", after):
            continue                    # part of a longer name (constant/forces2, constant/hydroData/floatX)
        if before != "/":
            rel = True
        rest = msg[m.end():]
        mm = re.match(r":(\d+)(?:-(\d+))?", rest) or re.match(r",? line (\d+)(?:-(\d+))?", rest)
        if mm:
            a = int(mm.group(1))
            b = int(mm.group(2)) if mm.group(2) else a
            out.append((a, b))
    return rel, out


def path_suffixes(msg: str, path: str):
    """The element-index suffixes ([i][j]...) after every mention of path in msg, as tuples of ints;
    an empty list when path is not named."""
    out = []
    for m in re.finditer(r"(?:^|(?<=[\s/'\"`(]))" + re.escape(path) + r"((?:\[\d+\])*)(?![\w])", msg, re.M):
        out.append(tuple(int(x) for x in re.findall(r"\d+", m.group(1))))
    return out


def check_location(msg: str, loc: Loc):
    """(None, index convention or None) when msg matches loc, otherwise (the reason, None)."""
    if loc.file is not None:
        rel, lines = reported_lines(msg, loc.file)
        if not rel:
            if re.search(re.escape(loc.file), msg):
                return "names %s only as an absolute path" % loc.file, None
            return "does not name the file %s" % loc.file, None
        if loc.lines is not None:
            ok = False
            for a, b in lines:
                if a in loc.lines:
                    ok = True
                elif b > a and b - a <= 3 and any(a <= x <= b for x in loc.lines):
                    ok = True
            if not ok and loc.line_in_text:
                ok = any(re.search(r"\bline %d\b" % x, msg) for x in loc.lines)
            if not ok:
                want = sorted(loc.lines)
                want_s = str(want[0]) if len(want) == 1 else "%d..%d" % (want[0], want[-1])
                got = ", ".join("%d" % a if a == b else "%d-%d" % (a, b) for a, b in lines) or "none"
                return "wrong or missing line for %s: expected %s, reported %s" % (loc.file, want_s, got), None
    conv = None
    if loc.path is not None:
        sufs = path_suffixes(msg, loc.path)
        if not sufs:
            return "does not name the keyword path %s" % loc.path, None
        if loc.index is not None:
            suf = sufs[0]
            shown = loc.path + "".join("[%d]" % i for i in suf)
            if loc.index == ():
                if suf:
                    return ("the keyword path %s points at an element, but the error is about the whole of %s"
                            % (shown, loc.path)), None
            elif suf:
                if suf == loc.index:
                    conv = "0-based"
                elif suf == tuple(i + 1 for i in loc.index):
                    conv = "1-based"
                else:
                    want = "".join("[%d]" % i for i in loc.index)
                    want1 = "".join("[%d]" % (i + 1) for i in loc.index)
                    return ("the keyword path %s points at the wrong element: the offending one is %s%s "
                            "(0-based) or %s%s (1-based)" % (shown, loc.path, want, loc.path, want1)), None
    return None, conv


# --------------------------------------------------------------------------------------------------------------
# Running.
# --------------------------------------------------------------------------------------------------------------

CRASH_SIGNS = ["terminate called", "Segmentation", "Aborted", "core dumped", "what():", "Assertion",
               "AddressSanitizer", "runtime error:", "Floating point exception", "Bus error", "std::"]


def write_case(root: str, files: dict) -> None:
    for rel, text in files.items():
        if text is None:
            continue
        p = os.path.join(root, rel)
        os.makedirs(os.path.dirname(p), exist_ok=True)
        with open(p, "w") as f:
            f.write(text)


def snapshot(root: str) -> dict:
    snap = {}
    for d, dirs, files in os.walk(root):
        dirs.sort()
        st = os.lstat(d)
        snap[os.path.relpath(d, root) + "/"] = ("dir", st.st_mtime_ns)
        for name in sorted(files):
            p = os.path.join(d, name)
            st = os.lstat(p)
            with open(p, "rb") as f:
                h = hashlib.sha1(f.read()).hexdigest()
            snap[os.path.relpath(p, root)] = ("file", st.st_size, st.st_mtime_ns, h)
    return snap


def snapshot_diff(a: dict, b: dict) -> str:
    added = sorted(set(b) - set(a))
    removed = sorted(set(a) - set(b))
    changed = sorted(k for k in set(a) & set(b) if a[k] != b[k])
    parts = []
    if added:
        parts.append("created " + ", ".join(added[:5]))
    if removed:
        parts.append("removed " + ", ".join(removed[:5]))
    if changed:
        parts.append("changed " + ", ".join(changed[:5]))
    return "; ".join(parts)


def run(cmd, cwd, timeout=20):
    try:
        p = subprocess.run(cmd, cwd=cwd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, timeout=timeout)
        return p.returncode, p.stdout.decode("utf-8", "replace"), p.stderr.decode("utf-8", "replace")
    except subprocess.TimeoutExpired:
        return None, "", "timeout after %d s" % timeout


def crash_reason(rc, out, err):
    if rc is None:
        return "timed out"
    if rc < 0:
        return "killed by signal %d" % -rc
    if rc >= 128:
        return "exit status %d looks like a signal" % rc
    for s in CRASH_SIGNS:
        if s in out or s in err:
            return "output contains %r" % s
    return None


def summary(t0: float, passed: int, failed: int) -> int:
    """Prints the time and "N passed, M failed"; the exit status."""
    print("(%.1f s)" % (time.time() - t0))
    print("%d passed, %d failed" % (passed, failed))
    return 1 if failed else 0


def error_lines(err: str):
    return [l for l in err.splitlines() if re.search(r"error", l, re.I)]


class Suite:
    def __init__(self, bindir: str, tmp: str):
        self.ofreq = os.path.join(bindir, "oFreq")
        self.diff = os.path.join(bindir, "oFreqDiff")
        self.tmp = tmp
        self.passed = 0
        self.failed = []
        self.counter = 0
        self.report = []   # (name, message) of failing variants, for the summary
        self.verbose = False
        self.index_conv = {}  # "0-based"/"1-based" -> variants whose message indexed the offending element

    def newdir(self, tag: str) -> str:
        self.counter += 1
        d = os.path.join(self.tmp, "%03d_%s" % (self.counter, re.sub(r"\W+", "_", tag)))
        os.makedirs(d)
        return d

    def result(self, name: str, reasons, msg=None):
        if reasons:
            self.failed.append(name)
            self.report.append((name, reasons, msg))
            print("FAIL %s: %s" % (name, "; ".join(reasons)))
        else:
            self.passed += 1
            print("ok   %s" % name)
        if msg is not None:
            print("     message: %s" % (msg.strip().replace("\n", "\n              ") or "(none)"))
        sys.stdout.flush()

    # A broken case: exit 1, one message naming file/line/path/found, nothing written.
    def bad(self, name: str, files: dict, expect: Expect, args=None, prerun=False, cwd_case=False):
        holder = self.newdir(name)
        case = os.path.join(holder, "case")
        os.makedirs(case)
        if prerun:
            write_case(case, BASE)
            rc, out, err = run([self.ofreq, "-case", case], cwd=self.tmp)
            if rc != 0:
                self.result(name, ["the base case did not run before the re-run (exit %s): %s" % (rc, err.strip())])
                return
            # the broken input replaces the base input (same files, new text)
            for rel in BASE:
                if files.get(rel) is None:
                    os.remove(os.path.join(case, rel))
        write_case(case, files)
        time.sleep(0.01)  # so that any write by oFreq shows in the mtimes
        before = snapshot(holder)   # the case and its parent: a staging folder next to the case shows too
        cmd = [self.ofreq] + (args if args is not None else ["-case", case])
        rc, out, err = run(cmd, cwd=case if cwd_case else self.tmp)
        after = snapshot(holder)
        reasons = []
        c = crash_reason(rc, out, err)
        if c:
            reasons.append("crash: " + c)
        if rc != 1:
            reasons.append("exit status %s, expected 1" % rc)
        errs = error_lines(err)
        msg = "\n".join(errs) if errs else err
        if not err.strip():
            reasons.append("nothing on stderr")
        elif len(errs) != 1:
            reasons.append("%d error lines on stderr, expected exactly one" % len(errs))
        if err.strip():
            res = [content_reasons(err, e) for e in [expect] + expect.alternatives]
            tried = [r for r, _ in res]
            conv = next((c for r, c in res if not r), None)
            if conv:
                self.index_conv.setdefault(conv, []).append(name)
            if all(tried):
                if len(tried) == 1:
                    reasons += tried[0]
                else:
                    reasons.append("matches none of the alternatives: " +
                                   " | ".join("; ".join(t) for t in tried))
        d = snapshot_diff(before, after)
        if d:
            reasons.append("wrote into the case: " + d)
        self.result(name, reasons, msg if (reasons or self.verbose) else None)


def content_reasons(err: str, expect: Expect):
    """(reasons, index convention used or None)"""
    reasons = []
    conv = None
    if expect.where:
        res = [check_location(err, loc) for loc in expect.where]
        why = [r for r, _ in res]
        conv = next((c for r, c in res if r is None), None)
        if all(w is not None for w in why):
            if len(why) == 1:
                reasons.append(why[0])
            else:
                reasons.append("matches none of the expected locations (%s): %s" % (
                    " | ".join(repr(l) for l in expect.where), " | ".join(why)))
    for f in expect.found:
        if not has(err, f):
            reasons.append("does not show what was found: %s" % show(f))
    for f in expect.mentions:
        if not has(err, f):
            reasons.append("does not mention %s" % show(f))
    return reasons, conv


# --------------------------------------------------------------------------------------------------------------
# The variants. Each returns (files, Expect); lines are looked up in the text the variant writes.
# --------------------------------------------------------------------------------------------------------------

VARIANTS = []


def variant(name, **kw):
    def deco(fn):
        VARIANTS.append((name, fn, kw))
        return fn
    return deco


# ---- syntax -------------------------------------------------------------------------------------------------

@variant("syntax: missing ';' before '}' (spar crossBodyForces { link float })")
def _():
    f = sub(base(), BODIES_F, "crossBodyForces { link float; }", "crossBodyForces { link float }")
    t = f[BODIES_F]
    return f, Expect(Loc(BODIES_F, line_of(t, "{ link float }"), "spar/crossBodyForces/link", line_in_text=True),
                     found=["}"])


@variant("syntax: missing ';' at the end of a line (spar dofs, next line forces)")
def _():
    f = sub(base(), BODIES_F, "dofs            (heave surge pitch);", "dofs            (heave surge pitch)")
    t = f[BODIES_F]
    return f, Expect(Loc(BODIES_F, line_of(t, "(heave surge pitch)"), "spar/dofs", line_in_text=True),
                     found=["forces"])


@variant("syntax: missing ';' mid-dictionary (float mass)")
def _():
    f = sub(base(), BODIES_F, "mass            1000;", "mass            1000")
    t = f[BODIES_F]
    # `mass 1000 inertia (...);` is one entry whose value is not a number: reported at mass, showing 'inertia'.
    return f, Expect(Loc(BODIES_F, line_of(t, "mass            1000"), "float/mass", line_in_text=True),
                     found=["inertia"])


@variant("syntax: unclosed '{' (spar runs to end of file)")
def _():
    t = BODIES.rstrip("\n")
    assert t.endswith("}")
    f = dict(base())
    f[BODIES_F] = t[:-1]
    t = f[BODIES_F]
    spar = min(dict_span(BODIES, "spar"))
    # found: the end of the file; the line that matters is the unclosed '{' (or the name before it)
    return f, Expect(Loc(BODIES_F, {spar, spar + 1}, "spar", line_in_text=True),
                     found=[re.compile(r"end of (the )?file|\bEOF\b", re.I)])


@variant("syntax: unclosed '(' in a one-line list (controlDict frequencies)")
def _():
    f = sub(base(), CONTROL_F, "frequencies     (0.2 0.4 0.6);", "frequencies     (0.2 0.4 0.6;")
    t = f[CONTROL_F]
    return f, Expect(Loc(CONTROL_F, line_of(t, "(0.2 0.4 0.6;"), "frequencies"), found=[";"])


@variant("syntax: unclosed '(' at end of file (controlDict outputs)")
def _():
    f = sub(base(), CONTROL_F, "outputs         (motion velocity acceleration);",
            "outputs         (motion velocity acceleration")
    t = f[CONTROL_F]
    return f, Expect(Loc(CONTROL_F, line_of(t, "outputs"), "outputs", line_in_text=True),
                     found=[re.compile(r"end of (the )?file|\bEOF\b", re.I)])


@variant("syntax: unclosed '(' in a multi-line matrix (mooring order0)")
def _():
    f = sub(base(), FORCES_F, "        (0 0 9000 0 0 0)        // row heave", "        (0 0 9000 0 0 0        // row heave")
    t = f[FORCES_F]
    # the row is never closed: the ')' of the next row closes it, the matrix's ')' is then missing before ';'
    # lists nest freely, so the parser can only see that order0's '(' (line 15, after `order0` on 14) is
    # still open at the ';'; pointing at the heave row itself would be better still
    o = line_of(t, "    order0")
    return f, Expect([Loc(FORCES_F, line_of(t, "// row heave"), "mooring/order0", line_in_text=True),
                      Loc(FORCES_F, {o, o + 1}, "mooring/order0", line_in_text=True)], found=[";"])


@variant("syntax: stray ')' (float mass)")
def _():
    f = sub(base(), BODIES_F, "mass            1000;", "mass            1000);")
    t = f[BODIES_F]
    return f, Expect(Loc(BODIES_F, line_of(t, "1000);"), "float/mass"), found=[")"])


@variant("syntax: stray ')' at top level (forces)")
def _():
    f = sub(base(), FORCES_F, "\nwind\n", "\n)   // stray\nwind\n")
    t = f[FORCES_F]
    return f, Expect(Loc(FORCES_F, line_of(t, ")   // stray")), found=[")"])


@variant("syntax: unterminated string (float hydroBody)")
def _():
    f = sub(base(), BODIES_F, "hydroBody       float;", 'hydroBody       "float;')
    t = f[BODIES_F]
    return f, Expect(Loc(BODIES_F, line_of(t, 'hydroBody       "float;'), "float/hydroBody"), found=['"'])


@variant("syntax: unterminated /* comment (forces)")
def _():
    f = sub(base(), FORCES_F, "\npto\n", "\n/* the cross-body force, never closed\npto\n")
    t = f[FORCES_F]
    return f, Expect(Loc(FORCES_F, line_of(t, "/* the cross-body force")), found=["/*"])


@variant("syntax: undefined $macro (float mass)")
def _():
    f = sub(base(), BODIES_F, "mass            1000;", "mass            $floatMass;")
    t = f[BODIES_F]
    return f, Expect(Loc(BODIES_F, line_of(t, "$floatMass"), "float/mass"), found=["floatMass"])


@variant("syntax: #include of a missing file (bodies)")
def _():
    f = sub(base(), BODIES_F, "\nspar\n", '\n#include "sparDefaults"\nspar\n')
    t = f[BODIES_F]
    return f, Expect(Loc(BODIES_F, line_of(t, "#include")), found=["sparDefaults"])


# ---- missing files ------------------------------------------------------------------------------------------

@variant("missing file: system/controlDict")
def _():
    f = base()
    f[CONTROL_F] = None
    return f, Expect(Loc(CONTROL_F))


@variant("missing file: constant/bodies")
def _():
    f = base()
    f[BODIES_F] = None
    return f, Expect(Loc(BODIES_F))


@variant("missing file: constant/forces (bodies list forces)")
def _():
    f = base()
    f[FORCES_F] = None
    return f, Expect(Loc(FORCES_F))


@variant("missing file: constant/hydroData/float")
def _():
    f = base()
    f[HYDRO_F] = None
    f["constant/hydroData/buoy"] = HYDRO
    # at the hydroBody that needs it, listing the databases that do exist (issue 7, item 6)
    return f, Expect(Loc(BODIES_F, line_of(BODIES, "hydroBody"), "float/hydroBody"),
                     mentions=["constant/hydroData/float", word("buoy")])


@variant("hydroBody that matches no database lists the databases")
def _():
    f = sub(base(), BODIES_F, "hydroBody       float;", "hydroBody       floatt;")
    f["constant/hydroData/buoy"] = HYDRO
    return f, Expect(Loc(BODIES_F, line_of(BODIES, "hydroBody"), "float/hydroBody"), found=["floatt"],
                     mentions=[word("buoy"), re.compile(r"(?<![/\w])float(?![\w/])")])


# ---- missing keywords ---------------------------------------------------------------------------------------

@variant("missing keyword: float mass")
def _():
    f = sub(base(), BODIES_F, "    mass            1000;                           // kg\n", "")
    t = f[BODIES_F]
    return f, Expect(Loc(BODIES_F, dict_span(t, "float"), "float"), mentions=[word("mass")])


@variant("missing keyword: controlDict frequencies")
def _():
    f = sub(base(), CONTROL_F, "frequencies     (0.2 0.4 0.6);                  // rad/s\n", "")
    return f, Expect(Loc(CONTROL_F), mentions=[word("frequencies")])


@variant("missing keyword: spar centreOfMass")
def _():
    f = sub(base(), BODIES_F, "    centreOfMass    (2 0 -1);\n", "")
    t = f[BODIES_F]
    return f, Expect(Loc(BODIES_F, dict_span(t, "spar"), "spar"), mentions=[word("centreOfMass")])


@variant("missing keyword: force type (wind)")
def _():
    f = sub(base(), FORCES_F, "    type        active;\n    values      { surge", "    values      { surge")
    t = f[FORCES_F]
    return f, Expect(Loc(FORCES_F, dict_span(t, "wind"), "wind"), mentions=[word("type")])


# ---- wrong types --------------------------------------------------------------------------------------------

@variant("wrong type: a word where a number is expected (mass heavy)")
def _():
    f = sub(base(), BODIES_F, "mass            1000;", "mass            heavy;")
    t = f[BODIES_F]
    return f, Expect(Loc(BODIES_F, line_of(t, "heavy;"), "float/mass", index=()), found=["heavy"])


@variant("wrong type: a number where a list is expected (inertia 5)")
def _():
    f = sub(base(), BODIES_F, "inertia         (100 0 0 200 0 300);", "inertia         5;")
    t = f[BODIES_F]
    return f, Expect(Loc(BODIES_F, line_of(t, "inertia         5;"), "float/inertia", index=()), found=[word("5")])


@variant("wrong type: a list where a sub-dictionary is expected (crossBodyForces)")
def _():
    f = sub(base(), BODIES_F, "crossBodyForces { pto spar; }", "crossBodyForces (pto spar);")
    t = f[BODIES_F]
    return f, Expect(Loc(BODIES_F, line_of(t, "crossBodyForces (pto spar);"), "float/crossBodyForces", index=()),
                     found=[re.compile(r"\blist\b|\(pto spar\)")])


@variant("wrong type: a word where a complex number is expected (wind surge)")
def _():
    f = sub(base(), FORCES_F, "surge (1200 0);", "surge (1200 zero);")
    t = f[FORCES_F]
    return f, Expect(Loc(FORCES_F, line_of(t, "(1200 zero)"), "wind/values/surge", index=(1,)), found=["zero"])


# ---- wrong sizes --------------------------------------------------------------------------------------------

@variant("wrong size: inertia with 5 numbers")
def _():
    f = sub(base(), BODIES_F, "inertia         (100 0 0 200 0 300);", "inertia         (100 0 0 200 0);")
    t = f[BODIES_F]
    return f, Expect(Loc(BODIES_F, line_of(t, "(100 0 0 200 0);"), "float/inertia", index=()),
                     found=[word("5")], mentions=[word("6")])


@variant("wrong size: 6x5 stiffness matrix for a 6-DOF body (mooring order0)")
def _():
    f = base()
    t = f[FORCES_F]
    t = (t.replace("(4000 0 0 0 0 0)", "(4000 0 0 0 0)").replace("(0 4000 0 0 0 0)", "(0 4000 0 0 0)")
          .replace("(0 0 9000 0 0 0)", "(0 0 9000 0 0)").replace("(0 0 0 3000 0 0)", "(0 0 0 3000 0)")
          .replace("(0 0 0 0 3500 0)", "(0 0 0 0 3500)").replace("(0 0 0 0 0 2500)", "(0 0 0 0 2500)"))
    f[FORCES_F] = t
    # every row is short: the path may name the matrix or its first row, not an element of a row
    return f, Expect(Loc(FORCES_F, span(t, "    order0", ");"), "mooring/order0", index=(0,)),
                     found=[word("5")], mentions=[word("6")])


@variant("wrong size: 7 rows in a 6-DOF body's matrix (mooring order0)")
def _():
    f = sub(base(), FORCES_F, "        (0 0 0 0 0 2500)        // row yaw\n",
            "        (0 0 0 0 0 2500)        // row yaw\n        (0 0 0 0 0 1)           // row extra\n")
    t = f[FORCES_F]
    return f, Expect(Loc(FORCES_F, span(t, "    order0", ");"), "mooring/order0", index=()),
                     found=[word("7")], mentions=[word("6")])


@variant("wrong size: complex value with 3 parts (wind pitch)")
def _():
    f = sub(base(), FORCES_F, "pitch (0 -35);", "pitch (0 -35 1);")
    t = f[FORCES_F]
    # what was found: the third part, 1 (or the whole list)
    return f, Expect(Loc(FORCES_F, line_of(t, "(0 -35 1)"), "wind/values/pitch", index=(2,)),
                     found=[re.compile(r"(?<![\w.+-])1(?![\w.])|\(0 -35 1\)")])


@variant("wrong size: tabulated values shorter than the table (pump)")
def _():
    f = sub(base(), FORCES_F, "heave ((1 0) (2 0.5) (3 1));", "heave ((1 0) (2 0.5));")
    t = f[FORCES_F]
    return f, Expect(Loc(FORCES_F, line_of(t, "heave ((1 0) (2 0.5));"), "pump/values/heave", index=()),
                     found=[word("2")], mentions=[word("3")])


@variant("wrong size: hydroData excitation with 2 directions for 3")
def _():
    f = base()
    lines = HYDRO.splitlines()
    a = line_of(HYDRO, "// direction 180")
    b = line_of(HYDRO, "// exc d2 f3") + 1           # the block's closing ')'
    del lines[a - 1:b]
    t = "\n".join(lines) + "\n"
    f[HYDRO_F] = t
    return f, Expect(Loc(HYDRO_F, span(t, "excitation", ");"), "excitation", index=()),
                     found=[word("2")], mentions=[word("3")])


@variant("wrong size: hydroData addedMass with 3 frequencies for 4")
def _():
    f = base()
    lines = HYDRO.splitlines()
    a = line_of(HYDRO, "// addedMass omega 2")
    b = line_of(HYDRO, "// addedMass f3 r5") + 1
    del lines[a - 1:b]
    t = "\n".join(lines) + "\n"
    f[HYDRO_F] = t
    a = exact_line(t, "addedMass")
    return f, Expect(Loc(HYDRO_F, set(range(a, first_line_of(t, ");", a) + 1)), "addedMass", index=()),
                     found=[word("3")], mentions=[word("4")])


# ---- unknown names ------------------------------------------------------------------------------------------

@variant("unknown DOF name (spar dofs pitchh)")
def _():
    f = sub(base(), BODIES_F, "(heave surge pitch);", "(heave surge pitchh);")
    t = f[BODIES_F]
    return f, Expect(Loc(BODIES_F, line_of(t, "pitchh"), "spar/dofs", index=(2,)), found=["pitchh"])


@variant("unknown DOF name in a force (wind values surgee)")
def _():
    f = sub(base(), FORCES_F, "surge (1200 0);", "surgee (1200 0);")
    t = f[FORCES_F]
    return f, Expect(Loc(FORCES_F, line_of(t, "surgee"), "wind/values/surgee"), found=["surgee"])


@variant("unknown DOF name in a sparse matrix (mooring order1 heave/pitchh)")
def _():
    f = sub(base(), FORCES_F, "heave { heave 100; pitch 2; }", "heave { heave 100; pitchh 2; }")
    t = f[FORCES_F]
    return f, Expect(Loc(FORCES_F, line_of(t, "pitchh"), "mooring/order1/heave/pitchh"), found=["pitchh"])


@variant("unknown force name (float forces pumpp)")
def _():
    f = sub(base(), BODIES_F, "(mooring wind pump);", "(mooring wind pumpp);")
    t = f[BODIES_F]
    return f, Expect(Loc(BODIES_F, line_of(t, "pumpp"), "float/forces", index=(2,)), found=["pumpp"])


@variant("unknown body in crossBodyForces (pto sparr)")
def _():
    f = sub(base(), BODIES_F, "crossBodyForces { pto spar; }", "crossBodyForces { pto sparr; }")
    t = f[BODIES_F]
    return f, Expect(Loc(BODIES_F, line_of(t, "sparr"), "float/crossBodyForces/pto"), found=["sparr"])


@variant("unknown cross-body force name (ptoo)")
def _():
    f = sub(base(), BODIES_F, "crossBodyForces { pto spar; }", "crossBodyForces { ptoo spar; }")
    t = f[BODIES_F]
    return f, Expect(Loc(BODIES_F, line_of(t, "ptoo"), "float/crossBodyForces"), found=["ptoo"])


@variant("unknown keyword (masss instead of mass)")
def _():
    f = sub(base(), BODIES_F, "mass            1000;", "masss           1000;")
    t = f[BODIES_F]
    return f, Expect(Loc(BODIES_F, line_of(t, "masss"), "float"), found=["masss"])


@variant("unknown keyword in controlDict (writePrecission)")
def _():
    f = sub(base(), CONTROL_F, "writePrecision  10;", "writePrecission 10;")
    t = f[CONTROL_F]
    return f, Expect(Loc(CONTROL_F, line_of(t, "writePrecission")), found=["writePrecission"])


@variant("unknown output name (acceleratoin)")
def _():
    f = sub(base(), CONTROL_F, "(motion velocity acceleration);", "(motion velocity acceleratoin);")
    t = f[CONTROL_F]
    return f, Expect(Loc(CONTROL_F, line_of(t, "acceleratoin"), "outputs", index=(2,)), found=["acceleratoin"])


@variant("unknown force type (passive)")
def _():
    f = sub(base(), FORCES_F, "    type        active;\n    values      { surge", "    type        passive;\n    values      { surge")
    t = f[FORCES_F]
    return f, Expect(Loc(FORCES_F, line_of(t, "passive"), "wind/type"), found=["passive"])


@variant("unknown derivative order keyword (orderX)")
def _():
    f = sub(base(), FORCES_F, "order3      { yaw { yaw 0.5; } }", "orderX      { yaw { yaw 0.5; } }")
    t = f[FORCES_F]
    return f, Expect(Loc(FORCES_F, line_of(t, "orderX"), "mooring"), found=["orderX"])


@variant("body DOF not in its database (a consistent 5-DOF database without yaw)")
def _():
    f = base()
    f[HYDRO_F] = make_hydro(("surge", "sway", "heave", "roll", "pitch"))
    t = f[HYDRO_F]
    return f, Expect([Loc(BODIES_F, line_of(BODIES, "hydroBody       float;"), "float/hydroBody"),
                      Loc(BODIES_F, line_of(BODIES, "(surge sway heave roll pitch yaw)"), "float/dofs"),
                      Loc(HYDRO_F, line_of(t, "dofs            (surge"), "dofs")],
                     found=[word("yaw")])


@variant("wrong size: hydroData arrays for 6 DOFs under a 5-DOF dofs list")
def _():
    f = base()
    t = HYDRO.replace("dofs            (surge sway heave roll pitch yaw);", "dofs            (surge sway heave roll pitch);")
    f[HYDRO_F] = t
    return f, Expect(Loc(HYDRO_F, span(t, "hydrostaticStiffness", ");"), "hydrostaticStiffness", index=()),
                     found=[word("6")], mentions=[word("5")])


# ---- duplicates ---------------------------------------------------------------------------------------------

@variant("duplicate name: two bodies called float")
def _():
    f = sub(base(), BODIES_F, "\nspar\n{", "\nfloat\n{")
    f = sub(f, BODIES_F, "crossBodyForces { pto spar; }", "crossBodyForces { pto float; }")
    t = f[BODIES_F]
    second = [i + 1 for i, l in enumerate(t.splitlines()) if l.strip() == "float"][1]
    return f, Expect(Loc(BODIES_F, {second, second + 1}, "float"), found=["float"])


@variant("duplicate DOF (spar dofs heave twice)")
def _():
    f = sub(base(), BODIES_F, "(heave surge pitch);", "(heave surge heave);")
    t = f[BODIES_F]
    return f, Expect(Loc(BODIES_F, line_of(t, "(heave surge heave)"), "spar/dofs", index=(2,)), found=[word("heave")])


@variant("duplicate frequency (0.4 twice)")
def _():
    f = sub(base(), CONTROL_F, "(0.2 0.4 0.6);", "(0.2 0.4 0.4);")
    t = f[CONTROL_F]
    return f, Expect(Loc(CONTROL_F, line_of(t, "(0.2 0.4 0.4)"), "frequencies", index=(2,)), found=[word("0.4")])


@variant("duplicate force in a body's list (mooring twice)")
def _():
    f = sub(base(), BODIES_F, "(mooring wind pump);", "(mooring wind mooring);")
    t = f[BODIES_F]
    return f, Expect(Loc(BODIES_F, line_of(t, "(mooring wind mooring)"), "float/forces", index=(2,)), found=["mooring"])


@variant("duplicate force definition (two 'wind' in constant/forces)")
def _():
    f = sub(base(), FORCES_F, "\npto\n{", "\nwind\n{")
    f = sub(f, BODIES_F, "crossBodyForces { pto spar; }", "crossBodyForces { wind spar; }")
    t = f[FORCES_F]
    second = [i + 1 for i, l in enumerate(t.splitlines()) if l.strip() == "wind"][1]
    return f, Expect(Loc(FORCES_F, {second, second + 1}, "wind"), found=["wind"])


@variant("duplicate keyword (mass twice in float)")
def _():
    f = sub(base(), BODIES_F, "    inertia         (100 0 0 200 0 300);",
            "    mass            1200;\n    inertia         (100 0 0 200 0 300);")
    t = f[BODIES_F]
    return f, Expect(Loc(BODIES_F, line_of(t, "1200;"), "float/mass"), found=[word("mass")])


@variant("the same order given twice (order0 and stiffness in mooring)")
def _():
    f = sub(base(), FORCES_F, "    order3      { yaw { yaw 0.5; } }",
            "    order3      { yaw { yaw 0.5; } }\n    stiffness   { surge { surge 1; } }")
    t = f[FORCES_F]
    return f, Expect(Loc(FORCES_F, line_of(t, "stiffness   { surge"), "mooring/stiffness"), found=["stiffness"])


@variant("duplicate direction (45 twice)")
def _():
    f = sub(base(), CONTROL_F, "directions      (0 45 90);", "directions      (0 45 45);")
    t = f[CONTROL_F]
    return f, Expect(Loc(CONTROL_F, line_of(t, "(0 45 45)"), "directions", index=(2,)), found=[word("45")])


# ---- non-physical values ------------------------------------------------------------------------------------

@variant("non-physical: negative mass")
def _():
    f = sub(base(), BODIES_F, "mass            1000;", "mass            -1000;")
    t = f[BODIES_F]
    return f, Expect(Loc(BODIES_F, line_of(t, "-1000;"), "float/mass", index=()), found=["-1000"])


@variant("non-physical: mass nan")
def _():
    f = sub(base(), BODIES_F, "mass            1000;", "mass            nan;")
    t = f[BODIES_F]
    return f, Expect(Loc(BODIES_F, line_of(t, "mass            nan;"), "float/mass", index=()), found=[word("nan")])


@variant("non-physical: inertia with inf")
def _():
    f = sub(base(), BODIES_F, "(100 0 0 200 0 300);", "(100 0 0 inf 0 300);")
    t = f[BODIES_F]
    return f, Expect(Loc(BODIES_F, line_of(t, "(100 0 0 inf 0 300)"), "float/inertia", index=(3,)), found=[word("inf")])


@variant("non-physical: centreOfMass with 1e400")
def _():
    f = sub(base(), BODIES_F, "centreOfMass    (2 0 -1);", "centreOfMass    (2 0 1e400);")
    t = f[BODIES_F]
    return f, Expect(Loc(BODIES_F, line_of(t, "1e400"), "spar/centreOfMass", index=(2,)), found=["1e400"])


@variant("non-physical: negative frequency")
def _():
    f = sub(base(), CONTROL_F, "(0.2 0.4 0.6);", "(-0.2 0.4 0.6);")
    t = f[CONTROL_F]
    return f, Expect(Loc(CONTROL_F, line_of(t, "(-0.2 0.4 0.6)"), "frequencies", index=(0,)), found=["-0.2"])


@variant("non-physical: writePrecision 0")
def _():
    f = sub(base(), CONTROL_F, "writePrecision  10;", "writePrecision  0;")
    t = f[CONTROL_F]
    return f, Expect(Loc(CONTROL_F, line_of(t, "writePrecision  0;"), "writePrecision", index=()), found=[word("0")])


@variant("non-physical: nan in a user stiffness matrix (tether)")
def _():
    f = sub(base(), FORCES_F, "(0 1000 0)              // tether surge", "(0 nan 0)               // tether surge")
    t = f[FORCES_F]
    return f, Expect(Loc(FORCES_F, line_of(t, "// tether surge"), "tether/stiffness", index=(1, 1)), found=[word("nan")])


@variant("non-physical: inf in an active force (wind pitch)")
def _():
    f = sub(base(), FORCES_F, "pitch (0 -35);", "pitch (0 -inf);")
    t = f[FORCES_F]
    return f, Expect(Loc(FORCES_F, line_of(t, "(0 -inf)"), "wind/values/pitch", index=(1,)), found=["inf"])


@variant("non-physical: nan in hydroData damping")
def _():
    f = base()
    lines = HYDRO.splitlines()
    k = line_of(HYDRO, "// damping f1 r2")
    row = lines[k - 1]
    nums = row.split("(")[1].split(")")[0].split()
    nums[2] = "nan"
    lines[k - 1] = "        (" + " ".join(nums) + ")    // damping f1 r2"
    t = "\n".join(lines) + "\n"
    f[HYDRO_F] = t
    return f, Expect(Loc(HYDRO_F, k, "damping", index=(1, 2, 2)), found=[word("nan")])


@variant("non-physical: hydroData frequencies not increasing")
def _():
    f = base()
    t = HYDRO.replace("frequencies     (0.1 0.5 1 2);", "frequencies     (0.1 1 0.5 2);")
    f[HYDRO_F] = t
    return f, Expect(Loc(HYDRO_F, line_of(t, "(0.1 1 0.5 2)"), "frequencies", index=(2,)), found=[word("0.5")])


def symmetry_variant(name, point, value, found, mentions):
    """`symmetry VALUE;` after the float's referencePoint (moved to POINT): an error at the symmetry line."""
    def make():
        f = base()
        t = HYDRO.replace("referencePoint  (0 0 0);\n", f"referencePoint  {point};\nsymmetry        {value};\n")
        f[HYDRO_F] = t
        return f, Expect(Loc(HYDRO_F, line_of(t, f"symmetry        {value};"), "symmetry", index=()),
                         found=found, mentions=mentions)
    variant(name)(make)


symmetry_variant("bad value: hydroData symmetry yz (only none or xz)", "(0 0 0)", "yz", [word("yz")],
                 [word("none"), word("xz")])
symmetry_variant("bad value: hydroData symmetry 3", "(0 0 0)", "3", [word("3")], [word("xz")])
symmetry_variant("non-physical: hydroData symmetry xz with referencePoint off y = 0", "(0 5 0)", "xz", [word("5")],
                 ["y = 0", "referencePoint"])


# ---- ranges -------------------------------------------------------------------------------------------------

@variant("tabulated force evaluated outside its table (pump from 0.3, run at 0.2)")
def _():
    f = sub(base(), FORCES_F, "frequencies (0.1 0.5 5);", "frequencies (0.3 0.5 5);")
    t = f[FORCES_F]
    return f, Expect([Loc(FORCES_F, dict_span(t, "pump"), "pump"),
                      Loc(CONTROL_F, line_of(CONTROL, "frequencies"), "frequencies")],
                     found=[word("0.2")], mentions=["pump", word("0.3"), word("5")])


@variant("run frequency outside the hydro database (2.5 > 2)")
def _():
    f = sub(base(), CONTROL_F, "(0.2 0.4 0.6);", "(0.2 0.4 2.5);")
    t = f[CONTROL_F]
    return f, Expect([Loc(HYDRO_F, line_of(HYDRO, "frequencies     ("), "frequencies"),
                      Loc(CONTROL_F, line_of(t, "(0.2 0.4 2.5)"), "frequencies"),
                      Loc(BODIES_F, line_of(BODIES, "hydroBody"), "float/hydroBody")],
                     found=[word("2.5")], mentions=[word("float"), word("0.1"), word("2")])


@variant("run direction outside the hydro database (200 > 180)")
def _():
    f = sub(base(), CONTROL_F, "directions      (0 45 90);", "directions      (0 45 200);")
    t = f[CONTROL_F]
    return f, Expect([Loc(HYDRO_F, line_of(HYDRO, "directions      ("), "directions"),
                      Loc(CONTROL_F, line_of(t, "(0 45 200)"), "directions"),
                      Loc(BODIES_F, line_of(BODIES, "hydroBody"), "float/hydroBody")],
                     found=[word("200")], mentions=[word("float"), word("0"), word("180")])


@variant("hydro database reference point differs from the body's")
def _():
    f = base()
    t = HYDRO.replace("referencePoint  (0 0 0);", "referencePoint  (0 0 0.1);")
    f[HYDRO_F] = t
    return f, Expect([Loc(HYDRO_F, line_of(t, "referencePoint  (0 0 0.1)"), "referencePoint"),
                      Loc(BODIES_F, line_of(BODIES, "referencePoint  (0 0 0)"), "float/referencePoint")],
                     found=[word("0.1")], mentions=["referencePoint", word("float")])


# ---- singular system ----------------------------------------------------------------------------------------

def singular_spar_files() -> dict:
    """spar keeps pitch with no inertia, no pitch stiffness or damping and no coupling to it: its pitch row
    (and column) of the global matrix is zero at every frequency."""
    f = sub(base(), BODIES_F, "inertia         (50 0 0 60 0 20);", "inertia         (0 0 0 0 0 0);")
    f = sub(f, FORCES_F, "(0 0 800)               // tether pitch", "(0 0 0)                 // tether pitch")
    return f


@variant("singular system: spar pitch with no inertia, stiffness or damping")
def _():
    return singular_spar_files(), Expect(None, mentions=[word("0.2"), word("pitch"), word("spar")])


GHOST = ("\nghost\n{\n    mass            %s;\n    inertia         (0 0 0 0 0 0);\n"
         "    centreOfMass    (5 0 0);\n    dofs            (%s);\n}\n\nspar\n{")


@variant("singular system: a one-DOF body with zero inertia keeping only roll (ghost)")
def _():
    f = sub(base(), BODIES_F, "\nspar\n{", GHOST % ("1", "roll"))
    return f, Expect(None, mentions=[word("0.2"), word("ghost"), word("roll")])


@variant("singular system or bad input: a zero-mass body keeping only heave (ghost)")
def _():
    f = sub(base(), BODIES_F, "\nspar\n{", GHOST % ("0", "heave"))
    t = f[BODIES_F]
    # either the solve is singular at 0.2 in ghost heave, or the reader rejects mass 0 at its line
    return f, Expect(None, mentions=[word("0.2"), word("ghost"), word("heave")],
                     alternatives=[Expect(Loc(BODIES_F, line_of(t, "mass            0;"), "ghost/mass"),
                                          found=[word("0")])])


# ---- derived outputs (issue 4): points, sea states, power -----------------------------------------------------

POINTS_F = "constant/points"
WAVES_F = "constant/waves"
POWER_F = "constant/power"
HEADER_TEMPLATE = "FoamFile { version 2.0; format ascii; class dictionary; object %s; }\n"


def with_output(files: dict, name: str) -> dict:
    return sub(files, CONTROL_F, "outputs         (motion velocity acceleration);",
               "outputs         (motion velocity acceleration %s);" % name)


@variant("points: a point on an unknown body")
def _():
    f = with_output(base(), "points")
    f[POINTS_F] = HEADER_TEMPLATE % "points" + "deck { body raft; position (1 0 2); }\n"
    # the bodies that exist are listed (issue 7, item 6)
    return f, Expect(Loc(POINTS_F, 2, "deck/body"), found=["raft"], mentions=[word("spar"), word("float")])


def missing_output_input(output: str, fname: str):
    """A missing file that an output needs: the error stands at that output in controlDict and names both."""
    f = with_output(base(), output)
    t = f[CONTROL_F]
    return f, Expect(Loc(CONTROL_F, line_of(t, "outputs"), "outputs"), mentions=[fname, word(output)])


@variant("points: constant/points missing")
def _():
    return missing_output_input("points", POINTS_F)


@variant("waves: constant/waves missing")
def _():
    return missing_output_input("statistics", WAVES_F)


@variant("power: constant/power missing")
def _():
    return missing_output_input("power", POWER_F)


@variant("waves: a sea state without Hs")
def _():
    f = with_output(base(), "statistics")
    f[WAVES_F] = HEADER_TEMPLATE % "waves" + "storm\n{\n    spectrum JONSWAP;\n    Tp 10;\n}\n"
    return f, Expect(Loc(WAVES_F, [2, 3, 4, 5, 6], "storm"), found=["Hs"])


@variant("waves: a negative peak period")
def _():
    f = with_output(base(), "statistics")
    f[WAVES_F] = HEADER_TEMPLATE % "waves" + "storm\n{\n    spectrum JONSWAP;\n    Hs 4;\n    Tp -10;\n}\n"
    return f, Expect(Loc(WAVES_F, 6, "storm/Tp"), found=["-10"])


@variant("waves: an unknown spectrum type")
def _():
    f = with_output(base(), "statistics")
    f[WAVES_F] = HEADER_TEMPLATE % "waves" + "storm\n{\n    spectrum Jonswap;\n    Hs 4;\n    Tp 10;\n}\n"
    return f, Expect(Loc(WAVES_F, 4, "storm/spectrum"), found=["Jonswap"])


def sea(body: str) -> dict:
    """The base case with statistics and one sea state `storm` of the given body lines (line 2 is `storm`)."""
    f = with_output(base(), "statistics")
    f[WAVES_F] = HEADER_TEMPLATE % "waves" + "storm\n{\n" + body + "}\n"
    return f


# Derived spectrum parameters that overflow, underflow to 0 or are not finite (review findings 7, 8): the error
# stands at the keyword that gave them, found when the case is read (nothing written, no nan in any file).
DERIVED_SPECTRUM_PARAMETERS = [
    # (name, sea state body, the keyword on line 5, what was found, what else the message names)
    ("a wind speed whose Hs = 0.21 U^2/g overflows", "    spectrum PiersonMoskowitz;\n    windSpeed 1e200;\n",
     "windSpeed", "1e200", ["Hs"]),
    ("a wind speed and g whose Hs underflows to 0",
     "    spectrum PiersonMoskowitz;\n    windSpeed 1e-170;\n    g 1e300;\n", "windSpeed", "1e-170", ["Hs", "m0"]),
    ("an Hs whose m0 = Hs^2/16 underflows to 0", "    spectrum JONSWAP;\n    Hs 1e-200;\n    Tp 10;\n", "Hs",
     "1e-200", ["m0"]),
    ("a custom table whose m0 overflows", "    spectrum custom;\n    table ((0 0) (1e300 1e300));\n", "table", "inf",
     ["m0"]),
]
for _name, _body, _keyword, _found, _mentions in DERIVED_SPECTRUM_PARAMETERS:
    variant("waves: " + _name)(lambda body=_body, keyword=_keyword, found=_found, mentions=_mentions: (
        sea(body), Expect(Loc(WAVES_F, 5, "storm/" + keyword), found=[found], mentions=[word(m) for m in mentions])))


@variant("waves: a spectrum with no energy at the case's frequencies")
def _():
    # The base case runs 0.2 0.4 0.6 rad/s; the table's energy is between 50 and 60 rad/s.
    f = sea("    spectrum custom;\n    table ((50 1) (60 1));\n")
    return f, Expect(Loc(WAVES_F, [2, 3, 4, 5, 6], "storm"), found=["m0"], mentions=["0.2", "0.6"])


@variant("power: an absorber naming an unknown force")
def _():
    f = with_output(base(), "power")
    f[POWER_F] = HEADER_TEMPLATE % "power" + "pto\n{\n    forces (ptoo);\n}\n"
    return f, Expect(Loc(POWER_F, 4, "pto/forces"), found=["ptoo"])


# ---- database grid (issue 7, item 6: `frequencies database;`) ---- added by the "grid" stream -------------------

def database_without_hydro_body(keyword, given):
    """`<keyword> database;` in a case whose bodies have no hydroBody: an error at that controlDict entry."""
    @variant("database grid: %s database, but no body has a hydroBody" % keyword)
    def _():
        written = "%-16sdatabase;" % keyword
        f = sub(base(), CONTROL_F, given, written)
        f = sub(f, BODIES_F, "    hydroBody       float;\n", "")
        return f, Expect(Loc(CONTROL_F, line_of(f[CONTROL_F], written), keyword), found=["database"],
                         mentions=["hydroBody"])


database_without_hydro_body("frequencies", "frequencies     (0.2 0.4 0.6);")
database_without_hydro_body("directions", "directions      (0 45 90);")


@variant("database grid: frequencies database over two databases on different grids")
def _():
    f = sub(base(), CONTROL_F, "frequencies     (0.2 0.4 0.6);", "frequencies     database;")
    f = sub(f, BODIES_F, "    forces          (tether);", "    hydroBody       sparDb;\n    forces          (tether);")
    spar = make_hydro(("heave", "surge", "pitch")).replace("referencePoint  (0 0 0);", "referencePoint  (2 0 -1);")
    spar = spar.replace("frequencies     (0.1 0.5 1 2);", "frequencies     (0.1 0.5 1 3);")
    spar = spar.replace("object      float;", "object      sparDb;")
    f["constant/hydroData/sparDb"] = spar
    t = f[CONTROL_F]
    return f, Expect(Loc(CONTROL_F, line_of(t, "frequencies     database;"), "frequencies"),
                     found=["database"], mentions=["constant/hydroData/float", "constant/hydroData/sparDb",
                                                   word("2"), word("3")])


# ---- command line -------------------------------------------------------------------------------------------

# The command-line variants are run in main(): they need their own arguments.


# --------------------------------------------------------------------------------------------------------------
# oFreqDiff.
# --------------------------------------------------------------------------------------------------------------

NUM = re.compile(r"[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?")


def perturb_first_entry(path: str, rel: float) -> None:
    """Multiplies the first non-zero number inside the first `value` list of a response file by (1 + rel)."""
    with open(path) as f:
        text = f.read()
    k = text.index("value", text.index("dofs"))
    for m in NUM.finditer(text, k):
        x = float(m.group(0))
        if x != 0.0:
            y = x * (1.0 + rel)
            text = text[:m.start()] + repr(y) + text[m.end():]
            break
    else:
        raise AssertionError("test bug: no non-zero entry in %s" % path)
    with open(path, "w") as f:
        f.write(text)


def run_diff(s: Suite, name: str, a: str, b: str, want: int, extra=()):
    rc, out, err = run([s.diff, a, b] + list(extra), cwd=s.tmp)
    reasons = []
    c = crash_reason(rc, out, err)
    if c:
        reasons.append("crash: " + c)
    if rc != want:
        reasons.append("exit status %s, expected %d" % (rc, want))
    s.result(name, reasons, (out + err) if reasons else None)


# --------------------------------------------------------------------------------------------------------------

def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--bin", required=True, help="directory holding oFreq and oFreqDiff")
    ap.add_argument("-v", "--verbose", action="store_true", help="print every message, not only failing ones")
    ap.add_argument("--keep", action="store_true", help="keep the temporary directory")
    ap.add_argument("-k", dest="only", default=None, help="run only variants whose name contains this")
    args = ap.parse_args()
    bindir = os.path.abspath(args.bin)
    for exe in ("oFreq", "oFreqDiff"):
        if not os.access(os.path.join(bindir, exe), os.X_OK):
            print("FAIL setup: %s is not an executable" % os.path.join(bindir, exe))
            print("0 passed, 1 failed")
            return 1

    tmp = tempfile.mkdtemp(prefix="ofreq_bad_input_")
    t0 = time.time()
    s = Suite(bindir, tmp)
    s.verbose = args.verbose
    try:
        # ---- the base case runs -----------------------------------------------------------------------------
        basecase = os.path.join(s.newdir("base"), "case")
        write_case(basecase, BASE)
        rc, out, err = run([s.ofreq, "-case", basecase], cwd=tmp)
        reasons = []
        c = crash_reason(rc, out, err)
        if c:
            reasons.append("crash: " + c)
        if rc != 0:
            reasons.append("exit status %s, expected 0" % rc)
        for folder in ("0.2", "0.4", "0.6"):
            for q in ("motion", "velocity", "acceleration"):
                if not os.path.isfile(os.path.join(basecase, folder, q)):
                    reasons.append("no %s/%s written" % (folder, q))
        for q in ("motion", "velocity", "acceleration"):
            for body in ("float", "spar"):
                if not os.path.isfile(os.path.join(basecase, "postProcessing", q, body + ".dat")):
                    reasons.append("no postProcessing/%s/%s.dat written" % (q, body))
        s.result("base case runs (exit 0, writes 0.2 0.4 0.6 and postProcessing)", reasons, err if reasons else None)
        base_ok = not reasons
        s.result("directions in degrees (0 45 90) draw no radians warning",
                 ["warns: " + l for l in out.splitlines() if "radians" in l])

        # ---- directions that look like radians: a warning, the run goes on (issue 7, item 6) -------------------
        if not args.only or "radians" in args.only:
            rad = os.path.join(s.newdir("radians"), "case")
            f = sub(base(), CONTROL_F, "directions      (0 45 90);", "directions      (0 0.7853981634 1.5707963268);")
            write_case(rad, f)
            rc, out, err = run([s.ofreq, "-case", rad], cwd=tmp)
            warn = [l for l in out.splitlines() if "warning" in l and "radians" in l]
            reasons = [] if rc == 0 else ["exit status %s, expected 0" % rc]
            if len(warn) != 1:
                reasons.append("%d radians warnings, expected one" % len(warn))
            elif not ("degrees expected" in warn[0] and "%s:%d" % (CONTROL_F, line_of(f[CONTROL_F], "directions"))
                      in warn[0]):
                reasons.append("the warning does not say 'degrees expected' at %s:%d: %s"
                               % (CONTROL_F, line_of(f[CONTROL_F], "directions"), warn[0]))
            s.result("directions (0 0.785 1.571) draw one warning: degrees expected; these look like radians",
                     reasons, out + err if reasons else None)

        # ---- broken variants ----------------------------------------------------------------------------------
        for name, fn, kw in VARIANTS:
            if args.only and args.only not in name:
                continue
            try:
                files, expect = fn()
            except AssertionError as e:
                s.result(name, ["test bug: %s" % e])
                continue
            s.bad(name, files, expect, **kw)

        # ---- a failing re-run leaves the previous output unchanged ------------------------------------------
        if not args.only or "re-run" in args.only:
            s.bad("re-run after success: syntax error leaves previous output unchanged",
                  sub(base(), BODIES_F, "mass            1000;", "mass            1000);"),
                  Expect(Loc(BODIES_F, line_of(BODIES, "mass            1000;"), "float/mass"), found=[")"]),
                  prerun=True)
            s.bad("re-run after success: singular system leaves previous output unchanged",
                  singular_spar_files(), Expect(None, mentions=[word("0.2"), word("pitch"), word("spar")]),
                  prerun=True)
            f = sub(base(), FORCES_F, "frequencies (0.1 0.5 5);", "frequencies (0.3 0.5 5);")
            s.bad("re-run after success: tabulated force out of range leaves previous output unchanged",
                  f, Expect([Loc(FORCES_F, dict_span(f[FORCES_F], "pump"), "pump"),
                             Loc(CONTROL_F, line_of(CONTROL, "frequencies"), "frequencies")],
                            found=[word("0.2")], mentions=["pump"]),
                  prerun=True)

        # ---- command line -----------------------------------------------------------------------------------
        if not args.only or "command line" in args.only:
            s.bad("command line: unknown option -bogus", BASE, Expect(None, mentions=["-bogus"]),
                  args=["-bogus"], cwd_case=True)
            s.bad("command line: unknown option after -case", BASE, Expect(None, mentions=["-frobnicate"]),
                  args=["-case", ".", "-frobnicate"], cwd_case=True)
            missing = os.path.join(tmp, "no_such_case_dir")
            s.bad("command line: -case pointing at a missing directory", BASE,
                  Expect(None, mentions=["no_such_case_dir"]), args=["-case", missing], cwd_case=True)
            s.bad("command line: -case without a directory", BASE, Expect(None, mentions=["-case"]),
                  args=["-case"], cwd_case=True)

        # ---- oFreqDiff --------------------------------------------------------------------------------------
        if (not args.only or "oFreqDiff" in args.only) and base_ok:
            run_diff(s, "oFreqDiff: a case against itself exits 0", basecase, basecase, 0)
            copy = os.path.join(s.newdir("diff"), "case")
            shutil.copytree(basecase, copy)
            run_diff(s, "oFreqDiff: a case against an identical copy exits 0", basecase, copy, 0)

            c3 = os.path.join(s.newdir("diff_1e-3"), "case")
            shutil.copytree(basecase, c3)
            perturb_first_entry(os.path.join(c3, "0.4", "motion"), 1e-3)
            run_diff(s, "oFreqDiff: one entry changed by 1e-3 relative exits 1", basecase, c3, 1)

            c12 = os.path.join(s.newdir("diff_1e-12"), "case")
            shutil.copytree(basecase, c12)
            perturb_first_entry(os.path.join(c12, "0.4", "motion"), 1e-12)
            run_diff(s, "oFreqDiff: one entry changed by 1e-12 relative exits 0", basecase, c12, 0)

            run_diff(s, "oFreqDiff: a missing directory exits 2", basecase, os.path.join(tmp, "no_such_dir"), 2)
            run_diff(s, "oFreqDiff: a missing first directory exits 2", os.path.join(tmp, "no_such_dir"), basecase, 2)

            cbad = os.path.join(s.newdir("diff_unparsable"), "case")
            shutil.copytree(basecase, cbad)
            with open(os.path.join(cbad, "0.4", "motion"), "w") as f:
                f.write("FoamFile { version 2.0; format ascii; class bodyResponse; object motion; }\n"
                        "frequency 0.4;\ndirections (0 45 90);\nfloat\n{\n    dofs (surge sway;\n    value ((\n")
            run_diff(s, "oFreqDiff: an unparsable output file exits 2", basecase, cbad, 2)

            cbad2 = os.path.join(s.newdir("diff_garbage_number"), "case")
            shutil.copytree(basecase, cbad2)
            p = os.path.join(cbad2, "0.4", "motion")
            with open(p) as f:
                text = f.read()
            k = text.index("value", text.index("dofs"))
            m = NUM.search(text, k)
            with open(p, "w") as f:
                f.write(text[:m.start()] + "garbage" + text[m.end():])
            run_diff(s, "oFreqDiff: a word where an output number belongs exits 2", basecase, cbad2, 2)
        # ---- one convention for element indices in keyword paths -------------------------------------------
        if not args.only:
            conv = s.index_conv
            if len(conv) > 1:
                s.result("element indices in keyword paths use one convention (0- or 1-based)",
                         ["mixed: " + "; ".join("%s in %d variants (%s)" % (k, len(v), ", ".join(v))
                                                for k, v in sorted(conv.items()))])
            else:
                s.result("element indices in keyword paths use one convention (0- or 1-based)", [])
    finally:
        if args.keep:
            print("kept %s" % tmp)
        else:
            shutil.rmtree(tmp, ignore_errors=True)

    n_failed = len(s.failed)
    print("(%.1f s)" % (time.time() - t0))
    print("%d passed, %d failed" % (s.passed, n_failed))
    return 1 if n_failed else 0


if __name__ == "__main__":
    sys.exit(main())
