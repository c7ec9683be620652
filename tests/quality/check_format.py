#!/usr/bin/env python3
"""ctest clangFormat: every C++ file of the source tree is formatted as .clang-format says (issue 8).

Formatting differs between clang-format releases, so the check pins the release the project formats with (14, the
one Debian 12 ships); with another release it fails with one line saying so. To format a file: `clang-format -i F`.
Usage: check_format.py TOP, or check_format.py --selftest (proves the check fails: a tree with one formatted and
one unformatted file must report exactly the unformatted one)."""
import os, re, shutil, subprocess, sys, tempfile

MAJOR = 14
here = os.path.dirname(os.path.abspath(__file__))
if sys.argv[1:] == ["--selftest"]:
    with tempfile.TemporaryDirectory() as t:
        shutil.copy(os.path.join(here, "..", "..", ".clang-format"), t)
        os.makedirs(os.path.join(t, "src"))
        with open(os.path.join(t, "src", "good.cpp"), "w") as f:
            f.write("int f(int x) {\n    return x + 1;\n}\n")
        with open(os.path.join(t, "src", "bad.cpp"), "w") as f:
            f.write("int f(int x) {\n    return x + 1;\n}\nint  g( int y ){\n    return y;\n}\n")
        r = subprocess.run([sys.executable, os.path.abspath(__file__), t], capture_output=True, text=True)
        expected = "src/bad.cpp:4: not formatted"
        if r.returncode != 1 or expected not in r.stdout or "good.cpp" in r.stdout:
            sys.exit(f"clangFormat selftest: expected exit 1 and only {expected!r}, got {r.returncode}:\n{r.stdout}")
        print("clangFormat selftest: the unformatted file was reported, the formatted one not")
        sys.exit(0)
top = os.path.abspath(sys.argv[1] if len(sys.argv) > 1 else os.path.join(here, "..", ".."))
try:
    version = subprocess.run(["clang-format", "--version"], capture_output=True, text=True).stdout
except FileNotFoundError:
    sys.exit("clangFormat: no clang-format (apt-get install clang-format)")
m = re.search(r"version (\d+)\.", version)
if not m or int(m.group(1)) != MAJOR:
    sys.exit(f"clangFormat: found {version.strip()!r}, expected clang-format {MAJOR} (the release the tree is "
             "formatted with)")

files = []
for folder in ("src", "tests", "bench"):
    for root, dirs, names in os.walk(os.path.join(top, folder)):
        dirs.sort()
        files += sorted(os.path.join(root, n) for n in names if n.endswith((".cpp", ".hpp", ".h")))

if not files:
    sys.exit(f"clangFormat: no C++ file under {top}/src, tests or bench")
bad = []
for f in files:
    with open(f, "rb") as fh:
        original = fh.read()
    formatted = subprocess.run(["clang-format", "--style=file", "--assume-filename=" + f],
                               input=original, capture_output=True, check=True).stdout
    if formatted != original:
        a, b = original.decode(errors="replace").splitlines(), formatted.decode(errors="replace").splitlines()
        line = next((i + 1 for i, (x, y) in enumerate(zip(a, b)) if x != y), min(len(a), len(b)) + 1)
        bad.append(f"{os.path.relpath(f, top)}:{line}: not formatted (clang-format -i {os.path.relpath(f, top)})")
print(f"clangFormat: {len(files)} files checked, {len(bad)} not formatted")
for b in bad:
    print(b)
sys.exit(1 if bad else 0)
