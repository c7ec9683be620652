#!/usr/bin/env python3
"""Attacks on the output function objects (src/functionObjects; issue 8): controlDict's outputs, constant/points,
constant/power and constant/waves as the outputs read them, every output at once on zero- and single-frequency runs,
natural frequencies on a singular mass matrix, SIGKILL and SIGTERM during the write of each output kind, and a
re-run with another output set.

    test_function_object_attack.py --bin BUILD_DIR
Ends with 'N passed, M failed'.

Expectations come from docs/case-format.md and docs/output.md: bad input is one message naming the file relative to
the case, its line and keyword path, exit status 1, nothing written; a write is either the old or the new output.
"""
import argparse
import os
import random
import re
import shutil
import signal
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "transaction"))
import test_transaction as tt  # noqa: E402  (tree, outputs_of, debris, start_run, finish_run)

H = "FoamFile { version 2.0; format ascii; class dictionary; object %s; }\n"
ALL = "motion points forces power statistics naturalFrequencies"
CONTROL = "frequencies (0.5 1 1.5 2.5); directions (0 30); writePrecision 8;\noutputs (%s);\n"
FILES = {
    "constant/bodies": "one { mass 100; inertia (1 0 0 1 0 1); centreOfMass (0 0 0); dofs (heave pitch); "
                       "forces (k1 push1 pto own); crossBodyForces { ptoToTwo two; } }\n"
                       "two { mass 60; inertia (1 0 0 1 0 1); centreOfMass (3 0 0); dofs (heave); "
                       "forces (k2 push2 pto); crossBodyForces { ptoToOne one; } }\n",
    "constant/forces": "k1 { type reactive; stiffness ((900 0) (0 50)); }\nk2 { type reactive; stiffness ((250)); }\n"
                       "push1 { type active; values { heave (100 20); pitch (1 2); } }\n"
                       "push2 { type active; values { heave (-30 70); } }\n"
                       "pto { type reactive; damping { heave { heave 300; } } }\n"
                       "ptoToTwo { type crossBody; damping { heave { heave -300; } } }\n"
                       "ptoToOne { type crossBody; damping { heave { heave -300; } } }\n"
                       "own { type reactive; damping { heave { heave 40; } } }\n",
    "constant/power": "rho 1000; g 9.81;\nrelative { forces (pto ptoToTwo ptoToOne); }\nsingle { forces (own); }\n",
    "constant/points": "tip { body one; position (1 0 0); }\nbase { body two; position (3 0 -1); }\n",
    "constant/waves": "storm { spectrum JONSWAP; Hs 2; Tp 6; duration 3600; }\n",
}
passed = failed = 0


def check(ok, what, detail=""):
    global passed, failed
    print(("ok   " if ok else "FAIL ") + what + ("" if ok or not detail else ": " + detail), flush=True)
    passed, failed = passed + bool(ok), failed + (not ok)


def make(case, outputs=ALL, control=None, **files):
    """A two-body case without hydrodynamic databases; files["constant/x"] = None leaves that file out."""
    shutil.rmtree(case, ignore_errors=True)
    texts = dict(FILES, **{k.replace("__", "/"): v for k, v in files.items()})
    texts["system/controlDict"] = control if control is not None else CONTROL % outputs
    for rel, text in texts.items():
        if text is None:
            continue
        os.makedirs(os.path.dirname(os.path.join(case, rel)), exist_ok=True)
        with open(os.path.join(case, rel), "w") as f:
            f.write(H % os.path.basename(rel) + text)
    return case


def ofreq(args, case, timeout=120):
    return subprocess.run([os.path.join(args.bin, "oFreq"), "-case", case], capture_output=True, text=True,
                          timeout=timeout)


def written(case):
    return sorted(n for n in os.listdir(case) if n not in ("system", "constant", ".oFreq-lock"))


def refused(args, case, label, *expected):
    """oFreq stops with one message holding every `expected` text, exit status 1, nothing written."""
    r = ofreq(args, case)
    err = r.stderr.strip()
    check(r.returncode == 1 and err.count("\n") == 0 and all(e in err for e in expected) and not written(case),
          label + ": one message, exit status 1, nothing written", "status %d, written %s, stderr %r"
          % (r.returncode, written(case), err[:400]))


# --------------------------------------------------------------------------------------------------- bad input

def test_bad_outputs(args, work):
    c = os.path.join(work, "bad")
    ctl = "frequencies (0.5 1 1.5 2.5); directions (0 30);\n"
    for label, outputs, expected in [
        ("an output listed twice", "outputs (motion points motion);", ["system/controlDict:3: controlDict/outputs[2]",
                                                                       "found the output motion twice"]),
        ("a function object listed twice", "outputs (forces motion forces);", ["controlDict/outputs[2]",
                                                                                "found the output forces twice"]),
        ("an unknown output", "outputs (motion bogus);", ["system/controlDict:3: controlDict/outputs[1]",
                                                          "found the unknown output 'bogus'", "naturalFrequencies"]),
        ("derivative2 (is acceleration)", "outputs (derivative2);", ["unknown output 'derivative2'"]),
        ("an empty outputs list", "outputs ();", ["system/controlDict:3: controlDict/outputs: found an empty list"]),
        ("outputs a word", "outputs motion;", ["controlDict/outputs: found 'motion', expected '('"]),
        ("outputs a dictionary", "outputs { motion; }", ["controlDict/outputs: found a sub-dictionary"]),
        ("outputs a number", "outputs 3;", ["controlDict/outputs: found 3, expected '('"]),
        ("a list in outputs", "outputs ((motion));", ["controlDict/outputs[0]: found '(', expected an output name"]),
        ("a string in outputs", "outputs (\"motion\");", ["controlDict/outputs[0]: found the string \"motion\""]),
        ("a control character in a name", "outputs (mo\x01tion);", ["controlDict/outputs"]),
    ]:
        make(c, control=ctl + outputs + "\n")
        refused(args, c, label, *expected)


def test_bad_files(args, work):
    c = os.path.join(work, "files")
    outside = os.path.join(work, "outside")
    for rel, output in (("constant/points", "points"), ("constant/power", "power"), ("constant/waves", "statistics")):
        p = os.path.join(c, rel)
        make(c, **{rel: None})
        refused(args, c, rel + " missing", "system/controlDict:3: controlDict/outputs[",
                "found %s in outputs, which needs the file %s" % (output, rel))
        make(c, **{rel: ""})
        refused(args, c, rel + " empty (a header only)", rel + ":1-2:", "found no")
        make(c)
        os.remove(p)
        os.mkdir(p)
        refused(args, c, rel + " a directory", "found a directory, expected the file " + rel)
        make(c)
        os.remove(p)
        os.mkfifo(p)
        refused(args, c, rel + " a FIFO", rel + " is not a regular file (found a FIFO)")
        make(c)
        shutil.copy(p, outside)
        os.remove(p)
        os.symlink(outside, p)
        refused(args, c, rel + " a link out of the case", rel + " is a symbolic link to " + outside + ", outside")
        make(c)
        os.remove(p)
        os.symlink("nowhere", p)
        refused(args, c, rel + " a dangling link", "cannot find the file " + rel)
        make(c)
        os.truncate(p, 513 * 1024 * 1024)  # sparse: no disk used
        refused(args, c, rel + " beyond the size limit", "the file %s is larger than the 512 MB limit" % rel)


def test_bad_values(args, work):
    c = os.path.join(work, "values")
    for label, files, expected in [
        ("a duplicated point name", {"constant/points": "tip { body one; position (1 0 0); }\n"
                                                        "tip { body two; position (3 0 -1); }\n"},
         ["constant/points:3: points/tip: found the keyword tip a second time (first at constant/points:2)"]),
        ("a nan coordinate", {"constant/points": "tip { body one; position (1 nan 0); }\n"},
         ["constant/points:2: points/tip/position[1]: found nan"]),
        ("an inf coordinate", {"constant/points": "tip { body one; position (1 0 -inf); }\n"},
         ["constant/points:2: points/tip/position[2]: found -inf"]),
        ("a coordinate beyond double", {"constant/points": "tip { body one; position (1e400 0 0); }\n"},
         ["constant/points:2: points/tip/position[0]: found 1e400"]),
        ("a point of an unknown body", {"constant/points": "tip { body three; position (1 0 0); }\n"},
         ["constant/points:2: points/tip/body: found the unknown body three"]),
        ("a point name that leaves its folder", {"constant/points": "\"../x\" { body one; position (1 0 0); }\n"},
         ["constant/points:2"]),
        ("rho 0", {"constant/power": "rho 0;\nsingle { forces (own); }\n"}, ["constant/power:2: power/rho: found 0"]),
        ("rho negative", {"constant/power": "rho -1025;\nsingle { forces (own); }\n"},
         ["constant/power:2: power/rho: found -1025"]),
        ("rho nan", {"constant/power": "rho nan;\nsingle { forces (own); }\n"},
         ["constant/power:2: power/rho: found nan"]),
        ("g inf", {"constant/power": "g inf;\nsingle { forces (own); }\n"}, ["constant/power:2: power/g: found inf"]),
        ("g a word", {"constant/power": "g earth;\nsingle { forces (own); }\n"},
         ["constant/power:2: power/g: found 'earth'"]),
        ("a power without absorbers", {"constant/power": "rho 1000;\n"}, ["constant/power:1-", "power: found no absorbers"]),
        ("an absorber of an active force", {"constant/power": "single { forces (push1); }\n"},
         ["constant/power:2: power/single/forces: found the active force push1"]),
        # Hole: the same force twice in one absorber was taken once, silently.
        ("a force twice in one absorber", {"constant/power": "single { forces (own pto own); }\n"},
         ["constant/power:2: power/single/forces: found the force own twice in the absorber, expected each force once"]),
        ("a sea state covering none of the frequencies",
         {"constant/waves": "s { spectrum custom; table ((0.3 0) (0.4 1.2) (0.45 0)); }\n"},
         ["constant/waves:2: found the sea state s", "whose m0 over the case's frequencies (0.5 to 2.5 rad/s) is 0"]),
    ]:
        make(c, **files)
        refused(args, c, label, *expected)
    # Hole: rho g^2 overflowing made the energy flux inf: the capture widths were written as 0 and the sea state's
    # energyFlux as inf. Now the run stops, naming the flux (a result out of range, after the solve).
    make(c, **{"constant/power": "rho 1e300; g 1e300;\nsingle { forces (own); }\n"})
    refused(args, c, "rho g^2 beyond double", "not finite (inf) in the energy flux rho g^2 / (4 omega) of "
            "constant/power at 0.5 rad/s", "nothing was written")
    make(c, "motion statistics power", **{"constant/power": "rho 1e200; g 1e50;\nsingle { forces (own); }\n"})
    r = ofreq(args, c)
    check(r.returncode == 0, "rho g^2 = 1e300 still in range: the run succeeds", r.stderr)


# ------------------------------------------------------------------------------------------------ edge runs

def test_edge_runs(args, work):
    c = os.path.join(work, "edge")
    nostat = "motion velocity derivative5 points forces power naturalFrequencies"
    for label, freqs in (("a zero-frequency run", "(0)"), ("a single-frequency run", "(1.25)")):
        make(c, control="frequencies %s; directions (0 30);\noutputs (%s);\n" % (freqs, nostat))
        r = ofreq(args, c)
        folder = freqs.strip("()")
        files = sorted(os.listdir(os.path.join(c, folder))) if os.path.isdir(os.path.join(c, folder)) else []
        post = sorted(os.listdir(os.path.join(c, "postProcessing"))) if r.returncode == 0 else []
        check(r.returncode == 0 and files == ["derivative5", "forces", "motion", "pointDerivative5", "pointMotion",
                                               "pointVelocity", "power", "velocity"] and
              post == ["derivative5", "forces", "motion", "naturalFrequencies", "points", "power", "velocity"],
              label + " with every output but statistics writes every file", "%s %s %s" % (r.stderr, files, post))
        # statistics on one frequency: the trapezoidal m0 is 0, refused at the sea state (docs/waves.md).
        make(c, control="frequencies %s; directions (0 30);\noutputs (%s);\n" % (freqs, ALL))
        refused(args, c, label + " with statistics", "constant/waves:2: found the sea state storm",
                "is 0 m^2 of its 0.25")
    # A spectrum that only one of the frequencies reaches: the run goes on, with the coverage warning.
    make(c, "motion points power statistics", control="frequencies (0.5 5 6 7); directions (0);\n"
         "outputs (motion points power statistics);\n",
         **{"constant/waves": "s { spectrum custom; table ((0.3 0) (0.5 1.2) (0.7 0)); }\n"})
    r = ofreq(args, c)
    check(r.returncode == 0 and "warning: sea state s: the trapezoidal m0 over the run's frequencies" in r.stdout and
          os.path.isfile(os.path.join(c, "postProcessing", "statistics", "s", "power")),
          "a sea state that one frequency reaches: written, with the coverage warning", r.stderr)


def test_sea_state_edges(args, work):
    """The trapezoidal rule over the frequencies sorted (the run's order is the user's): statistics of a shuffled
    list equal those of the sorted one byte for byte. A duration shorter than Tz (no up-crossing expected) gives a
    most probable maximum of 0, as without a duration (docs/output.md)."""
    stats = {}
    for name, freqs in (("sorted", "0.5 0.7 1 1.5 2 2.5"), ("shuffled", "2.5 0.5 1.5 1 0.7 2")):
        c = make(os.path.join(work, name), control="frequencies (%s); directions (0 30);\n"
                 "outputs (motion points power statistics);\n" % freqs)
        r = ofreq(args, c)
        folder = os.path.join(c, "postProcessing", "statistics", "storm")
        stats[name] = {n: open(os.path.join(folder, n), "rb").read() for n in sorted(os.listdir(folder))} \
            if r.returncode == 0 else None
    check(stats["sorted"] is not None and stats["sorted"] == stats["shuffled"],
          "statistics of a shuffled frequency list equal those of the sorted list")
    c = make(os.path.join(work, "short"), control=CONTROL % "motion statistics",
             **{"constant/waves": "s { spectrum JONSWAP; Hs 2; Tp 6; duration 0.5; }\n"})
    r = ofreq(args, c)
    text = open(os.path.join(c, "postProcessing", "statistics", "s", "motion")).read() if r.returncode == 0 else ""
    mpm = re.findall(r"mostProbableMaximum\s+\(([^)]*)\)", text)
    tz = [float(v) for line in re.findall(r"\bTz\s+\(([^)]*)\)", text) for v in line.split()]
    check(len(mpm) == 2 and all(float(v) == 0 for line in mpm for v in line.split()) and tz and min(tz) > 0.5,
          "a duration shorter than Tz: most probable maximum 0", text[-400:])


def test_singular_mass(args, work):
    c = os.path.join(work, "singular")
    bodies = "one { mass 100; inertia (0 0 0 0 0 0); centreOfMass (0 0 0); dofs (heave pitch); forces (k1); }\n"
    make(c, control=CONTROL % "motion naturalFrequencies", **{"constant/bodies": bodies, "constant/points": None,
                                                             "constant/power": None, "constant/waves": None,
                                                             "constant/forces": "k1 { type reactive; stiffness ((900 0) (0 50)); }\n"})
    r = ofreq(args, c)
    nf = os.path.join(c, "postProcessing", "naturalFrequencies")
    text = open(nf).read() if os.path.isfile(nf) else ""
    check(r.returncode == 0 and "M + A(omega) is singular" in r.stdout and
          "freeModes   0;" in text and not re.search(r"\b-?(nan|inf)\b", text),
          "natural frequencies on a singular mass matrix: no modes, a note, no crash", r.stderr)


# ------------------------------------------------------------------------------------------------ stale outputs

def test_rerun(args, work):
    """A re-run with another output set removes what the earlier run wrote and this one does not (docs/output.md,
    "Earlier outputs"); the group folders postProcessing/points, statistics and spectra that this leaves empty stay,
    as a user's folder would."""
    c, clean = os.path.join(work, "rerun"), os.path.join(work, "rerunClean")
    make(c)
    check(ofreq(args, c).returncode == 0, "re-run: the run with every output succeeds")
    make(clean, "velocity")
    check(ofreq(args, clean).returncode == 0, "re-run: a clean velocity run succeeds")
    with open(os.path.join(c, "system", "controlDict"), "w") as f:
        f.write(H % "controlDict" + CONTROL % "velocity")
    r = ofreq(args, c)
    removed = ["forces", "power", "motion", "points/motion", "statistics/storm", "spectra/storm", "naturalFrequencies"]
    check(r.returncode == 0 and all("removing postProcessing/%s: written by an earlier oFreq run" % n in r.stdout
                                    for n in removed), "re-run: each earlier output not written again is logged")
    t, ref = tt.outputs_of(tt.tree(c)), tt.outputs_of(tt.tree(clean))
    check({k: v for k, v in t.items() if k not in ("postProcessing/points/", "postProcessing/statistics/",
                                                     "postProcessing/spectra/")} == ref and
          all(not os.listdir(os.path.join(c, "postProcessing", g)) for g in ("points", "statistics", "spectra")),
          "re-run: the case holds exactly the clean run's files, and the three group folders, empty")
    d = subprocess.run([os.path.join(args.bin, "oFreqDiff"), c, clean, "-rtol", "0", "-atol", "0"],
                       capture_output=True, text=True)
    check(d.returncode == 0, "re-run: oFreqDiff finds it equal to the clean run", d.stdout[-300:])


# ------------------------------------------------------------------------------------------- kill and SIGTERM

def many_points(n):
    return "".join("p%d { body %s; position (%d 0 0); }\n" % (i, "one" if i % 2 else "two", i % 7) for i in range(n))


def test_interrupted(args, work):
    """For each output kind K: SIGKILL and SIGTERM at the start of the staging and of the commit of a write of
    (velocity K) at 240 frequencies over (motion K) at 200: after the kill and the recovery (a run that fails on its
    input), and right after SIGTERM, the case holds exactly the old or the new output, the new one when the journal
    (the commit point) was there when the signal was sent."""
    rng = random.Random(8)
    run_args = argparse.Namespace(bin=args.bin)
    landed = {}
    for kind in ("points", "forces", "power", "statistics", "naturalFrequencies"):
        configs = {"old": (200, 3.0, "motion " + kind), "new": (240, 3.3, "velocity " + kind)}
        refs = {}
        for name, (n, end, outputs) in configs.items():
            refs[name] = make(os.path.join(work, kind + name), outputs, **{"constant/points": many_points(40)},
                              control="frequencies { start 0.1; end %r; number %d; } directions (0 30);\n"
                                      "outputs (%s);\n" % (end, n, outputs))
            r = ofreq(args, refs[name])
            check(r.returncode == 0, "%s: the clean %s run succeeds" % (kind, name), r.stderr)
        trees = {name: tt.outputs_of(tt.tree(ref)) for name, ref in refs.items()}
        for attempt, (how, phase) in enumerate((("SIGKILL", "staging"), ("SIGKILL", "commit"),
                                                ("SIGTERM", "staging"), ("SIGTERM", "commit"))):
            case = os.path.join(work, "%s%d" % (kind, attempt))
            shutil.rmtree(case, ignore_errors=True)
            shutil.copytree(refs["old"], case)
            shutil.copy(os.path.join(refs["new"], "system", "controlDict"), os.path.join(case, "system"))
            p, _ = tt.start_run(run_args, case)
            t = time.monotonic()
            marker = (lambda: [n for n in tt.debris(case) if n.startswith(".oFreq-staging-")]) if phase == "staging" \
                else (lambda: os.path.exists(os.path.join(case, ".oFreq-journal")))
            while p.poll() is None and not marker() and time.monotonic() - t < 60:
                time.sleep(0.0002)
            time.sleep(rng.uniform(0, 0.002))
            committed = os.path.exists(os.path.join(case, ".oFreq-journal"))  # the write is decided: the new output
            p.send_signal(signal.SIGKILL if how == "SIGKILL" else signal.SIGTERM)
            code, _, err = tt.finish_run(p)
            left = tt.debris(case)
            where = "journal" if ".oFreq-journal" in left else "staging" if left else "none"
            landed[where] = landed.get(where, 0) + 1
            tag = "%s: %s during the %s (found %s)" % (kind, how, phase, where)
            if how == "SIGTERM":
                check(code in (0, -signal.SIGTERM) and left == [], tag + ": ends by the signal and leaves no staging "
                      "folder or journal", "status %d, left %s, %s" % (code, left, err.strip()[:200]))
            else:
                control = os.path.join(case, "system", "controlDict")
                good = open(control).read()
                with open(control, "a") as f:
                    f.write("bogusKeyword 1;\n")
                r = ofreq(args, case)
                with open(control, "w") as f:
                    f.write(good)
                check(r.returncode == 1 and "bogusKeyword" in r.stderr and tt.debris(case) == [] and
                      (not left or "recovered the case" in r.stdout), tag + ": the next run recovers the case")
            now = tt.outputs_of(tt.tree(case))
            expect = ["new"] if where == "journal" or committed else ["old", "new"]
            check(any(now == trees[e] for e in expect), tag + ": the case holds exactly the %s output"
                  % " or the ".join(expect))
    print("      interruptions found the case with: %s" % landed)
    check(landed.get("journal", 0) > 0 and landed.get("staging", 0) > 0,
          "interruptions landed while the journal existed and while only a staging folder did")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--bin", required=True)
    args = ap.parse_args()
    work = tempfile.mkdtemp(prefix="oFreq-foattack-")
    try:
        for test in (test_bad_outputs, test_bad_files, test_bad_values, test_edge_runs, test_sea_state_edges,
                     test_singular_mass,
                     test_rerun, test_interrupted):
            test(args, work)
    finally:
        shutil.rmtree(work, ignore_errors=True)
    print("%d passed, %d failed" % (passed, failed))
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
