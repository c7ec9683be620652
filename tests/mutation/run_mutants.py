#!/usr/bin/env python3
"""Mutation testing: plants each bug of tests/mutation/mutants/ in a scratch copy of the tree, rebuilds, runs ctest.

    tests/mutation/run_mutants.py [--scratch DIR] [--only NAME ...] [--jobs N] [--targeted-only]

A mutant is killed when a ctest test fails with it planted. Each patch names, in its `Killed by:` line, the
tests expected to kill it: those run first (fast); if they all pass, the whole suite runs (ctest
--stop-on-failure), so that a mutant counts as killed only if some test of the suite fails. The real tree is never
touched: it is copied (without build*/ and .git) into DIR/src and built in DIR/build (incrementally, and ccache
makes the rebuilds cheap); each patch is applied there with `git apply` and taken back with `git apply -R`. Prints one line per
mutant and the score; exit status 0 when every mutant is killed, 1 otherwise, 2 when the unmutated tree fails.
Not part of CI (about 2-5 minutes per mutant on the project's 2-core machine, most of it the rebuild).
"""
import argparse
import os
import re
import shutil
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
TOP = os.path.dirname(os.path.dirname(HERE))


def sh(cmd, cwd=None, quiet=True):
    r = subprocess.run(cmd, cwd=cwd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    if not quiet:
        print(r.stdout)
    return r.returncode, r.stdout


def killers(patch):
    with open(patch) as f:
        for line in f:
            if line.startswith("Killed by:"):
                return line.split(":", 1)[1].strip()
            if line.startswith("diff --git"):
                break
    return ""


def sync_tree(dst, patches):
    """The working tree as it is (committed or not) into dst, without build output and git metadata. Files whose
    content is unchanged keep their time stamps, so the scratch build stays incremental; the files the mutants
    change are touched, so that no object built from a mutant of an earlier, interrupted run survives."""
    for folder, dirs, files in os.walk(TOP):
        rel = os.path.relpath(folder, TOP)
        if rel == ".":
            dirs[:] = [d for d in dirs if not d.startswith("build") and d != ".git"]
        os.makedirs(os.path.join(dst, rel), exist_ok=True)
        for f in files:
            a, b = os.path.join(folder, f), os.path.join(dst, rel, f)
            # In a git worktree .git is a file pointing at the main repository; copied, it would make the scratch
            # copy's `git apply` work on that repository instead.
            if (rel == "." and f == ".git") or os.path.islink(a) or not os.path.isfile(a):
                continue
            with open(a, "rb") as fa:
                data = fa.read()
            if os.path.exists(b):
                with open(b, "rb") as fb:
                    if fb.read() == data:
                        continue
            shutil.copy2(a, b)
            os.utime(b)  # newer than anything built from the old content
    for p in patches:
        with open(p) as f:
            for line in f:
                if line.startswith("+++ b/"):
                    target = os.path.join(dst, line[6:].strip())
                    if os.path.exists(target):
                        os.utime(target)


def ctest(build, regex, jobs):
    cmd = ["ctest", "--stop-on-failure", "-j", str(jobs)]
    if regex:
        cmd += ["-R", regex]
    code, out = sh(cmd, cwd=build)
    names = re.findall(r"^\s*\d+ - (\S+) \(", out, re.M)  # ctest's list of the tests that failed
    return code != 0, names, out


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--scratch", default=os.path.join(os.environ.get("TMPDIR", "/tmp"), "oFreq-mutation"))
    ap.add_argument("--only", nargs="*", default=[], help="run only mutants whose names contain one of these")
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--targeted-only", action="store_true",
                    help="run only each mutant's `Killed by` tests (faster; a survivor there is reported as such)")
    a = ap.parse_args()

    patches = sorted(os.path.join(HERE, "mutants", p) for p in os.listdir(os.path.join(HERE, "mutants"))
                     if p.endswith(".patch"))
    if a.only:
        patches = [p for p in patches if any(o in os.path.basename(p) for o in a.only)]
    src, build = os.path.join(a.scratch, "src"), os.path.join(a.scratch, "build")
    sync_tree(src, patches)
    if not os.path.exists(os.path.join(build, "build.ninja")):
        cmd = ["cmake", "-S", src, "-B", build, "-G", "Ninja", "-DCMAKE_BUILD_TYPE=Release"]
        if shutil.which("ccache"):
            cmd.append("-DCMAKE_CXX_COMPILER_LAUNCHER=ccache")
        code, out = sh(cmd)
        if code:
            print(out)
            return 2
    code, out = sh(["cmake", "--build", build])
    if code:
        print(out[-3000:])
        print("run_mutants: the unmutated tree does not build")
        return 2
    union = "|".join(sorted({k for p in patches for k in killers(p).split("|") if k}))
    bad, names, out = ctest(build, union, a.jobs)
    if bad:
        print(out[-3000:])
        print("run_mutants: the unmutated tree fails its tests (%s)" % ", ".join(names))
        return 2
    print("unmutated tree: builds, and the mutants' tests pass (%s)" % union)

    killed, survivors, broken = [], [], []
    for p in patches:
        name = os.path.basename(p)[: -len(".patch")]
        start = time.time()
        code, out = sh(["git", "apply", p], cwd=src)
        if code:
            broken.append(name)
            print("%-36s does not apply: %s" % (name, out.strip()))
            continue
        try:
            # First only what the mutant's own tests run (the unit-test executables they name, oFreq and
            # oFreqDiff for the Python tests), then, if it survives them, everything.
            targets = ["oFreq", "oFreqDiff"] + [t for t in killers(p).split("|") if t.endswith("Test")]
            code, out = sh(["cmake", "--build", build, "--target"] + targets)
            if code:
                broken.append(name)
                print("%-36s does not build (fix the patch)" % name)
                continue
            dead, by, _ = ctest(build, killers(p), a.jobs)
            stage = "targeted"
            if not dead and not a.targeted_only:
                code, out = sh(["cmake", "--build", build])
                dead, by, _ = ctest(build, "", a.jobs) if code == 0 else (True, ["(the build)"], out)
                stage = "full suite"
            (killed if dead else survivors).append(name)
            print("%-36s %s by %s (%s, %.0f s)" % (name, "killed" if dead else "SURVIVED", ", ".join(by) or "-",
                                                    stage, time.time() - start))
        finally:
            sh(["git", "apply", "-R", p], cwd=src)
        sys.stdout.flush()
    n = len(patches)
    print("\nscore: %d of %d mutants killed (%.0f %%)%s%s" % (
        len(killed), n, 100.0 * len(killed) / max(1, n),
        "; survived: " + " ".join(survivors) if survivors else "",
        "; broken: " + " ".join(broken) if broken else ""))
    return 0 if len(killed) == n else 1


if __name__ == "__main__":
    sys.exit(main())
