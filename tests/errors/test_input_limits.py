#!/usr/bin/env python3
"""Every dictionary input is bounded (issue 7, item 2, the dictionary parts).

Usage: python3 tests/errors/test_input_limits.py --bin BUILD_DIR      (BUILD_DIR holds oFreq)

Each attack is written into the bad-input suite's base case (tests/errors/test_bad_input.py) and must give, in
under 2 s of CPU time (and 30 s of wall time: a read that blocks uses no CPU): exit status 1, no crash, exactly one error line, the file relative to the case and the line where the
limit is met (and the keyword path where there is one), what was found, no raw bytes (every byte of stderr
printable ASCII), at most about 80 characters of any one token, and nothing written. The limits are those of
docs/case-format.md ("Limits"): dictionaries and lists nested at most 256 deep, at most 1024 #include directives
and 512 MB read per parsed file, $macro expansion at most 1,000,000 tokens, regular files only, #include inside
the case, keywords of at most 1024 characters, a well-formed FoamFile header.

Then files that must be read as before: a UTF-8 byte-order mark, CR-only (old Mac) and CRLF line ends give the
same results as LF; a CR-only file's error names the right line. Ends with "N passed, M failed".
"""

from __future__ import annotations

import argparse
import os
import re
import resource
import shutil
import subprocess
import sys
import tempfile
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import test_bad_input as tb  # noqa: E402

B = tb.BODIES_F
C = tb.CONTROL_F
DEPTH = 256
MAX_INCLUDES = 1024
MAX_MACRO_TOKENS = 1_000_000


def with_bodies_tail(extra: str) -> dict:
    f = tb.base()
    f[B] = tb.BODIES + extra
    return f


def lines(text: str) -> int:
    return text.count("\n") + 1


class Attack:
    """files: the case's files (None: left out); setup(case): extra work after writing them (FIFOs, links);
    where: a tb.Loc, or a regex the message must match instead; found: strings or regexes the message must show;
    absent: strings it must not show."""

    def __init__(self, files, where, found=(), absent=(), setup=None, seconds=2.0):
        self.files, self.where, self.found, self.absent, self.setup, self.seconds = \
            files, where, list(found), list(absent), setup, seconds


ATTACKS = []


def attack(name):
    def deco(fn):
        ATTACKS.append((name, fn))
        return fn
    return deco


# ---- nesting ------------------------------------------------------------------------------------------------

@attack("12,000 nested '{' (one per line)")
def _():
    n = 12000
    extra = "deep\n" + "".join("{ a\n" for _ in range(n)) + "{ }" + "}\n" * n
    f = with_bodies_tail(extra)
    first = lines(tb.BODIES)  # the line of `deep`
    # level j opens on line first + j (deep's own '{' is level 1): level 257 is refused
    return Attack(f, tb.Loc(B, first + DEPTH + 1, "deep"), found=[str(DEPTH)])


@attack("12,000 nested '(' in a value")
def _():
    n = 12000
    f = tb.sub(tb.base(), B, "mass            1000;", "mass            " + "(" * n + "1" + ")" * n + ";")
    return Attack(f, tb.Loc(B, tb.line_of(f[B], "mass            ((("), "float/mass"), found=[str(DEPTH)])


# ---- #include ------------------------------------------------------------------------------------------------

@attack("#include fan-out: 30 files each including the next twice")
def _():
    f = with_bodies_tail('#include "inc/f0"\n')
    for k in range(30):
        f["constant/inc/f%d" % k] = ('#include "f%d"\n#include "f%d"\n' % (k + 1, k + 1)) if k < 29 else "x%d 1;\n" % k
    # the (MAX_INCLUDES + 1)-th directive read: depth first, bodies' own is the first
    return Attack(f, re.compile(r"constant/inc/f\d+:[12]\b"), found=[str(MAX_INCLUDES)])


@attack("#include of 512 MB in total (90 includes of a 6 MB comment)")
def _():
    f = with_bodies_tail("".join('#include "big"\n' for _ in range(90)))
    f["constant/big"] = "// " + "x" * (6 << 20) + "\n"
    # the file that would pass 512 MB: after k files of 6 MB + 4 bytes, k * size + size > 512 MB
    size = len(f["constant/big"])
    k = (512 << 20) // size
    return Attack(f, tb.Loc(B, lines(tb.BODIES) + k), found=["512"], seconds=8.0)


@attack('#include "/etc/passwd" (an absolute path)')
def _():
    f = with_bodies_tail('#include "/etc/passwd"\n')
    return Attack(f, tb.Loc(B, lines(tb.BODIES)), found=["/etc/passwd"], absent=["root:"])


@attack('#include "../../../../../../etc/passwd" (leaves the case)')
def _():
    f = with_bodies_tail('#include "../../../../../../../../etc/passwd"\n')
    return Attack(f, tb.Loc(B, lines(tb.BODIES)), found=["etc/passwd"], absent=["root:"])


@attack("#include of a symlink inside the case that points outside it")
def _():
    f = with_bodies_tail('#include "passwd"\n')
    return Attack(f, tb.Loc(B, lines(tb.BODIES)), found=["passwd"], absent=["root:"],
                  setup=lambda case: os.symlink("/etc/passwd", os.path.join(case, "constant", "passwd")))


def fifo(rel):
    return lambda case: os.mkfifo(os.path.join(case, rel))


@attack("#include of a FIFO")
def _():
    f = with_bodies_tail('#include "pipe"\n')
    return Attack(f, tb.Loc(B, lines(tb.BODIES)), found=["constant/pipe", "FIFO"], setup=fifo("constant/pipe"))


@attack("#include of a directory")
def _():
    f = with_bodies_tail('#include "folder"\n')
    return Attack(f, tb.Loc(B, lines(tb.BODIES)), found=["constant/folder", "directory"],
                  setup=lambda case: os.mkdir(os.path.join(case, "constant", "folder")))


@attack("#include of a 2 GB sparse file")
def _():
    f = with_bodies_tail('#include "sparse"\n')

    def setup(case):
        with open(os.path.join(case, "constant", "sparse"), "wb") as s:
            s.truncate(2 << 30)
    return Attack(f, tb.Loc(B, lines(tb.BODIES)), found=["constant/sparse", "512 MB"], setup=setup)


# ---- tokens --------------------------------------------------------------------------------------------------

MAX_PARSE_TOKENS = 64 << 20


@attack("an #included file that takes the parse just over 64 Mi tokens")
def _():
    # 64 lines of 2^20 words (2 bytes each): with `x (` and the bodies' own tokens, just over the limit. The
    # tokens are counted before the file is parsed: refused in one fast pass, without building anything.
    f = with_bodies_tail('#include "big"\n')
    f["constant/big"] = "x (\n" + ("a " * (1 << 20) + "\n") * 64 + ");\n"
    return Attack(f, re.compile(r"constant/big:6[45]: "), found=[str(MAX_PARSE_TOKENS), "tokens"], seconds=4.0)


# ---- case files linked outside the case --------------------------------------------------------------------
# Every case input follows the rule of #include: a symbolic link is followed only when it resolves inside the
# case, so that a case cannot make oFreq read (and quote in a message) a file elsewhere on the machine.

SECRET = "secretKey TOP-SECRET-4242\n"


def link_outside(rel, directory=False):
    """Replaces rel (a file, or with directory=True the folder holding it) by a symbolic link to a copy outside
    the case whose file rel holds SECRET."""
    def setup(case):
        outside = os.path.join(os.path.dirname(case), "outside")
        inner = os.path.dirname(rel) if directory else rel
        p = os.path.join(case, inner)
        if directory:
            shutil.copytree(p, os.path.join(outside, inner))
            shutil.rmtree(p)
            target = os.path.join(outside, inner)
            with open(os.path.join(outside, rel), "w") as fh:
                fh.write(SECRET)
        else:
            os.makedirs(outside, exist_ok=True)
            target = os.path.join(outside, os.path.basename(rel))
            with open(target, "w") as fh:
                fh.write(SECRET)
            os.remove(p)
        os.symlink(target, p)
    return setup


for _rel in list(tb.BASE):
    attack("%s is a symbolic link to a file outside the case" % _rel)(
        lambda rel=_rel: Attack(tb.base(), tb.Loc(rel), found=["symbolic link", "outside the case"],
                                absent=["TOP-SECRET", "secretKey"], setup=link_outside(rel)))

attack("constant/hydroData is a symbolic link to a folder outside the case")(
    lambda: Attack(tb.base(), tb.Loc("constant/hydroData/float"), found=["constant/hydroData", "outside the case"],
                   absent=["TOP-SECRET", "secretKey"], setup=link_outside("constant/hydroData/float", True)))

def link_dangling_outside(rel):
    def setup(case):
        p = os.path.join(case, rel)
        os.remove(p)
        os.symlink(os.path.join(tempfile.gettempdir(), "oFreq-no-such-folder", os.path.basename(rel)), p)
    return setup


attack("constant/forces is a dangling symbolic link that points outside the case")(
    lambda: Attack(tb.base(), tb.Loc("constant/forces"), found=["symbolic link to", "outside the case"],
                   setup=link_dangling_outside("constant/forces")))

# ---- the top-level file --------------------------------------------------------------------------------------

def replace_bodies(make):
    def setup(case):
        p = os.path.join(case, B)
        os.remove(p)
        make(p)
    return setup


@attack("constant/bodies is a FIFO")
def _():
    return Attack(tb.base(), tb.Loc(B), found=["FIFO"], setup=replace_bodies(os.mkfifo))


@attack("constant/bodies is /dev/zero")
def _():
    # a link to a device outside the case is refused as outside; a device inside it as not a regular file
    return Attack(tb.base(), tb.Loc(B), found=[re.compile("device|outside the case")],
                  setup=replace_bodies(lambda p: os.symlink("/dev/zero", p)))


@attack("constant/bodies is /dev/urandom")
def _():
    return Attack(tb.base(), tb.Loc(B), found=[re.compile("device|outside the case")],
                  setup=replace_bodies(lambda p: os.symlink("/dev/urandom", p)))


@attack("constant/bodies is a directory")
def _():
    return Attack(tb.base(), tb.Loc(B), found=["directory"], setup=replace_bodies(os.mkdir))


@attack("constant/bodies is a 2 GB sparse file")
def _():
    def make(p):
        with open(p, "wb") as s:
            s.truncate(2 << 30)
    return Attack(tb.base(), tb.Loc(B), found=["512 MB"], setup=replace_bodies(make))


# ---- $macro ----------------------------------------------------------------------------------------------------

@attack("$macro doubling: l1 ($l0 $l0) ... l39")
def _():
    text = "l0 (1);\n" + "".join("l%d ($l%d $l%d);\n" % (k, k - 1, k - 1) for k in range(1, 40))
    f = tb.base()
    f[C] = tb.CONTROL + text
    # tokens of l_k: T_0 = 3 ('(' '1' ')'), T_k = 2 T_(k-1) + 2; each $l_(k-1) adds T_(k-1) tokens
    t, spent, at = 3, 0, None
    for k in range(1, 40):
        for _ in range(2):
            spent += t
            if spent > MAX_MACRO_TOKENS and at is None:
                at = k
        t = 2 * t + 2
    return Attack(f, tb.Loc(C, lines(tb.CONTROL) + at, "l%d" % at), found=["$l%d" % (at - 1), str(MAX_MACRO_TOKENS)])


@attack("$dict copies doubling: d1 { a $d0; b $d0; } ...")
def _():
    text = "d0 { x 1; }\n" + "".join("d%d { a $d%d; b $d%d; }\n" % (k, k - 1, k - 1) for k in range(1, 40))
    f = tb.base()
    f[C] = tb.CONTROL + text
    return Attack(f, re.compile(r"system/controlDict:\d+"), found=[re.compile(r"\$d\d+"), str(MAX_MACRO_TOKENS)])


# ---- tokens and messages -------------------------------------------------------------------------------------

@attack("a keyword of 2000 characters")
def _():
    f = with_bodies_tail("k" * 2000 + " { mass 1; }\n")
    return Attack(f, tb.Loc(B, lines(tb.BODIES)), found=["1024", "k" * 40])


@attack("binary bytes in a keyword and a value are escaped in the message")
def _():
    f = tb.sub(tb.base(), B, "mass            1000;", "mass            10\xe9\xff\x01;")
    return Attack(f, tb.Loc(B, tb.line_of(f[B], "mass            10"), "float/mass"), found=[r"\x"])


# ---- FoamFile headers -----------------------------------------------------------------------------------------

@attack("FoamFile (1 2);")
def _():
    f = tb.base()
    f[B] = "FoamFile (1 2);\n" + tb.BODIES[tb.BODIES.index("}\n") + 2:]
    return Attack(f, tb.Loc(B, 1, "FoamFile"), found=["FoamFile"])


@attack("FoamFile with format binary")
def _():
    f = tb.sub(tb.base(), B, "    format      ascii;", "    format      binary;")
    return Attack(f, tb.Loc(B, tb.line_of(f[B], "binary"), "FoamFile/format"), found=["binary"])


@attack("FoamFile with an unknown keyword")
def _():
    f = tb.sub(tb.base(), B, "    format      ascii;", "    format      ascii;\n    colour      red;")
    return Attack(f, tb.Loc(B, tb.line_of(f[B], "colour"), "FoamFile/colour"), found=["colour"])


@attack("FoamFile with a wrong class (hydroData in constant/bodies)")
def _():
    f = tb.sub(tb.base(), B, "    class       dictionary;", "    class       hydroData;")
    return Attack(f, tb.Loc(B, tb.line_of(f[B], "class"), "FoamFile/class"), found=["hydroData"])


# --------------------------------------------------------------------------------------------------------------

def printable_ascii(s: bytes) -> bool:
    return all(b == 10 or 32 <= b < 127 for b in s)


class Runner(tb.Suite):
    def attack(self, name, a: Attack):
        holder = self.newdir(name)
        case = os.path.join(holder, "case")
        os.makedirs(case)
        tb.write_case(case, a.files)
        if a.setup:
            a.setup(case)
        time.sleep(0.01)
        before = snapshot(holder)
        # CPU time (user + system) of oFreq, so that a loaded machine does not fail the check; a read that
        # blocks (a FIFO) uses none, and is caught by the 30 s timeout.
        used = resource.getrusage(resource.RUSAGE_CHILDREN)
        try:
            p = subprocess.run([self.ofreq, "-case", case], cwd=self.tmp, stdout=subprocess.PIPE,
                               stderr=subprocess.PIPE, timeout=30)
            rc, raw, out = p.returncode, p.stderr, p.stdout.decode("utf-8", "replace")
        except subprocess.TimeoutExpired:
            rc, raw, out = None, b"timeout after 30 s", ""
        now = resource.getrusage(resource.RUSAGE_CHILDREN)
        seconds = (now.ru_utime - used.ru_utime) + (now.ru_stime - used.ru_stime)
        err = raw.decode("utf-8", "replace")
        after = snapshot(holder)
        reasons = []
        c = tb.crash_reason(rc, "", err)
        if c:
            reasons.append("crash: " + c)
        if rc != 1:
            reasons.append("exit status %s, expected 1" % rc)
        if len(tb.error_lines(err)) != 1:
            reasons.append("%d error lines on stderr, expected exactly one" % len(tb.error_lines(err)))
        if isinstance(a.where, tb.Loc):
            why, _ = tb.check_location(err, a.where)
            if why:
                reasons.append(why)
        elif not a.where.search(err):
            reasons.append("does not match %s" % a.where.pattern)
        for f in a.found:
            if not tb.has(err, f):
                reasons.append("does not show %s" % tb.show(f))
        for f in a.absent:
            if f in err or f in out:
                reasons.append("shows %r" % f)
        if not printable_ascii(raw):
            reasons.append("prints raw bytes")
        if len(raw) > 2000:
            reasons.append("%d bytes on stderr" % len(raw))
        if seconds > a.seconds:
            reasons.append("took %.1f s of CPU time (limit %.0f s)" % (seconds, a.seconds))
        d = tb.snapshot_diff(before, after)
        if d:
            reasons.append("wrote into the case: " + d)
        self.result(name, reasons, err if (reasons or self.verbose) else None)

    def same_as_base(self, name, transform, reference):
        """The base case with every input file transformed must run and write the reference's bytes."""
        case = os.path.join(self.newdir(name), "case")
        files = {k: transform(v) for k, v in tb.BASE.items()}
        for rel, text in files.items():
            p = os.path.join(case, rel)
            os.makedirs(os.path.dirname(p), exist_ok=True)
            with open(p, "wb") as fh:
                fh.write(text.encode("latin-1"))
        self.runs_as(name, case, case, reference)

    def runs_as(self, name, run, case, reference):
        """oFreq -case run (case, or a link to it) must exit 0 and write the reference's bytes."""
        rc, out, err = tb.run([self.ofreq, "-case", run], cwd=self.tmp)
        reasons = [] if rc == 0 else ["exit status %s, expected 0" % rc]
        for q in ("0.2/motion", "0.6/acceleration", "postProcessing/motion/spar.dat"):
            a, b = os.path.join(case, q), os.path.join(reference, q)
            if not os.path.exists(a):
                reasons.append("no %s" % q)
            elif open(a, "rb").read() != open(b, "rb").read():
                reasons.append("%s differs from the reference case's" % q)
        self.result(name, reasons, err if reasons else None)

    def memory(self, name, limit_factor):
        """A 20 MB number list (10 million tokens, the reviewer's finding 6: 1.07 GB on the base) must be parsed
        within limit_factor times the file's size of peak resident memory (this run's own ru_maxrss), and, with
        the address space limited below what it needs, give "out of memory while reading" the file."""
        files = with_bodies_tail("junk (" + "1 " * 10_000_000 + ");\n")
        size = len(files[B])
        case = os.path.join(self.newdir(name), "case")
        tb.write_case(case, files)
        p = subprocess.Popen([self.ofreq, "-case", case], cwd=self.tmp, stdout=subprocess.DEVNULL,
                             stderr=subprocess.PIPE)
        err = p.stderr.read().decode("utf-8", "replace")
        _, status, usage = os.wait4(p.pid, 0)
        rc = os.waitstatus_to_exitcode(status)
        peak = usage.ru_maxrss * 1024  # kilobytes on Linux
        reasons = [] if rc == 1 else ["exit status %s, expected 1 (junk is no body)" % rc]
        if peak > limit_factor * size:
            reasons.append("peak resident memory %.0f MB, %.1f times the %.0f MB file (limit %d times)" %
                           (peak / 1e6, peak / size, size / 1e6, limit_factor))
        self.result(name + " (%.1f times the file)" % (peak / size), reasons, err if reasons else None)

        def small_address_space():
            resource.setrlimit(resource.RLIMIT_AS, (256 << 20, 256 << 20))
        p = subprocess.run([self.ofreq, "-case", case], cwd=self.tmp, stdout=subprocess.DEVNULL,
                           stderr=subprocess.PIPE, preexec_fn=small_address_space)
        err = p.stderr.decode("utf-8", "replace")
        reasons = [] if p.returncode == 1 else ["exit status %s, expected 1" % p.returncode]
        if "out of memory while reading constant/bodies" not in err:
            reasons.append("the message does not say 'out of memory while reading constant/bodies'")
        if len(tb.error_lines(err)) != 1:
            reasons.append("%d error lines on stderr, expected exactly one" % len(tb.error_lines(err)))
        self.result("the same file in a 256 MB address space: out of memory, naming the file", reasons, err)

    def linked_inside(self, name, reference):
        """The base case with every input file a symbolic link to a file elsewhere inside the case (relative and
        absolute links, one through a linked folder), run through a link to the case folder, writes the
        reference's bytes."""
        holder = self.newdir(name)
        case = os.path.join(holder, "case")
        tb.write_case(case, tb.BASE)
        store = os.path.join(case, "store")
        os.makedirs(store)
        for k, rel in enumerate(sorted(tb.BASE)):
            p = os.path.join(case, rel)
            kept = os.path.join(store, rel.replace("/", "_"))
            os.rename(p, kept)
            os.symlink(kept if k % 2 else os.path.relpath(kept, os.path.dirname(p)), p)
        os.rename(os.path.join(case, "constant", "hydroData"), os.path.join(store, "hydroData"))
        os.symlink(os.path.join("..", "store", "hydroData"), os.path.join(case, "constant", "hydroData"))
        os.symlink(case, os.path.join(holder, "link"))
        self.runs_as(name, os.path.join(holder, "link"), case, reference)


def snapshot(root):
    """tb.snapshot without reading FIFOs, devices or 2 GB sparse files (their type and size are enough)."""
    snap = {}
    for d, dirs, files in os.walk(root):
        dirs.sort()
        snap[os.path.relpath(d, root) + "/"] = ("dir", os.lstat(d).st_mtime_ns)
        for name in sorted(files):
            p = os.path.join(d, name)
            st = os.lstat(p)
            if os.path.islink(p) or not os.path.isfile(p) or st.st_size > (64 << 20):
                snap[os.path.relpath(p, root)] = ("other", st.st_mode, st.st_size, st.st_mtime_ns)
            else:
                snap[os.path.relpath(p, root)] = ("file", st.st_size, st.st_mtime_ns, open(p, "rb").read())
    return snap


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--bin", required=True, help="directory holding oFreq")
    ap.add_argument("-k", dest="only", default=None, help="run only checks whose name contains this")
    ap.add_argument("-v", "--verbose", action="store_true", help="print every message, not only failing ones")
    args = ap.parse_args()
    tmp = tempfile.mkdtemp(prefix="ofreq_input_limits_")
    s = Runner(os.path.abspath(args.bin), tmp)
    s.verbose = args.verbose
    t0 = time.time()
    try:
        for name, fn in ATTACKS:
            if args.only and args.only not in name:
                continue
            s.attack(name, fn())

        if not args.only or "line ends" in args.only:
            ref = os.path.join(s.newdir("reference"), "case")
            tb.write_case(ref, tb.BASE)
            rc, _, err = tb.run([s.ofreq, "-case", ref], cwd=tmp)
            s.result("line ends: the LF base case runs", [] if rc == 0 else ["exit status %s" % rc], err)
            s.same_as_base("line ends: a UTF-8 byte-order mark is skipped", lambda t: "\xef\xbb\xbf" + t, ref)
            s.same_as_base("line ends: CR-only (old Mac) files read as LF", lambda t: t.replace("\n", "\r"), ref)
            s.same_as_base("line ends: CRLF files read as LF", lambda t: t.replace("\n", "\r\n"), ref)
            files = tb.sub(tb.base(), B, "mass            1000;", "mass            heavy;")
            line = tb.line_of(files[B], "mass            heavy;")
            files[B] = files[B].replace("\n", "\r")
            s.bad("line ends: an error in a CR-only file names its line", files,
                  tb.Expect(tb.Loc(B, line, "float/mass"), found=["heavy"]))
            s.linked_inside("links: case files linked inside the case, through a linked case folder, are read", ref)
        if not args.only or "memory" in args.only:
            if os.environ.get("ASAN_OPTIONS") is None and "sanitize" not in s.ofreq:
                s.memory("memory: a 20 MB list of 10 million numbers", 25)
    finally:
        shutil.rmtree(tmp, ignore_errors=True)
    return tb.summary(t0, s.passed, len(s.failed))


if __name__ == "__main__":
    sys.exit(main())
