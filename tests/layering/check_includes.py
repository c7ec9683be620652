#!/usr/bin/env python3
"""Fails on an #include in src/ that climbs or crosses outside the module graph of docs/developing.md, and on
a module's CMake target whose links are not that graph.

    check_includes.py [--src DIR]      check every .hpp/.cpp under DIR (default: the src/ beside tests/) and the
                                       target_link_libraries of every CMakeLists.txt above and in it
    check_includes.py --selftest       plant bad includes and a bad link in a temporary copy of src/ and the top
                                       CMakeLists.txt, and expect each reported

A module is a folder of src/ (core, dictionary, ...); each importer (importers/wamit, ...) and each program
(apps/oFreq, ...) is a module of its own. A file may include its own module and every module its module may
reach through ALLOWED (the graph is transitive, as CMake's PUBLIC links are). Prints one line per violation,
`file:line: module A includes "x/y.hpp" of module B, outside A's allowed modules (...)`; exit status 1 if any.
"""
import argparse
import os
import re
import shutil
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
SRC = os.path.join(os.path.dirname(os.path.dirname(HERE)), "src")

# Each module's direct lower modules: the PUBLIC links of its CMake target (CMakeLists.txt). Keep the two and
# docs/developing.md's module map in step.
ALLOWED = {
    "core": [],
    "dictionary": ["core"],
    "hydro": ["dictionary"],
    "waves": ["dictionary"],
    "model": ["hydro"],
    "assembly": ["model"],
    "solver": ["assembly"],
    "postprocessing": ["assembly", "waves"],
    "writers": ["postprocessing"],
    "functionObjects": ["writers"],
    "importers": ["hydro"],
    "importers/wamit": ["importers"],
    "importers/capytaine": ["importers"],
    "importers/nemoh": ["importers"],
    "importers/aqwa": ["importers"],
    "apps/oFreq": ["solver", "functionObjects"],
    "apps/oFreqDiff": ["dictionary"],
    "apps/wamitToOFreq": ["importers/wamit"],
    "apps/capytaineToOFreq": ["importers/capytaine"],
    "apps/nemohToOFreq": ["importers/nemoh"],
    "apps/aqwaToOFreq": ["importers/aqwa"],
}
# The CMake target of each module.
TARGETS = {
    "ofreqCore": "core", "ofreqDictionary": "dictionary", "ofreqHydro": "hydro", "ofreqWaves": "waves",
    "ofreqModel": "model", "ofreqAssembly": "assembly", "ofreqSolver": "solver", "ofreqPost": "postprocessing",
    "ofreqWriters": "writers", "ofreqFunctionObjects": "functionObjects", "ofreqImport": "importers", "ofreqWamit": "importers/wamit",
    "ofreqCapytaine": "importers/capytaine", "ofreqNemoh": "importers/nemoh", "ofreqAqwa": "importers/aqwa",
    "oFreq": "apps/oFreq", "oFreqDiff": "apps/oFreqDiff", "wamitToOFreq": "apps/wamitToOFreq",
    "capytaineToOFreq": "apps/capytaineToOFreq", "nemohToOFreq": "apps/nemohToOFreq",
    "aqwaToOFreq": "apps/aqwaToOFreq",
}
LINK = re.compile(r"target_link_libraries\s*\(([^)]*)\)")
IMPORTER = re.compile(r"^\s*ofreq_importer\s*\(([^)]*)\)", re.M)
INCLUDE = re.compile(r'^\s*#\s*include\s*"([^"]+)"')


def reachable(module):
    """The modules `module` may include: itself and everything below it."""
    seen, todo = {module}, [module]
    while todo:
        for m in ALLOWED[todo.pop()]:
            if m not in seen:
                seen.add(m)
                todo.append(m)
    return seen


def module_of(relpath):
    """The module of a path relative to src/ ("importers/wamit/X.hpp" -> "importers/wamit"), or None."""
    parts = relpath.split("/")
    if len(parts) >= 3 and parts[0] in ("importers", "apps"):
        return parts[0] + "/" + parts[1]
    return parts[0] if len(parts) >= 2 else None


def violations(src):
    found = []
    for root, dirs, files in os.walk(src):
        dirs.sort()
        for name in sorted(files):
            if not name.endswith((".hpp", ".cpp")):
                continue
            path = os.path.join(root, name)
            rel = os.path.relpath(path, src).replace(os.sep, "/")
            mine = module_of(rel)
            if mine not in ALLOWED:
                found.append(f"{rel}: the module {mine} is not in the module graph")
                continue
            allowed = reachable(mine)
            with open(path, encoding="utf-8", errors="replace") as f:
                for number, line in enumerate(f, 1):
                    m = INCLUDE.match(line)
                    if not m:
                        continue
                    target = m.group(1)
                    theirs = module_of(target)
                    if theirs is None or not os.path.isfile(os.path.join(src, target)):
                        found.append(f'{rel}:{number}: "{target}" is not a path from src/ to a file there')
                    elif theirs not in allowed:
                        found.append(f'{rel}:{number}: module {mine} includes "{target}" of module {theirs}, '
                                     f'outside {mine}\'s allowed modules ({" ".join(sorted(allowed))})')
    return found


def link_violations(top):
    """A library must link PUBLIC exactly its ALLOWED modules; a program links modules it may reach, its
    ALLOWED ones among them. Read from every CMakeLists.txt of the top folder and src/."""
    public, linked, where = {}, {}, {}
    files = [os.path.join(top, "CMakeLists.txt")]
    for root, dirs, names in os.walk(os.path.join(top, "src")):
        dirs.sort()
        files += [os.path.join(root, n) for n in sorted(names) if n == "CMakeLists.txt"]
    for path in files:
        if not os.path.isfile(path):
            continue
        with open(path, encoding="utf-8") as f:
            text = re.sub(r"#[^\n]*", "", f.read())
        # ofreq_importer(APP LIBRARY SOURCES...) (top CMakeLists.txt): LIBRARY links PUBLIC ofreqImport, and APP
        # links LIBRARY.
        calls = [f"{w[1]} PUBLIC ofreqImport" for w in (c.group(1).split() for c in IMPORTER.finditer(text))
                 if len(w) >= 2]
        calls += [f"{w[0]} PRIVATE {w[1]}" for w in (c.group(1).split() for c in IMPORTER.finditer(text))
                  if len(w) >= 2]
        for m in [*LINK.finditer(text), *calls]:
            words = (m if isinstance(m, str) else m.group(1)).split()
            if not words or words[0] not in TARGETS:
                continue
            target, scope = words[0], "PRIVATE"
            where[target] = os.path.relpath(path, top)
            for w in words[1:]:
                if w in ("PUBLIC", "PRIVATE", "INTERFACE"):
                    scope = w
                elif w in TARGETS:
                    linked.setdefault(target, set()).add(TARGETS[w])
                    if scope == "PUBLIC":
                        public.setdefault(target, set()).add(TARGETS[w])
    found = []
    for target, module in TARGETS.items():
        if target not in where:
            found.append(f"{target}: no target_link_libraries in CMakeLists.txt or src/")
            continue
        expected = set(ALLOWED[module])
        if not module.startswith("apps/"):
            got = public.get(target, set())
            if got != expected:
                found.append(f"{where[target]}: {target} links PUBLIC {' '.join(sorted(got)) or 'nothing'}, "
                             f"expected the modules {' '.join(sorted(expected)) or '(none)'}")
        else:
            got = linked.get(target, set())
            if not expected <= got or not got <= reachable(module):
                found.append(f"{where[target]}: {target} links {' '.join(sorted(got))}, expected "
                             f"{' '.join(sorted(expected))} and nothing outside {' '.join(sorted(reachable(module)))}")
    return found


def selftest():
    """A planted upward include (hydro -> model), a crossing one (nemoh -> aqwa) and a bare name are reported."""
    with tempfile.TemporaryDirectory() as tmp:
        copy = os.path.join(tmp, "src")
        shutil.copytree(SRC, copy)
        shutil.copy(os.path.join(os.path.dirname(SRC), "CMakeLists.txt"), tmp)
        if violations(copy) or link_violations(tmp):
            print("selftest: the unmodified copy of src/ already has violations")
            return 1
        with open(os.path.join(tmp, "CMakeLists.txt"), "a") as f:
            f.write("target_link_libraries(ofreqWaves PUBLIC ofreqModel)\n")
        links = link_violations(tmp)
        failed = 0
        if len(links) != 1 or "ofreqWaves links PUBLIC dictionary model" not in links[0]:
            print("selftest: the planted link ofreqWaves -> ofreqModel was not reported alone: " + "; ".join(links))
            failed = 1
        plants = {
            "hydro/Interpolation.cpp": ('#include "model/CaseModel.hpp"', 'module hydro includes "model/CaseModel.hpp"'),
            "importers/nemoh/NemohTec.cpp": ('#include "importers/aqwa/AqwaListing.hpp"',
                                              'module importers/nemoh includes "importers/aqwa/AqwaListing.hpp"'),
            "core/Text.cpp": ('#include "Types.hpp"', '"Types.hpp" is not a path from src/'),
        }
        for rel, (line, _) in plants.items():
            with open(os.path.join(copy, rel), "a") as f:
                f.write(line + "\n")
        found = violations(copy)
        for rel, (_, expected) in plants.items():
            if not any(v.startswith(rel + ":") and expected in v for v in found):
                print(f"selftest: the planted {plants[rel][0]} in {rel} was not reported")
                failed = 1
        if len(found) != len(plants):
            print("selftest: expected exactly the planted violations, found:\n  " + "\n  ".join(found))
            failed = 1
        print("selftest: " + ("FAILED" if failed else "every planted include and link reported"))
        return failed


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--src", default=SRC)
    ap.add_argument("--selftest", action="store_true")
    a = ap.parse_args()
    if a.selftest:
        return selftest()
    found = violations(a.src) + link_violations(os.path.dirname(os.path.abspath(a.src)))
    for v in found:
        print(v)
    print(f"includeGraph: {len(found)} include(s) or link(s) outside the module graph" if found else
          "includeGraph: every #include in src/ and every module's links stay inside the module graph")
    return 1 if found else 0


if __name__ == "__main__":
    sys.exit(main())
