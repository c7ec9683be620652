#!/usr/bin/env python3
"""Runs tutorials/oFreq/RM3wamit/Allrun as a user would, in a copy laid out like the source tree (bin/tools,
python/, tests/python and the tutorial copied, build/ pointing at the binaries under test), so the sources stay clean.

    run_tutorial.py --source PROJECT_DIR --bin BUILD_DIR --work DIR

Passes when Allrun exits 0 (its last step is the tutorial's own physics check); prints the logs otherwise.
"""
import argparse
import os
import shutil
import subprocess
import sys


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--source", required=True)
    ap.add_argument("--bin", required=True)
    ap.add_argument("--work", required=True)
    a = ap.parse_args()
    shutil.rmtree(a.work, ignore_errors=True)
    os.makedirs(a.work)
    shutil.copytree(os.path.join(a.source, "bin"), os.path.join(a.work, "bin"))
    for folder in ("python", os.path.join("tests", "python")):
        shutil.copytree(os.path.join(a.source, folder), os.path.join(a.work, folder),
                        ignore=shutil.ignore_patterns("__pycache__"))
    tutorial = os.path.join(a.work, "tutorials", "oFreq", "RM3wamit")
    shutil.copytree(os.path.join(a.source, "tutorials", "oFreq", "RM3wamit"), tutorial,
                    ignore=shutil.ignore_patterns("log.*", "hydroData", "postProcessing", "[0-9]*"))
    os.symlink(os.path.abspath(a.bin), os.path.join(a.work, "build"))
    r = subprocess.run(["bash", "./Allrun"], cwd=tutorial, capture_output=True, text=True)
    print(r.stdout, end="")
    if r.returncode != 0:
        print(r.stderr, end="")
        for log in sorted(os.listdir(tutorial)):
            if log.startswith("log."):
                with open(os.path.join(tutorial, log)) as f:
                    print("---- %s (last lines)\n%s" % (log, "".join(f.readlines()[-15:])))
        return 1
    with open(os.path.join(tutorial, "log.checkRM3")) as f:
        print(f.read(), end="")
    return 0


if __name__ == "__main__":
    sys.exit(main())
