#!/usr/bin/env python3
"""The byte-identity check of issue 8: every run of identity.yaml writes exactly the bytes of manifest.json.

Usage: check_identity.py --bin BUILD [--work DIR] [--only NAME ...] [--write]

Each run starts from an empty case folder in WORK, gets the git-tracked files of its `copy` folder (without
frequency folders, postProcessing/, reference/ and logs) and its `overlay`, and runs its steps there. Every file
a step creates or changes (logs and the case lock aside) is hashed (sha256) and compared with the manifest: a
file whose bytes differ, a file the manifest has that the run did not write and a file the run wrote that the
manifest does not have are each reported by name; exit status 1 when any is. `--write` writes the manifest
instead, from the runs as they are: do that only on the commit the refactor starts from (tag issue8-base), whose
outputs the regression cases and the tutorials' own checks have verified. The case folders stay in WORK, so that
a reported file can be diffed (oFreqDiff -rtol 0) against a run of issue8-base's build with the same WORK layout.
"""
import argparse
import fnmatch
import hashlib
import json
import os
import shutil
import subprocess
import sys

import yaml

HERE = os.path.dirname(os.path.abspath(__file__))
TOP = os.path.dirname(os.path.dirname(HERE))
MANIFEST = os.path.join(HERE, "manifest.json")
NOT_INPUTS = ("[0-9]*", "postProcessing", "reference", "log.*", ".oFreq-lock")  # first path components
NOT_OUTPUTS = ("log.*", ".oFreq-lock")  # file names


def tracked_files(folder):
    """The git-tracked files under folder (relative to it); the checkout must be a git clone."""
    out = subprocess.run(["git", "-C", TOP, "ls-files", "-z", "--", folder], capture_output=True, check=True)
    prefix = folder.rstrip("/") + "/"
    return [p[len(prefix):] for p in out.stdout.decode().split("\0") if p.startswith(prefix)]


def copy_inputs(run, case):
    for source in [run["copy"]] if "copy" in run else []:
        for rel in tracked_files(source):
            if any(fnmatch.fnmatch(rel.split("/")[0], pat) for pat in NOT_INPUTS):
                continue
            os.makedirs(os.path.join(case, os.path.dirname(rel)), exist_ok=True)
            shutil.copy2(os.path.join(TOP, source, rel), os.path.join(case, rel))
    for dest, source in run.get("inputs", {}).items():  # importer inputs, so that outputs name them relatively
        if os.path.isfile(os.path.join(TOP, source)):
            shutil.copy2(os.path.join(TOP, source), os.path.join(case, dest))
            continue
        for rel in tracked_files(source):
            os.makedirs(os.path.join(case, dest, os.path.dirname(rel)), exist_ok=True)
            shutil.copy2(os.path.join(TOP, source, rel), os.path.join(case, dest, rel))
    if "overlay" in run:
        shutil.copytree(os.path.join(HERE, run["overlay"]), case, dirs_exist_ok=True)


def snapshot(case):
    """{relative path: sha256} of every file under case but logs and the lock."""
    out = {}
    for root, _, files in os.walk(case):
        for name in files:
            if any(fnmatch.fnmatch(name, pat) for pat in NOT_OUTPUTS):
                continue
            path = os.path.join(root, name)
            with open(path, "rb") as f:
                out[os.path.relpath(path, case)] = hashlib.sha256(f.read()).hexdigest()
    return out


def run_case(run, bin_dir, work):
    case = os.path.join(work, run["name"])
    shutil.rmtree(case, ignore_errors=True)
    os.makedirs(case)
    copy_inputs(run, case)
    before = snapshot(case)
    for step in run["steps"]:
        cmd = [os.path.join(bin_dir, step[0])]
        cmd += step[1:]
        p = subprocess.run(cmd, cwd=case, capture_output=True, text=True, timeout=1800)
        with open(os.path.join(case, "log." + step[0]), "w") as f:
            f.write(p.stdout + p.stderr)
        if p.returncode != 0:
            raise RuntimeError(f"{run['name']}: {' '.join(step)} failed ({p.returncode}):\n{p.stderr[-2000:]}")
    after = snapshot(case)
    return {rel: h for rel, h in after.items() if before.get(rel) != h}


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--bin", required=True, help="the build folder with oFreq and the importers")
    ap.add_argument("--work", default=os.path.join(os.getcwd(), "identity"), help="where the cases run")
    ap.add_argument("--only", nargs="*", help="run only these runs (by name)")
    ap.add_argument("--write", action="store_true", help="write manifest.json from these runs")
    a = ap.parse_args()
    with open(os.path.join(HERE, "identity.yaml")) as f:
        runs = all_runs = yaml.safe_load(f)["runs"]
    if a.only:
        unknown = set(a.only) - {r["name"] for r in runs}
        if unknown:
            sys.exit(f"check_identity.py: no run named {', '.join(sorted(unknown))} in identity.yaml")
        runs = [r for r in runs if r["name"] in a.only]
    manifest = {}
    if os.path.exists(MANIFEST):
        with open(MANIFEST) as f:
            manifest = json.load(f)
    failures = 0
    for run in runs:
        outputs = run_case(run, os.path.abspath(a.bin), os.path.abspath(a.work))
        if a.write:
            manifest[run["name"]] = dict(sorted(outputs.items()))
            print(f"{run['name']}: {len(outputs)} files recorded")
            continue
        expected = manifest.get(run["name"])
        if expected is None:
            print(f"FAIL {run['name']}: not in manifest.json")
            failures += 1
            continue
        problems = [f"  differs: {p}" for p in sorted(expected) if p in outputs and outputs[p] != expected[p]]
        problems += [f"  not written: {p}" for p in sorted(expected) if p not in outputs]
        problems += [f"  not in the manifest: {p}" for p in sorted(outputs) if p not in expected]
        if problems:
            failures += 1
            print(f"FAIL {run['name']}: {len(problems)} of {len(expected)} files", *problems[:20], sep="\n")
        else:
            print(f"ok   {run['name']}: {len(expected)} files byte-identical")
    if a.write:
        names = {r["name"] for r in all_runs}
        manifest = {k: v for k, v in manifest.items() if k in names}
        with open(MANIFEST, "w") as f:
            json.dump(manifest, f, indent=1, sort_keys=True)
            f.write("\n")
        return 0
    print(f"{len(runs) - failures} of {len(runs)} runs byte-identical")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
