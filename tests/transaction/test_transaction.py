#!/usr/bin/env python3
"""Writes are atomic under kill -9, concurrent runs and a full disk (issue 7, item 3; docs/output.md, "Transactions").

Usage: test_transaction.py --bin BUILD_DIR --source SOURCE_DIR TEST
       (TEST: kill, stale, lock, staging, journal, recovery, signal, symlink, disk, room)

  kill     a 25-body case of 2000 frequencies (the issue's size; --frequencies N for a quicker look: about 7 minutes
           on the idle 2-core machine, 11 minutes of CPU),
           alternately written with two frequency sets (so that a write also removes the other set's folders),
           killed with SIGKILL at 20 random instants (fixed seed) of its write: each waits for the start of one of
           the three phases the journal marks, in the killed run itself (staging: the staging folder has appeared;
           commit: the journal has appeared; cleanup: it has gone), then for a random part of that phase's length on a clean
           run. No test hook in oFreq. After each kill:
           the case as oFreqDiff sees it is the old or the new output exactly, or oFreqDiff refuses it as holding an
           unfinished write; a run that fails on its input (so that only the recovery writes) leaves exactly the old
           or, when there was a journal, the new output and no staging or journal; a completed run equals a clean one.
  stale    a re-run with 3 frequencies after one with 53 removes the 50 folders of the earlier run (logged) and the
           postProcessing folder of a quantity no longer written; folders oFreq did not write are left alone.
  lock     pairs of runs on one case: the second either succeeds or refuses with "the case is being written by process
           <the first's pid>", never anything else; afterwards the case equals a clean run. oFreqDiff run during a
           write refuses the case (or, when the write has ended, agrees with a clean run).
  staging  staging folders of dead processes (and an old importer's) are removed by the next run, with a log line.
  journal  damaged or hostile journals (no end line, a path out of the case, an absolute path, another staging
           folder, an unknown step, a wrong header, binary bytes, a torn line) are one error naming the journal,
           touching nothing; a journal whose staging folder is gone is removed; 60 mutants of a good journal never
           crash oFreq or change anything outside the case.
  recovery hostile journals that would make recovery reach out of the case (the staging folder a link, or named for
           another process; a staged entry a link, or a folder holding one; a link an earlier step placed; a remove
           through a link; .old a link) are refused as damaged, naming the line, the case and the folder outside
           byte for byte as they were; a lock file hard-linked elsewhere or not a regular file is refused.
  signal   SIGTERM while a 25-body write is staging: the process removes its staging folder and ends by the signal
           (exit status 143); the case holds the old output. postProcessing swapped for a link out of the case while
           the write stages: refused when the step runs, nothing written through it, the done steps undone.
  symlink  a link out of the case (postProcessing, postProcessing/motion, a frequency folder, a dangling one, an
           importer's constant/hydroData) is refused with one message naming it, nothing written anywhere; links
           inside the case, and a case folder that is itself a link, are written through.
  disk     on a 2 MB tmpfs: a run whose output does not fit fails with "No space left on device" and leaves the
           previous output byte for byte; on a read-only bind mount a run fails with "Read-only file system"; an
           importer whose rename of constant/bodies fails (a mount point) leaves the case as it was. Needs root
           (mount); skipped (exit 77) otherwise.
  room     a run bigger than the free space (4 MB tmpfs, 20000 frequencies; 64 MB, 1e7 frequencies) or the free inodes
           (200) is refused before anything is solved, naming the estimate and what is free, nothing written; a run
           on a file system that just holds its real output is not refused (the estimate is a lower bound).
           Needs root; skipped otherwise.
Every expectation comes from the specification (docs/output.md), never from what the program printed before.
"""

from __future__ import annotations

import argparse
import hashlib
import os
import random
import shutil
import signal
import stat
import subprocess
import sys
import tempfile
import threading
import time

SKIP = 77
failures: list[str] = []


def check(ok: bool, what: str) -> None:
    print(("ok    " if ok else "FAIL  ") + what, flush=True)
    if not ok:
        failures.append(what)


def run(cmd: list[str], timeout: float = 300) -> subprocess.CompletedProcess:
    return subprocess.run(cmd, capture_output=True, text=True, timeout=timeout)


def make_case(args, path: str, bodies: int, frequencies: int, directions: int = 2, db_frequencies: int = 20) -> None:
    subprocess.run([sys.executable, os.path.join(args.source, "bench", "make_large_case.py"), path,
                    "--bodies", str(bodies), "--frequencies", str(frequencies), "--directions", str(directions),
                    "--db-frequencies", str(db_frequencies)], check=True)


def set_control(case: str, number: int, end: float = 3.9, outputs: str = "motion", directions: int = 2) -> None:
    step = 180.0 / (directions + 1)
    with open(os.path.join(case, "system", "controlDict"), "w") as o:
        o.write("FoamFile { version 2.0; format ascii; class dictionary; object controlDict; }\n")
        o.write("frequencies { start 0.1; end %r; number %d; }\n" % (end, number))
        o.write("directions (%s);\n" % " ".join("%g" % (step * (k + 1)) for k in range(directions)))
        o.write("outputs (%s);\nwritePrecision 8;\n" % outputs)


def tree(root: str) -> dict:
    """Every file's bytes (hashed) and every folder, relative to root."""
    out = {}
    for d, dirs, files in os.walk(root):
        for n in dirs + files:
            p = os.path.join(d, n)
            if os.path.islink(p):  # a link is recorded, never followed
                out[os.path.relpath(p, root)] = "link to " + os.readlink(p)
        for n in dirs:
            out[os.path.relpath(os.path.join(d, n), root) + "/"] = "dir"
        for n in files:
            p = os.path.join(d, n)
            if os.path.islink(p):
                continue
            with open(p, "rb") as f:
                out[os.path.relpath(p, root)] = hashlib.sha1(f.read()).hexdigest()
    return out


_trees: dict[str, dict] = {}


def ref_tree(root: str) -> dict:
    """tree() of a reference case, which the tests never change."""
    if root not in _trees:
        _trees[root] = outputs_of(tree(root))
    return _trees[root]


def outputs_of(t: dict) -> dict:
    """The outputs in a tree: everything but the inputs and the lock file."""
    return {k: v for k, v in t.items() if not k.startswith(("system", "constant", ".oFreq-lock"))}


def without_lock(t: dict) -> dict:
    """A tree without the lock file, whose content (the last writer's pid) every write renews."""
    return {k: v for k, v in t.items() if k != ".oFreq-lock"}


def debris(case: str) -> list[str]:
    return sorted(n for n in os.listdir(case) if n.startswith((".oFreq-staging-", ".import-staging-", ".oFreq-journal")))


def diff(args, a: str, b: str) -> subprocess.CompletedProcess:
    return run([os.path.join(args.bin, "oFreqDiff"), a, b, "-rtol", "0", "-atol", "0"])


# ------------------------------------------------------------------------------------------------------------ kill

def watch_journal(case: str, start: float, stop: threading.Event, times: dict) -> None:
    journal = os.path.join(case, ".oFreq-journal")
    while not stop.is_set():
        if "staging" not in times and any(n.startswith(".oFreq-staging-") for n in os.listdir(case)):
            times["staging"] = time.monotonic() - start
        there = os.path.exists(journal)
        if there and "appear" not in times:
            times["appear"] = time.monotonic() - start
        if not there and "appear" in times and "gone" not in times:
            times["gone"] = time.monotonic() - start
        time.sleep(0.0005)


def start_run(args, case: str) -> tuple[subprocess.Popen, float]:
    """Starts oFreq and returns when it has solved (its log says so just before it writes)."""
    p = subprocess.Popen([os.path.join(args.bin, "oFreq"), "-case", case, "-threads", "2"], stdout=subprocess.PIPE,
                         stderr=subprocess.PIPE, text=True)
    for line in p.stdout:
        if "(all frequencies solved)" in line:
            # The rest of the log is drained meanwhile: a full pipe would stop oFreq before it writes.
            p.drain = threading.Thread(target=lambda: p.stdout.read())
            p.drain.start()
            return p, time.monotonic()
    p.wait()
    raise RuntimeError("oFreq ended before it solved: " + p.stderr.read())


def finish_run(p: subprocess.Popen) -> tuple[int, str, str]:
    err = p.stderr.read()
    p.wait(timeout=300)
    p.drain.join()
    return p.returncode, "", err


def test_kill(args, work: str) -> None:
    rng = random.Random(20260707)
    nf = args.frequencies
    configs = {"A": (nf, 3.9), "B": (nf - nf // 20, 3.7)}   # B's folders differ from A's: a write removes the other's
    refs = {}
    for name, (number, end) in configs.items():
        ref = os.path.join(work, "ref" + name)
        make_case(args, ref, 25, number)
        set_control(ref, number, end)
        r = run([os.path.join(args.bin, "oFreq"), "-case", ref, "-threads", "2"])
        check(r.returncode == 0, "kill: the clean run %s succeeds %s" % (name, r.stderr.strip()))
        refs[name] = ref
    case = os.path.join(work, "case")
    shutil.copytree(refs["A"], case)
    set_control(case, *configs["A"])
    current = "A"
    # The phases of a write, timed on one clean write of B over A (relative to the end of the solve).
    timing = os.path.join(work, "timing")
    shutil.copytree(case, timing)
    set_control(timing, *configs["B"])
    p, t0 = start_run(args, timing)
    stop, times = threading.Event(), {}
    watcher = threading.Thread(target=watch_journal, args=(timing, t0, stop, times))
    watcher.start()
    code, _, err = finish_run(p)
    end = time.monotonic() - t0
    stop.set()
    watcher.join()
    check(code == 0 and "appear" in times and "gone" in times,
          "kill: the timed write succeeds and its journal is seen (%s) %s" % (times, err.strip()))
    if failures:
        return
    # Each kill waits for the start of its phase in the killed run itself (the solve's end, the journal's
    # appearance, its removal), then for a random part of that phase's length on the clean run.
    phases = [("staging", times["appear"] - times.get("staging", 0.0)), ("commit", times["gone"] - times["appear"]),
              ("cleanup", end - times["gone"])]
    print("      write phases on a clean run (s): staging %.3f, commit %.3f, cleanup %.3f" % tuple(d for _, d in phases))
    seen: dict[str, int] = {}
    broken = os.path.join(work, "brokenControlDict")
    journal = os.path.join(case, ".oFreq-journal")
    for k in range(args.kills):
        phase, length = phases[k % 3]
        delay = rng.uniform(0, length)
        new = "B" if current == "A" else "A"
        set_control(case, *configs[new])
        p, _ = start_run(args, case)
        t = time.monotonic()
        if phase == "staging":  # the staging folder appears once the earlier outputs have been looked at
            while p.poll() is None and not [n for n in debris(case) if n.startswith(".oFreq-staging-")] and \
                    time.monotonic() - t < 60:
                time.sleep(0.0002)
        else:
            while p.poll() is None and not os.path.exists(journal) and time.monotonic() - t < 60:
                time.sleep(0.0002)
        if phase == "cleanup":
            while p.poll() is None and os.path.exists(journal) and time.monotonic() - t < 60:
                time.sleep(0.0002)
        time.sleep(delay)
        p.send_signal(signal.SIGKILL)
        finish_run(p)
        left = debris(case)
        where = ("commit" if ".oFreq-journal" in left else "staging/cleanup" if left else "before/after")
        seen[where] = seen.get(where, 0) + 1
        tag = "kill %d (%.3f s into %s; found %s)" % (k + 1, delay, phase, where)
        # What oFreqDiff sees now: the old or the new output, or a refusal of the unfinished write.
        d_old = diff(args, case, refs[current])
        if ".oFreq-journal" in left:
            check(d_old.returncode == 2 and "unfinished write" in d_old.stderr,
                  tag + ": oFreqDiff refuses the case with its unfinished write")
        else:
            check(d_old.returncode == 0 or diff(args, case, refs[new]).returncode == 0,
                  tag + ": oFreqDiff sees the old or the new output exactly")
        # The next run recovers before it reads the case; failing on its input, it writes nothing else.
        shutil.copy(os.path.join(case, "system", "controlDict"), broken)
        with open(os.path.join(case, "system", "controlDict"), "a") as o:
            o.write("bogusKeyword 1;\n")
        r = run([os.path.join(args.bin, "oFreq"), "-case", case])
        shutil.copy(broken, os.path.join(case, "system", "controlDict"))
        check(r.returncode == 1 and "bogusKeyword" in r.stderr, tag + ": the failing run stops on its input")
        if left:
            check("recovered the case" in r.stdout, tag + ": the next run logs its recovery")
        check(debris(case) == [], tag + ": no staging folder or journal is left (%s)" % debris(case))
        view = outputs_of(tree(case))
        expect = [ref_tree(refs[new])] if ".oFreq-journal" in left else [ref_tree(refs[current]), ref_tree(refs[new])]
        check(view in expect, tag + ": after the recovery the case holds exactly the %s output" %
              ("new" if len(expect) == 1 else "old or the new"))
        # A completed run equals a clean one.
        r = run([os.path.join(args.bin, "oFreq"), "-case", case, "-threads", "2"])
        check(r.returncode == 0, tag + ": the completed run succeeds %s" % r.stderr.strip())
        d = diff(args, case, refs[new])
        check(d.returncode == 0 and debris(case) == [], tag + ": the completed run equals a clean run (oFreqDiff: %s)"
              % d.stdout.strip().splitlines()[-1:])
        current = new
    print("      kills found the case in: %s" % seen)
    check(seen.get("commit", 0) > 0 and seen.get("staging/cleanup", 0) > 0,
          "kill: kills landed while the journal existed and while only a staging folder did")


# ------------------------------------------------------------------------------------------------------------ stale

def test_stale(args, work: str) -> None:
    case, ref = os.path.join(work, "case"), os.path.join(work, "ref")
    make_case(args, case, 2, 53)
    set_control(case, 53, outputs="motion velocity acceleration")
    r = run([os.path.join(args.bin, "oFreq"), "-case", case])
    check(r.returncode == 0, "stale: the 53-frequency run succeeds")
    before = sorted(n for n in os.listdir(case) if n[0].isdigit())
    check(len(before) == 53, "stale: it wrote 53 frequency folders")
    # What oFreq did not write: a user's folder named like a frequency, a frequency folder with a user's file added,
    # an OpenFOAM-style 0 folder, a user's postProcessing folder, and a user's file in an oFreq postProcessing folder.
    os.makedirs(os.path.join(case, "0.25"))
    with open(os.path.join(case, "0.25", "notes"), "w") as o:
        o.write("my notes\n")
    mixed = before[10]
    with open(os.path.join(case, mixed, "myField"), "w") as o:
        o.write("FoamFile { class volScalarField; }\n")
    os.makedirs(os.path.join(case, "0"))
    with open(os.path.join(case, "0", "U"), "w") as o:
        o.write("FoamFile\n{\n    version     2.0;\n    format      ascii;\n    class       volVectorField;\n}\n")
    os.makedirs(os.path.join(case, "postProcessing", "myProbe"))
    with open(os.path.join(case, "postProcessing", "myProbe", "p.dat"), "w") as o:
        o.write("# oFreq lookalike\n")
    with open(os.path.join(case, "postProcessing", "acceleration", "README"), "w") as o:
        o.write("my own file\n")
    set_control(case, 3, outputs="motion")
    r = run([os.path.join(args.bin, "oFreq"), "-case", case])
    check(r.returncode == 0, "stale: the 3-frequency re-run succeeds %s" % r.stderr.strip())
    after = sorted(n for n in os.listdir(case) if n[0].isdigit())
    shutil.copytree(case, ref, ignore=lambda d, names: [n for n in names if d == case and n not in ("system", "constant")])
    r2 = run([os.path.join(args.bin, "oFreq"), "-case", ref])
    fresh = sorted(n for n in os.listdir(ref) if n[0].isdigit())
    check(len(fresh) == 3, "stale: a clean 3-frequency run writes 3 folders")
    check(sorted(after) == sorted(fresh + ["0", "0.25", mixed]),
          "stale: the re-run leaves its 3 folders and the 3 oFreq did not wholly write (found %d: %s)"
          % (len(after), after[:8]))
    removed = [n for n in before if n not in after]
    check(all(("removing %s: written by an earlier oFreq run" % n) in r.stdout for n in removed) and len(removed) >= 49,
          "stale: each of the %d removed folders is logged" % len(removed))
    check(not os.path.exists(os.path.join(case, "postProcessing", "velocity")),
          "stale: postProcessing/velocity of the earlier run is removed")
    check("removing postProcessing/velocity" in r.stdout, "stale: its removal is logged")
    check(os.path.exists(os.path.join(case, "postProcessing", "acceleration", "README")) and
          os.path.exists(os.path.join(case, "postProcessing", "myProbe", "p.dat")),
          "stale: postProcessing folders holding files oFreq did not write are left alone")
    check(open(os.path.join(case, "0.25", "notes")).read() == "my notes\n" and
          os.path.exists(os.path.join(case, mixed, "myField")) and os.path.exists(os.path.join(case, "0", "U")),
          "stale: folders oFreq did not write are left alone")
    shutil.rmtree(os.path.join(case, mixed))
    shutil.rmtree(os.path.join(case, "0.25"))
    shutil.rmtree(os.path.join(case, "0"))
    d = diff(args, case, ref)
    check(d.returncode == 0, "stale: oFreqDiff finds the re-run equal to a clean run (%s)" % d.stdout.strip()[-200:])


# ------------------------------------------------------------------------------------------------------------- lock

def test_lock(args, work: str) -> None:
    case, ref = os.path.join(work, "case"), os.path.join(work, "ref")
    make_case(args, case, 2, 300)
    shutil.copytree(case, ref)
    check(run([os.path.join(args.bin, "oFreq"), "-case", ref]).returncode == 0, "lock: the clean run succeeds")
    exe = [os.path.join(args.bin, "oFreq"), "-case", case, "-threads", "1"]
    refused = readerRefused = 0
    for k in range(args.pairs):
        a = subprocess.Popen(exe, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        if k % 2:  # the second starts while the first writes (its staging folder exists)
            t = time.monotonic()
            while a.poll() is None and not debris(case) and time.monotonic() - t < 30:
                time.sleep(0.0005)
        if k % 2 and a.poll() is None:  # a reader meanwhile refuses the case, or reads a whole one
            d = diff(args, case, ref)
            ok = d.returncode == 0 or (d.returncode == 2 and (
                ("the case is being written by process %d" % a.pid) in d.stderr or
                "the case was written while oFreqDiff read it" in d.stderr))
            check(ok, "lock: pair %d: oFreqDiff during the write refuses or agrees (%d: %s)"
                  % (k + 1, d.returncode, d.stderr.strip()[:200]))
            readerRefused += d.returncode == 2
        b = subprocess.Popen(exe, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        results = []
        for p, other in ((a, b), (b, a)):
            out, err = p.communicate(timeout=300)
            results.append((p.returncode, err.strip(), other.pid))
        for code, err, other in results:
            ok = code == 0 or (code == 1 and err.count("\n") == 0 and err.startswith("oFreq: error: ") and
                               ("the case is being written by process %d (run again when it has ended)" % other) in err)
            check(ok, "lock: pair %d: a run succeeds or refuses naming the other's process (%d: %s)" % (k + 1, code, err))
            refused += code == 1
        check(any(code == 0 for code, _, _ in results), "lock: pair %d: one of the two runs writes" % (k + 1))
        check(debris(case) == [] and diff(args, case, ref).returncode == 0,
              "lock: pair %d: the case equals a clean run, with no staging left" % (k + 1))
    check(refused > 0, "lock: %d of %d pairs overlapped and the second run refused" % (refused, args.pairs))
    check(readerRefused > 0, "lock: oFreqDiff refused the case %d times while it was written" % readerRefused)


# ---------------------------------------------------------------------------------------------------------- staging

def dead_pid() -> int:
    p = subprocess.Popen(["true"])
    p.wait()
    return p.pid


def test_staging(args, work: str) -> None:
    case = os.path.join(work, "case")
    make_case(args, case, 2, 10)
    check(run([os.path.join(args.bin, "oFreq"), "-case", case]).returncode == 0, "staging: the first run succeeds")
    before = tree(case)
    pid1, pid2 = dead_pid(), dead_pid()
    left = [".oFreq-staging-%d" % pid1, ".import-staging-%d" % pid2]
    for n in left:
        os.makedirs(os.path.join(case, n, "0", "0.1"))
        with open(os.path.join(case, n, "0", "0.1", "motion"), "w") as o:
            o.write("half written" * 1000)
    r = run([os.path.join(args.bin, "oFreq"), "-case", case])
    check(r.returncode == 0, "staging: the next run succeeds %s" % r.stderr.strip())
    check(debris(case) == [], "staging: the dead runs' staging folders are gone (%s)" % debris(case))
    for n, pid in zip(left, (pid1, pid2)):
        check("recovered the case: removed %s, left by process %d" % (n, pid) in r.stdout,
              "staging: the removal of %s is logged" % n)
    check(outputs_of(tree(case)) == outputs_of(before), "staging: the outputs are those of a clean run")
    # A failing run recovers too (before it reads the case), and a journal-free staging never reaches oFreqDiff.
    os.makedirs(os.path.join(case, ".oFreq-staging-%d" % pid1, "0"))
    with open(os.path.join(case, "system", "controlDict"), "a") as o:
        o.write("bogusKeyword 1;\n")
    r = run([os.path.join(args.bin, "oFreq"), "-case", case])
    check(r.returncode == 1 and debris(case) == [] and "recovered the case" in r.stdout,
          "staging: a run that fails on its input still removes a dead run's staging folder")


# ---------------------------------------------------------------------------------------------------------- symlink

def test_symlink(args, work: str) -> None:
    outside = os.path.join(work, "etc")
    os.makedirs(outside)
    with open(os.path.join(outside, "passwd"), "w") as o:
        o.write("root:x:0:0\n")
    base = os.path.join(work, "base")
    make_case(args, base, 2, 3)
    names = None
    # (what is made a link, where to, whether it is refused before the solve, the path the message names)
    variants = [("postProcessing", outside, True, "postProcessing"),
                ("postProcessing/motion", outside, False, "postProcessing/motion"),
                ("FREQ", outside, True, "FREQ"),
                ("postProcessing", "/nonexistent-oFreq-dir", True, "postProcessing")]
    for k, (link, to, early, named) in enumerate(variants):
        case = os.path.join(work, "case%d" % k)
        shutil.copytree(base, case, symlinks=True)
        if names is None:
            r = run([os.path.join(args.bin, "oFreq"), "-case", case])
            names = sorted(n for n in os.listdir(case) if n[0].isdigit())
            shutil.rmtree(case)
            shutil.copytree(base, case, symlinks=True)
        link, named = link.replace("FREQ", names[0]), named.replace("FREQ", names[0])
        os.makedirs(os.path.dirname(os.path.join(case, link)), exist_ok=True)
        os.symlink(to, os.path.join(case, link))
        before, outside_before = tree(case), tree(outside)
        r = run([os.path.join(args.bin, "oFreq"), "-case", case])
        tag = "symlink: %s -> %s" % (link, to)
        check(r.returncode == 1 and r.stderr.count("\n") == 1 and
              ("%s in the case is a symbolic link to %s, outside the case" % (named, to)) in r.stderr,
              tag + ": refused with one message naming the link (%s)" % r.stderr.strip()[:300])
        check(("all frequencies solved" in r.stdout) != early,
              tag + ": refused " + ("before the solve" if early else "when writing"))
        check(tree(case) == before and tree(outside) == outside_before,
              tag + ": nothing written, in the case or where the link points")
    # Links that stay inside the case are written through; the case folder itself may be a link.
    case = os.path.join(work, "inside")
    shutil.copytree(base, case, symlinks=True)
    os.makedirs(os.path.join(case, "results"))
    os.symlink("results", os.path.join(case, "postProcessing"))
    alias = os.path.join(work, "alias")
    os.symlink(case, alias)
    r = run([os.path.join(args.bin, "oFreq"), "-case", alias])
    check(r.returncode == 0 and os.path.isfile(os.path.join(case, "results", "motion", "b0.dat")) and
          os.path.islink(os.path.join(case, "postProcessing")),
          "symlink: a case reached through a link, with postProcessing a link inside it, is written (%s)"
          % r.stderr.strip())
    # An importer refuses a link out of the case too.
    data = os.path.join(args.source, "tests", "importers", "wamit", "data", "mss_tanker_wamit")
    case = os.path.join(work, "import")
    os.makedirs(os.path.join(case, "constant"))
    os.symlink(outside, os.path.join(case, "constant", "hydroData"))
    before, outside_before = tree(case), tree(outside)
    r = run([os.path.join(args.bin, "wamitToOFreq"), "-case", case, os.path.join(data, "tanker")])
    check(r.returncode == 1 and "constant/hydroData in the case is a symbolic link to" in r.stderr and
          tree(case) == before and tree(outside) == outside_before,
          "symlink: an importer refuses constant/hydroData -> outside, writing nothing (%s)" % r.stderr.strip()[:300])


# ---------------------------------------------------------------------------------------------------------- journal

def test_journal(args, work: str) -> None:
    """The journal is read at a trust boundary: a damaged or hostile one is an error that touches nothing."""
    base = os.path.join(work, "base")
    make_case(args, base, 2, 3)
    check(run([os.path.join(args.bin, "oFreq"), "-case", base]).returncode == 0, "journal: the first run succeeds")
    outside = os.path.join(work, "outside")
    os.makedirs(outside)
    with open(os.path.join(outside, "victim"), "w") as o:
        o.write("keep me\n")
    pid = dead_pid()
    staging = ".oFreq-staging-%d" % pid
    folder = sorted(n for n in os.listdir(base) if n[0].isdigit())[0]

    def journal_case(k: int, text: bytes) -> str:
        case = os.path.join(work, "case%d" % k)
        shutil.copytree(base, case)
        shutil.copytree(os.path.join(case, folder), os.path.join(case, staging, "0"))
        os.makedirs(os.path.join(case, staging, ".old"))
        with open(os.path.join(case, ".oFreq-journal"), "wb") as o:
            o.write(text)
        return case

    head = "oFreq journal 1\nprocess %d\nstaging %s\n" % (pid, staging)
    good = head + "place 0 %s\nend\n" % folder
    damaged = [("no end line", head + "place 0 %s\n" % folder),
               ("a path out of the case", head + "place 0 ../outside/victim\nend\n"),
               ("an absolute path", head + "remove 0 %s\nend\n" % os.path.join(outside, "victim")),
               ("another staging folder", good.replace("staging " + staging, "staging ../outside")),
               ("an unknown step", head + "chmod 0 %s\nend\n" % folder),
               ("a wrong header", good.replace("oFreq journal 1", "oFreq journal 9")),
               ("binary bytes", head + "place \x00\xff 0.1\nend\n"),
               ("a torn last line", head + "place 0 %s" % folder)]
    for k, (what, text) in enumerate(damaged):
        case = journal_case(k, text.encode("latin-1"))
        before, outside_before = tree(case), tree(outside)
        r = run([os.path.join(args.bin, "oFreq"), "-case", case])
        check(r.returncode == 1 and r.stderr.count("\n") == 1 and "damaged journal .oFreq-journal (line" in r.stderr
              and "\x00" not in r.stderr and "\xff" not in r.stderr,
              "journal: %s: one message naming the damaged journal (%s)" % (what, r.stderr.strip()[:200]))
        check(tree(case) == before and tree(outside) == outside_before, "journal: %s: nothing touched" % what)
        d = diff(args, case, base)
        check(d.returncode == 2 and "unfinished write" in d.stderr, "journal: %s: oFreqDiff refuses the case" % what)
    # A journal without its staging folder is dropped (its steps cannot be redone), with a log line.
    case = journal_case(len(damaged), good.encode())
    shutil.rmtree(os.path.join(case, staging))
    r = run([os.path.join(args.bin, "oFreq"), "-case", case])
    check(r.returncode == 0 and "removed the journal .oFreq-journal of process %d" % pid in r.stdout and
          debris(case) == [], "journal: one whose staging folder is gone is removed, logged")
    # Mutants of a good journal (byte flips, truncations, insertions; fixed seed): never a crash, never a change
    # outside the case, and the case afterwards holds no journal or is refused with one message.
    rng = random.Random(7)
    for k in range(60):
        data = bytearray(good.encode())
        for _ in range(rng.randint(1, 4)):
            op, at = rng.random(), rng.randrange(len(data))
            if op < 0.5:
                data[at] = rng.randrange(256)
            elif op < 0.75:
                del data[at:]
                if not data:
                    data = bytearray(b"x")
            else:
                data[at:at] = bytes(rng.choice([b"/", b"..", b"\n", b" ", b"\x00", b"9" * 30]))
        case = journal_case(100 + k, bytes(data))
        outside_before = tree(outside)
        r = run([os.path.join(args.bin, "oFreq"), "-case", case])
        ok = r.returncode in (0, 1) and (r.returncode == 0 or r.stderr.count("\n") == 1)
        check(ok and tree(outside) == outside_before and (r.returncode == 1 or debris(case) == []),
              "journal: mutant %d: exit %d, no crash, nothing outside changed (%s)" % (k, r.returncode,
                                                                                    r.stderr.strip()[:160]))
        shutil.rmtree(case)


# --------------------------------------------------------------------------------------------------------- recovery

def test_recovery(args, work: str) -> None:
    """Recovery never reads, moves, creates or deletes anything outside the case (review findings 1a, 1b), and the
    lock file is never one that is linked elsewhere (finding 3). Each hostile journal is refused as damaged, naming
    its line, with the case and the folder outside byte for byte as they were."""
    base = os.path.join(work, "base")
    shutil.copytree(os.path.join(args.source, "cases", "singleBody"), base)
    shutil.rmtree(os.path.join(base, "1"), ignore_errors=True)
    ofreq = os.path.join(args.bin, "oFreq")

    def journal(pid: int, staging: str, steps: list[str]) -> str:
        return "oFreq journal 1\nprocess %d\nstaging %s\n%send\n" % (pid, staging, "".join(s + "\n" for s in steps))

    def hostile(k: int, what: str, line: int, setup) -> None:
        root = os.path.join(work, "r%d" % k)
        case, outside = os.path.join(root, "case"), os.path.join(root, "outside")
        shutil.copytree(base, case)
        os.makedirs(outside)
        with open(os.path.join(outside, "0"), "w") as o:
            o.write("precious\n")
        os.makedirs(os.path.join(outside, ".old", "r1"))
        with open(os.path.join(outside, ".old", "r1", "keep"), "w") as o:
            o.write("other\n")
        with open(os.path.join(outside, "victim"), "w") as o:
            o.write("keep me\n")
        with open(os.path.join(case, ".oFreq-journal"), "w") as o:
            o.write(setup(case, outside))
        before, outside_before = tree(case), tree(outside)
        r = run([ofreq, "-case", case])
        tag = "recovery: %s" % what
        check(r.returncode == 1 and r.stderr.count("\n") == 1 and
              ("damaged journal .oFreq-journal (line %d:" % line) in r.stderr and "recovered" not in r.stdout,
              tag + ": refused, one message naming the journal's line %d (exit %d: %s)"
              % (line, r.returncode, r.stderr.strip()[:300]))
        check(tree(outside) == outside_before, tag + ": the folder outside is byte for byte as it was")
        after = without_lock(tree(case))  # the lock file, which the refusing run created (docs/output.md)
        check(after == without_lock(before), tag + ": the case is unchanged (%s)"
              % sorted(set(after.items()) ^ set(without_lock(before).items()))[:4])

    # Finding 1a as the review wrote it: the staging folder is a link to a folder outside.
    def staging_link(case, outside):
        os.symlink(outside, os.path.join(case, ".oFreq-staging-4242"))
        return journal(4242, ".oFreq-staging-4242", ["place 0 stolen", "remove 1 README.md"])

    # Finding 1b as the review wrote it: a real staging folder whose entry 0 is a link out of the case.
    def entry_link(case, outside):
        st = os.path.join(case, ".oFreq-staging-4242")
        os.makedirs(st)
        os.symlink(outside, os.path.join(st, "0"))
        with open(os.path.join(st, "1"), "w") as o:
            o.write("pwned\n")
        return journal(4242, ".oFreq-staging-4242",
                       ["place 0 postProcessing", "mkdir postProcessing/sub", "place 1 postProcessing/sub/pwned"])

    # The staging folder a link to a folder inside the case: still not the staging folder the writer made.
    def staging_link_inside(case, outside):
        os.makedirs(os.path.join(case, "mine", "0"))
        os.symlink("mine", os.path.join(case, ".oFreq-staging-4242"))
        return journal(4242, ".oFreq-staging-4242", ["place 0 stolen"])

    # A staging folder named for another process than the journal's.
    def other_pid(case, outside):
        os.makedirs(os.path.join(case, ".oFreq-staging-4343", "0"))
        return journal(4242, ".oFreq-staging-4343", ["place 0 stolen"])

    # A staged folder holding a link out of the case, which a later step of the same journal writes through.
    def nested_link(case, outside):
        st = os.path.join(case, ".oFreq-staging-4242")
        os.makedirs(os.path.join(st, "0"))
        os.symlink(outside, os.path.join(st, "0", "sub"))
        with open(os.path.join(st, "1"), "w") as o:
            o.write("pwned\n")
        return journal(4242, ".oFreq-staging-4242", ["place 0 postProcessing", "place 1 postProcessing/sub/pwned"])

    # A link placed by an earlier step, through which a later remove would move a file from outside into the case.
    def placed_link_remove(case, outside):
        st = os.path.join(case, ".oFreq-staging-4242")
        os.makedirs(st)
        os.symlink(outside, os.path.join(st, "0"))
        return journal(4242, ".oFreq-staging-4242", ["place 0 postProcessing", "remove 0 postProcessing/victim"])

    # A remove whose parent is a link out of the case (there before the run).
    def remove_through_link(case, outside):
        os.makedirs(os.path.join(case, ".oFreq-staging-4242"))
        os.symlink(outside, os.path.join(case, "results"))
        return journal(4242, ".oFreq-staging-4242", ["remove 0 results/victim"])

    # The staging folder's .old (where replaced outputs are moved aside) a link out of the case.
    def old_link(case, outside):
        st = os.path.join(case, ".oFreq-staging-4242")
        os.makedirs(os.path.join(st, "0"))
        os.symlink(os.path.join(outside, ".old"), os.path.join(st, ".old"))
        return journal(4242, ".oFreq-staging-4242", ["place 0 constant", "remove 1 README.md"])

    cases = [("the staging folder is a link out of the case (review 1a)", 3, staging_link),
             ("a staged entry is a link out of the case (review 1b)", 4, entry_link),
             ("the staging folder is a link inside the case", 3, staging_link_inside),
             ("the staging folder is named for another process", 3, other_pid),
             ("a staged folder holds a link out of the case", 4, nested_link),
             ("a remove through a link an earlier step placed", 4, placed_link_remove),
             ("a remove whose parent is a link out of the case", 4, remove_through_link),
             ("the staging folder's .old is a link out of the case", 3, old_link)]
    for k, (what, line, setup) in enumerate(cases):
        hostile(k, what, line, setup)
    # Finding 3: a lock file hard-linked to a file elsewhere (or not a regular file) is refused, never rewritten.
    root = os.path.join(work, "lock")
    case = os.path.join(root, "case")
    shutil.copytree(base, case)
    notes = os.path.join(root, "notes.txt")
    with open(notes, "w") as o:
        o.write("my notes\n")
    os.link(notes, os.path.join(case, ".oFreq-lock"))
    before = tree(case)
    r = run([ofreq, "-case", case])
    with open(notes) as f:
        kept = f.read()
    check(r.returncode == 1 and r.stderr.count("\n") == 1 and
          ".oFreq-lock in the case is not oFreq's lock file: it is a hard link" in r.stderr,
          "recovery: a hard-linked lock file is refused with one message (%s)" % r.stderr.strip()[:300])
    check(kept == "my notes\n" and tree(case) == before, "recovery: the hard-linked file is unchanged, nothing written")
    os.unlink(os.path.join(case, ".oFreq-lock"))
    before = tree(case)  # without the FIFO, which tree() would block on
    os.mkfifo(os.path.join(case, ".oFreq-lock"))
    r = run([ofreq, "-case", case], timeout=60)
    check(r.returncode == 1 and r.stderr.count("\n") == 1 and
          ".oFreq-lock in the case is not oFreq's lock file: it is not a regular file" in r.stderr,
          "recovery: a FIFO for a lock file is refused with one message (%s)" % r.stderr.strip()[:300])
    fifo = stat.S_ISFIFO(os.lstat(os.path.join(case, ".oFreq-lock")).st_mode)
    os.unlink(os.path.join(case, ".oFreq-lock"))
    check(fifo and tree(case) == before, "recovery: the FIFO is left, nothing written beside it")


# ----------------------------------------------------------------------------------------------------------- signal

def test_signal(args, work: str) -> None:
    """SIGTERM during the staging of a write: the staging folder is removed, the case is the old output, and the
    process ends by the signal (exit status 143 in a shell)."""
    old = os.path.join(work, "old")
    make_case(args, old, 25, 300)
    set_control(old, 300, 3.9)
    check(run([os.path.join(args.bin, "oFreq"), "-case", old]).returncode == 0, "signal: the first run succeeds")
    for k in range(3):
        case = os.path.join(work, "case%d" % k)
        shutil.copytree(old, case)
        set_control(case, 290, 3.7)  # different folders: a finished write would differ from the old output
        p, _ = start_run(args, case)
        t = time.monotonic()
        while p.poll() is None and not [n for n in debris(case) if n.startswith(".oFreq-staging-")] and \
                time.monotonic() - t < 60:
            time.sleep(0.0002)
        during = not os.path.exists(os.path.join(case, ".oFreq-journal"))
        p.send_signal(signal.SIGTERM)
        code, _, err = finish_run(p)
        tag = "signal: SIGTERM %d during the staging" % (k + 1)
        if not during:
            print("      (%s: the journal was already there; not counted)" % tag)
            continue
        check(code == -signal.SIGTERM, tag + ": the process ends by SIGTERM (exit status %d, expected -15) %s"
              % (code, err.strip()[:200]))
        check(debris(case) == [], tag + ": no staging folder or journal is left (%s)" % debris(case))
        check(outputs_of(tree(case)) == outputs_of(tree(old)), tag + ": the case holds the old output")
        break
    else:
        check(False, "signal: the staging phase was never caught (the write is too quick)")
    # postProcessing swapped for a link out of the case while the write stages (after the checks before the solve
    # and before the commit): every step is checked when it runs, so the link is refused, nothing written through
    # it, and the steps done before it undone.
    outside = os.path.join(work, "outside")
    os.makedirs(outside)
    with open(os.path.join(outside, "victim"), "w") as o:
        o.write("keep me\n")
    for k in range(3):
        case = os.path.join(work, "swap%d" % k)
        shutil.copytree(old, case)
        set_control(case, 290, 3.7)
        outside_before = tree(outside)
        p, _ = start_run(args, case)
        t = time.monotonic()
        while p.poll() is None and not [n for n in debris(case) if n.startswith(".oFreq-staging-")] and \
                time.monotonic() - t < 60:
            time.sleep(0.0002)
        os.rename(os.path.join(case, "postProcessing"), os.path.join(case, "moved"))
        os.symlink(outside, os.path.join(case, "postProcessing"))
        during = not os.path.exists(os.path.join(case, ".oFreq-journal"))
        code, _, err = finish_run(p)
        tag = "signal: postProcessing swapped for a link out of the case during staging %d" % (k + 1)
        if not during:
            print("      (%s: the journal was already there; not counted)" % tag)
            continue
        check(code == 1 and err.count("\n") == 1 and "postProcessing in the case is a symbolic link to" in err and
              "the case is as it was" in err, tag + ": refused with one message naming the link (%s)" % err.strip()[:300])
        check(tree(outside) == outside_before, tag + ": nothing written through the link")
        os.unlink(os.path.join(case, "postProcessing"))
        os.rename(os.path.join(case, "moved"), os.path.join(case, "postProcessing"))
        check(outputs_of(tree(case)) == outputs_of(tree(old)) and debris(case) == [],
              tag + ": the steps done before are undone: the old output")
        break
    else:
        check(False, "signal: the staging phase was never caught for the swap (the write is too quick)")


# ------------------------------------------------------------------------------------------------------------- disk

def mount(*a: str) -> bool:
    return subprocess.run(["mount", *a], capture_output=True).returncode == 0


def test_disk(args, work: str) -> int:
    if os.geteuid() != 0 or shutil.which("mount") is None:
        print("skipped: needs root to mount a small tmpfs")
        return SKIP
    small = os.path.join(work, "small")
    os.makedirs(small)
    if not mount("-t", "tmpfs", "-o", "size=2m", "tmpfs", small):
        print("skipped: cannot mount a tmpfs here")
        return SKIP
    ro = os.path.join(work, "ro")
    try:
        case = os.path.join(small, "case")
        make_case(args, case, 2, 5)
        set_control(case, 5)
        r = run([os.path.join(args.bin, "oFreq"), "-case", case])
        check(r.returncode == 0, "disk: a run that fits succeeds")
        before = without_lock(tree(case))
        set_control(case, 150, outputs="motion forces")   # passes the estimate (forces are not in it), does not fit
        before["system/controlDict"] = tree(case)["system/controlDict"]
        r = run([os.path.join(args.bin, "oFreq"), "-case", case])
        check(r.returncode == 1 and "No space left on device" in r.stderr and r.stderr.count("\n") == 1,
              "disk: a run that does not fit fails with one message naming the reason (%s)" % r.stderr.strip()[:300])
        after = without_lock(tree(case))
        check(after == before, "disk: the previous output is left byte for byte, nothing half written (%s)"
              % sorted(set(after.items()) ^ set(before.items()))[:4])
        # A read-only case (a read-only bind mount: root ignores permissions, not a read-only mount).
        os.makedirs(ro)
        set_control(case, 5)
        check(mount("--bind", case, ro) and mount("-o", "remount,ro,bind", ro), "disk: a read-only bind mount")
        before = tree(ro)
        r = run([os.path.join(args.bin, "oFreq"), "-case", ro])
        check(r.returncode == 1 and "Read-only file system" in r.stderr and r.stderr.count("\n") == 1,
              "disk: a run on a read-only case fails naming the reason (%s)" % r.stderr.strip()[:300])
        check("solved" not in r.stdout and "omega =" not in r.stdout,
              "disk: the read-only case is refused before anything is solved")
        check(tree(ro) == before, "disk: the read-only case is unchanged")
        subprocess.run(["umount", ro])
        # An importer whose rename of constant/bodies fails (it is a mount point, so it cannot be moved) after it
        # has placed constant/hydroData/<body>.
        test_importer_undo(args, work)
    finally:
        subprocess.run(["umount", ro], capture_output=True)
        subprocess.run(["umount", small], capture_output=True)
    return 0


def du(root: str) -> int:
    """Bytes on the disk of everything under root (st_blocks are 512-byte units), and its inodes."""
    total, inodes = 0, 0
    for d, dirs, files in os.walk(root):
        for n in dirs + files:
            st = os.lstat(os.path.join(d, n))
            total += st.st_blocks * 512
            inodes += 1
    return total, inodes


def test_room(args, work: str) -> int:
    if os.geteuid() != 0 or shutil.which("mount") is None:
        print("skipped: needs root to mount a small tmpfs")
        return SKIP
    mounts = []
    try:
        def tmpfs(name: str, options: str) -> str:
            path = os.path.join(work, name)
            os.makedirs(path)
            if not mount("-t", "tmpfs", "-o", options, "tmpfs", path):
                raise RuntimeError("cannot mount a tmpfs")
            mounts.append(path)
            return path
        # Bigger than the disk: refused before the solve, naming the estimate and what is free; nothing written.
        for name, options, number, reason in (("small", "size=4m", 20000, "MB free"),
                                              ("fewInodes", "size=256m,nr_inodes=200", 300, "free files"),
                                              ("huge", "size=64m", 10000000, "MB free")):
            case = os.path.join(tmpfs(name, options), "case")
            make_case(args, case, 2, 5)
            set_control(case, number, directions=8)
            before = tree(case)
            t = time.monotonic()
            r = run([os.path.join(args.bin, "oFreq"), "-case", case], timeout=120)
            took = time.monotonic() - t
            tag = "room: %d frequencies on a tmpfs (%s)" % (number, options)
            check(r.returncode == 1 and r.stderr.count("\n") == 1 and "the run would write at least" in r.stderr and
                  ("%d frequencies" % number) in r.stderr and reason in r.stderr,
                  tag + ": refused with the estimate and what is free (%s)" % r.stderr.strip()[:400])
            check("omega =" not in r.stdout and "solved" not in r.stdout and took < 30,
                  tag + ": refused before anything is solved (%.1f s)" % took)
            check(tree(case) == before, tag + ": nothing written")
        # The estimate is a lower bound: a file system that just holds the real output (measured on a run
        # elsewhere) is not refused.
        ref = os.path.join(work, "ref")
        make_case(args, ref, 2, 5)
        set_control(ref, 300, directions=8, outputs="motion velocity")
        inputs, input_inodes = du(ref)
        check(run([os.path.join(args.bin, "oFreq"), "-case", ref]).returncode == 0, "room: the 300-frequency run succeeds")
        total, inodes = du(ref)
        size_kb = int(inputs + 1.1 * (total - inputs)) // 1024 + 64   # a first run: no old output beside the new
        fits = os.path.join(tmpfs("fits", "size=%dk,nr_inodes=%d" % (size_kb, inodes + 50)), "case")
        shutil.copytree(ref, fits, ignore=lambda d, n: [x for x in n if d == ref and x not in ("system", "constant")])
        r = run([os.path.join(args.bin, "oFreq"), "-case", fits])
        check(r.returncode == 0, "room: a run on a file system that holds its output (%d kB, %d inodes) is not refused "
              "(%s)" % (size_kb, inodes + 50, r.stderr.strip()[:300]))
    finally:
        for m in reversed(mounts):
            subprocess.run(["umount", m], capture_output=True)
    return 0


def test_importer_undo(args, work: str) -> None:
    data = os.path.join(args.source, "tests", "importers", "wamit", "data", "mss_tanker_wamit")
    case = os.path.join(work, "import")
    os.makedirs(os.path.join(case, "constant"))
    with open(os.path.join(case, "constant", "bodies"), "w") as o:
        o.write("old bodies\n")
    pin = os.path.join(work, "pinned")
    with open(pin, "w") as o:
        o.write("old bodies\n")
    if not mount("--bind", pin, os.path.join(case, "constant", "bodies")):
        print("      (cannot bind-mount a file: importer undo not checked)")
        return
    try:
        before = tree(case)
        stem = [f for f in os.listdir(data) if f.endswith(".1")][0][:-2]
        r = run([os.path.join(args.bin, "wamitToOFreq"), "-case", case, "-frc", os.path.join(data, stem + ".frc"),
                 os.path.join(data, stem)])
        check(r.returncode == 1 and "Device or resource busy" in r.stderr,
              "disk: an import whose rename fails says why (%s)" % r.stderr.strip()[:300])
        check(outputs_of(tree(case)) == outputs_of(before) and
              {k: v for k, v in tree(case).items() if k.startswith("constant")} ==
              {k: v for k, v in before.items() if k.startswith("constant")},
              "disk: the failed import leaves the case as it was (its earlier renames undone)")
    finally:
        subprocess.run(["umount", os.path.join(case, "constant", "bodies")], capture_output=True)


def main() -> int:
    ap = argparse.ArgumentParser()
    ap.add_argument("--bin", required=True)
    ap.add_argument("--source", required=True)
    ap.add_argument("--frequencies", type=int, default=2000)
    ap.add_argument("--kills", type=int, default=20)
    ap.add_argument("--pairs", type=int, default=30)
    ap.add_argument("test", choices=["kill", "stale", "lock", "staging", "disk", "symlink", "room", "journal", "recovery", "signal"])
    args = ap.parse_args()
    work = tempfile.mkdtemp(prefix="oFreq-transaction-")
    try:
        status = {"kill": test_kill, "stale": test_stale, "lock": test_lock, "staging": test_staging,
                  "disk": test_disk, "symlink": test_symlink, "room": test_room,
                  "journal": test_journal, "recovery": test_recovery, "signal": test_signal}[args.test](args, work)
    finally:
        shutil.rmtree(work, ignore_errors=True)
    if status == SKIP and not failures:
        return SKIP
    print("%d failed" % len(failures))
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
