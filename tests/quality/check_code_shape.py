#!/usr/bin/env python3
"""Fails when the C++ of src/ breaks issue 8's code-shape rules.

    check_code_shape.py [--src DIR]   check every .cpp/.hpp under DIR (default: the src/ beside tests/)
    check_code_shape.py --selftest    plant a breach of each rule in a temporary tree and expect each reported,
                                      and a run one line short of the rule and expect it not reported

Rule 1, function size: no function over 80 lines or with a cyclomatic complexity over 20, as lizard 1.26.1
measures them (`lizard -L 80 -C 20 -w`; its complexity counts && and || as decisions). The one exception is
EXCEPTIONS below, each with its reason; the function's own comment says the same.

Rule 2, repetition: no run of MIN_RUN (6) or more consecutive significant lines stands twice in src/, either
the same lines (whitespace-normalised) or the same shape (every identifier, number, string and character
literal replaced by a placeholder; keywords, operators and punctuation kept), so that copied code with other
names counts too. lizard's -Eduplicate is token-threshold based and is not this rule, hence this detector.
What counts:
  - A significant line is a line of code with its comments removed that is none of: blank; only braces and
    punctuation (`}`, `};`, `});`, `) {`); a lone `break;`, `continue;`, `return;`, `else`, `} else {`, `try {`,
    `do {`, `default:`, an access specifier (`public:`); a preprocessor line (`#include` blocks, `#pragma once`);
    a namespace opener or closer, or `using namespace`. Those are the grammar of any file, not logic.
  - A run is reported only when it also holds at least MIN_TOKENS (30) tokens: six lines of a few tokens each
    (`++n;`, `s += x;`) are no code worth sharing and every file has them in some order.
  - A line made of string literals only (with `+ ) ; ,`) is the continuation of a message: prose, not code.
  - A run of lines of one or two shapes only (a table: twenty `if (x == k) y = v;`) is not reported.
  - The two places of a pair never overlap (a run that repeats itself inside one loop body is not two places).
Prints one line per pair, `file:line-line ~ file:line-line (identical|same shape)`; exit status 1 if any rule
is broken, 0 otherwise.
"""
import argparse
import hashlib
import os
import re
import shutil
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
SRC = os.path.join(os.path.dirname(os.path.dirname(HERE)), "src")

MAX_LINES = 80
MAX_CCN = 20
MIN_RUN = 6
MIN_TOKENS = 30
SOURCE_EXTENSIONS = (".cpp", ".hpp", ".h", ".cc")

# The functions allowed over the size limits, and why (issue 8 names the one exception).
EXCEPTIONS = {
    "ofreq::dict::Lexer::next": "the dictionary lexer's table: one switch over the character classes reads best "
                                "as one table, and its cursor is shared by every branch",
}

# ---------------------------------------------------------------------------------------------------- rule 1

LIZARD_WARNING = re.compile(r"^(?P<file>.+?):(?P<line>\d+): warning: (?P<name>.+?) has (?P<nloc>\d+) NLOC, "
                            r"(?P<ccn>\d+) CCN, \d+ token, \d+ PARAM, (?P<length>\d+) length")


def function_size_breaches(src):
    """Lines `file:line: name: N lines, CCN C` for every function over the limits but the EXCEPTIONS."""
    cmd = [sys.executable, "-m", "lizard", "-L", str(MAX_LINES), "-C", str(MAX_CCN), "-w", src]
    try:
        run = subprocess.run(cmd, capture_output=True, text=True, timeout=600)
    except subprocess.TimeoutExpired:
        return ["lizard did not finish in 600 s"]
    # lizard exits 1 when it warns, and so does Python on an uncaught exception: a traceback is a failure.
    if run.returncode not in (0, 1) or "No module named lizard" in run.stderr or "Traceback" in run.stderr:
        return ["cannot run lizard (%s): install tests/requirements.txt (bin/tools/ensureDependencies)"
                % (run.stderr.strip().splitlines() or ["exit status %d" % run.returncode])[-1]]
    breaches = []
    for line in run.stdout.splitlines():
        m = LIZARD_WARNING.match(line.strip())
        if not m:
            if ": warning: " in line:  # a warning this script cannot read must not pass unseen
                breaches.append("cannot read lizard's line: " + line.strip())
            continue
        if m["name"] in EXCEPTIONS:
            continue
        breaches.append("%s:%s: %s has %s lines and cyclomatic complexity %s (limits %d lines, %d)"
                        % (os.path.relpath(m["file"], src), m["line"], m["name"], m["length"], m["ccn"],
                           MAX_LINES, MAX_CCN))
    return breaches

# ---------------------------------------------------------------------------------------------------- rule 2

KEYWORDS = set("""
alignas alignof and asm auto bool break case catch char char16_t char32_t class const constexpr const_cast
continue decltype default delete do double dynamic_cast else enum explicit export extern false float for friend
goto if inline int long mutable namespace new noexcept not nullptr operator or private protected public register
reinterpret_cast return short signed sizeof static static_assert static_cast struct switch template this
thread_local throw true try typedef typeid typename union unsigned using virtual void volatile wchar_t while
override final size_t
""".split())

TOKEN = re.compile(r"""
    (?P<string>[uUL]?R"(?P<delim>[^(\s]*)\(.*?\)(?P=delim)"|(?:u8|[uUL])?"(?:\\.|[^"\\])*")
  | (?P<char>(?:u8|[uUL])?'(?:\\.|[^'\\])+')
  | (?P<number>\.?\d(?:[\w.']|[eEpP][+-])*)
  | (?P<ident>[A-Za-z_]\w*)
  | (?P<op>::|->\*?|\.\.\.|<<=|>>=|<=>|[-+*/%^&|<>!=]=|&&|\|\||\+\+|--|<<|>>|\S)
""", re.VERBOSE)

# Lines that are the grammar of any file, compared after comments are removed and whitespace normalised.
TRIVIAL = re.compile(r"""^(?:
    [{}()\[\];,:]*                          # braces and punctuation only
  | (?:\}\s*)?else(?:\s*\{)?|try\s*\{|do\s*\{|\}\s*while\s*\(\s*\w+\s*\);|\}\s*catch\s*\(\.\.\.\)\s*\{
  | break;|continue;|return;|default:|public:|private:|protected:
  | \#.*                                    # preprocessor: #include blocks, #pragma once, #if guards
  | (?:inline\s+)?namespace(?:\s+[\w:]+)?(?:\s*=\s*[\w:]+;|\s*\{)?
  | using\s+namespace\s+[\w:]+;
  | \}\s*//.*
)$""", re.VERBOSE)


# What a line made of string literals only may also hold: it continues a message begun on the line above.
STRING_PUNCTUATION = {"S", "+", ")", ";", ",", "(", ":", "?"}


def strip_comments(text):
    """The text with // and /* */ comments blanked (strings and character literals kept), lines preserved."""
    out, i, n = [], 0, len(text)
    while i < n:
        c = text[i]
        if text.startswith("//", i):
            j = text.find("\n", i)
            i = n if j < 0 else j
        elif text.startswith("/*", i):
            j = text.find("*/", i + 2)
            j = n if j < 0 else j + 2
            out.append("\n" * text.count("\n", i, j))
            i = j
        elif c == '"' or c == "'":
            j = i + 1
            while j < n and text[j] != c and text[j] != "\n":
                j += 2 if text[j] == "\\" else 1
            out.append(text[i:j + 1])
            i = j + 1
        else:
            out.append(c)
            i += 1
    return "".join(out)


def significant_lines(text):
    """(line number, normalised text, shape, token count) of every significant line of one file."""
    lines = []
    for number, line in enumerate(strip_comments(text).split("\n"), start=1):
        normal = " ".join(line.split())
        if not normal or TRIVIAL.match(normal):
            continue
        shape, count = [], 0
        for m in TOKEN.finditer(normal):
            count += 1
            kind = m.lastgroup
            if kind == "ident":
                shape.append(m["ident"] if m["ident"] in KEYWORDS else "I")
            elif kind in ("string", "char"):
                shape.append("S")
            elif kind == "number":
                shape.append("N")
            else:
                shape.append(m.group(0))
        if not set(shape) - STRING_PUNCTUATION:
            continue  # the continuation of a message: prose, not code
        lines.append((number, normal, " ".join(shape), count))
    return lines


def source_files(src):
    for root, dirs, files in os.walk(src):
        dirs.sort()
        for f in sorted(files):
            if f.endswith(SOURCE_EXTENSIONS):
                yield os.path.join(root, f)


def repeated_runs(src):
    """Lines `a:first-last ~ b:first-last (kind)` for every maximal repeated run of the rule."""
    files = {}
    for path in source_files(src):
        with open(path, encoding="utf-8", errors="replace") as f:
            files[os.path.relpath(path, src)] = significant_lines(f.read())
    # Every window of MIN_RUN significant lines, by the hash of its shape.
    windows = {}
    for name, lines in files.items():
        for k in range(len(lines) - MIN_RUN + 1):
            key = hashlib.blake2b("\n".join(l[2] for l in lines[k:k + MIN_RUN]).encode(), digest_size=12).digest()
            windows.setdefault(key, []).append((name, k))
    covered = set()  # (file a, index a, file b, index b) already inside a reported run
    pairs = []
    for places in windows.values():
        if len(places) < 2 or len(places) > 50:  # a shape in 50 places is a idiom of the language, not a copy
            continue
        for x in range(len(places)):
            for y in range(x + 1, len(places)):
                (fa, ia), (fb, ib) = places[x], places[y]
                if (fa, ia, fb, ib) in covered:
                    continue
                a, b = files[fa], files[fb]
                if fa == fb and abs(ia - ib) < MIN_RUN:
                    continue  # overlapping places
                # Extend backwards and forwards while the shapes agree.
                while ia > 0 and ib > 0 and a[ia - 1][2] == b[ib - 1][2] and not (fa == fb and ia - 1 <= ib - 1 < ia):
                    ia, ib = ia - 1, ib - 1
                length = MIN_RUN
                while (ia + length < len(a) and ib + length < len(b) and a[ia + length][2] == b[ib + length][2]
                       and not (fa == fb and ia + length >= ib)):
                    length += 1
                for d in range(length - MIN_RUN + 1):
                    covered.add((fa, ia + d, fb, ib + d))
                if sum(l[3] for l in a[ia:ia + length]) < MIN_TOKENS:
                    continue
                if len({l[2] for l in a[ia:ia + length]}) <= 2:
                    continue  # a column of lines of one or two shapes (a table of cases): no copy to share
                same = all(a[ia + d][1] == b[ib + d][1] for d in range(length))
                pairs.append("%s:%d-%d ~ %s:%d-%d (%s)" % (fa, a[ia][0], a[ia + length - 1][0], fb, b[ib][0],
                                                           b[ib + length - 1][0], "identical" if same else "same shape"))
    return sorted(set(pairs))

# ---------------------------------------------------------------------------------------------------- checks


def check(src):
    files = list(source_files(src))
    if not files:
        print("codeShape: no .cpp/.hpp file under %s" % src)
        return 1
    print("codeShape: %d files checked" % len(files))
    breaches = function_size_breaches(src)
    runs = repeated_runs(src)
    for b in breaches:
        print("function size: " + b)
    for r in runs:
        print("repeated lines: " + r)
    return 1 if breaches or runs else 0


SELFTEST_FILES = {
    # Rule 1: an 81-line function, and one of cyclomatic complexity 21 (20 ifs).
    "long.cpp": "int longFunction(int x) {\n" + "".join("    x = x * 3 + %d;\n" % k for k in range(78)) + "    return x;\n}\n",
    "complex.cpp": "int complexFunction(int x) {\n" + "".join("    if (x == %d) x += %d;\n" % (k, k + 1) for k in range(20))
                   + "    return x;\n}\n",
    # lizard names an operator with spaces ("Table::operator ( )"): it must be reported like any function.
    "operator.cpp": "struct Table {\n    int operator()(int x) const;\n};\nint Table::operator()(int x) const {\n"
                    + "".join("    if (x == %d) x += %d;\n" % (k, k + 1) for k in range(20)) + "    return x;\n}\n",
    # Rule 2: a six-line run twice, identically; and renamed.
    "copyA.cpp": """namespace ofreq {
double meanOfSquares(const std::vector<double>& values) {
    double total = 0.0;
    for (double v : values) total += v * v;
    const double count = static_cast<double>(values.size());
    if (count == 0) throw std::invalid_argument("no values to average");
    const double mean = total / count;
    return std::sqrt(mean) + 0.5 * count;
}
}  // namespace ofreq
""",
    "renamedA.cpp": """std::string bodyLine(const Body& body, int precision) {
    std::string text = "body " + body.name;
    text += " mass " + formatNumber(body.mass, precision);
    if (body.dofs.empty()) text += " (no dofs)";
    for (const Dof& d : body.dofs) text += " " + dofName(d);
    return text + ";";
}
""",
    # Five lines in common only (and the same #include block and namespace lines): not a repeated run.
    "shortA.cpp": """#include <cmath>
#include <string>
#include <vector>
namespace ofreq {
namespace {
double shortA(double a, double b) {
    const double sumOfSquares = a * a + b * b;
    const double root = std::sqrt(sumOfSquares);
    if (!(root > 0)) throw std::invalid_argument("expected a non-zero vector");
    const double scaled = root * 0.25 + sumOfSquares;
    return scaled - 3.0 * root;
}
}  // namespace
}  // namespace ofreq
""",
}


# The second place of each pair, made from the first so that this file does not repeat itself.
SELFTEST_FILES["copyB.cpp"] = "#include <cmath>\n" + SELFTEST_FILES["copyA.cpp"].replace("ofreq", "other")
SELFTEST_FILES["renamedB.cpp"] = SELFTEST_FILES["renamedA.cpp"].replace(
    "bodyLine", "forceLine").replace("Body& body", "Force& force").replace("body.", "force.").replace(
    "precision", "digits").replace("text", "line").replace("dofs", "terms").replace("Dof& d", "Term& t").replace(
    "dofName(d)", "termName(t)").replace('"body "', '"force "')
SELFTEST_FILES["shortB.cpp"] = SELFTEST_FILES["shortA.cpp"].replace(
    "shortA(double a, double b)", "shortB(double x, double y, int unused)").replace("a * a + b * b", "x * x + y * y")


def selftest():
    work = tempfile.mkdtemp(prefix="codeShape-")
    try:
        for name, text in SELFTEST_FILES.items():
            with open(os.path.join(work, name), "w") as f:
                f.write(text)
        breaches = function_size_breaches(work)
        runs = repeated_runs(work)
        failures = []
        expect = [
            ("the 81-line function", any("longFunction has 81 lines" in b for b in breaches)),
            ("the CCN-21 function", any("complexFunction" in b and "complexity 21" in b for b in breaches)),
            ("the identical run", any(r.startswith("copyA.cpp:2-8 ~ copyB.cpp:3-9 (identical)") for r in runs)),
            ("the renamed run", any(r.startswith("renamedA.cpp:1-6 ~ renamedB.cpp:1-6 (same shape)") for r in runs)),
            ("no 5-line run", not any("shortA.cpp" in r for r in runs)),
            ("the CCN-21 operator()", any("operator" in b and "complexity 21" in b for b in breaches)),
            ("nothing else", len(breaches) == 3 and len(runs) == 2),
        ]
        for what, ok in expect:
            print(("ok: " if ok else "FAILED: ") + what)
            if not ok:
                failures.append(what)
        if failures:
            print("reported:\n  " + "\n  ".join(breaches + runs))
        return 1 if failures else 0
    finally:
        shutil.rmtree(work, ignore_errors=True)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--src", default=SRC)
    parser.add_argument("--selftest", action="store_true")
    args = parser.parse_args()
    sys.exit(selftest() if args.selftest else check(os.path.abspath(args.src)))


if __name__ == "__main__":
    main()
