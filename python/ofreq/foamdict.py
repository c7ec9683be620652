"""OpenFOAM-style dictionary reader and writer for the oFreq Python test tooling.

Written from the case-format description in issue 2 (not from the C++ parser), so that the
independent reference implementation (eom_reference.py) and the random-case generator
(random_cases.py) share one reader for oFreq's inputs and outputs.

Supported syntax
    FoamFile { ... }            optional header; returned like any other sub-dictionary
    // ...   /* ... */          comments (an unterminated block comment is an error)
    keyword value;              one value; `keyword a b c;` gives the list [a, b, c]
    name { ... }                sub-dictionary
    ( ... )                     lists, nested freely; may also hold `{ }` dictionaries
    "quoted string"             with \\" and \\\\ escapes; returned as str
    numbers                     returned as float (the format says "numbers are doubles")
    words                       returned as str (nan and inf stay words: the caller decides)
    #include "file"             relative to the including file; its entries are merged here
    #includeIfPresent "file"    the same, silently skipped when the file does not exist
    $name                       macro: a deep copy of the entry `name` found in the current
                                dictionary or, failing that, in an enclosing one; `$a/b` walks
                                into sub-dictionaries, `$../a` starts one dictionary up,
                                `$:a` at the top level. `$name;` alone as an entry of a
                                dictionary merges that sub-dictionary's entries in place.

Result types: dict (insertion-ordered), list, float, str, None (for `keyword;`).

A keyword given twice in the same dictionary is an error, except that entries merged by
`#include` or `$dict;` may be overridden by later entries (the usual OpenFOAM "defaults then
overrides" idiom).
"""

from __future__ import annotations

import copy
import math
import os
import re
from typing import Any

__all__ = [
    "FoamDictError",
    "Raw",
    "parse_string",
    "parse_file",
    "format_value",
    "format_dict",
    "write_file",
    "complex_of",
]


class FoamDictError(Exception):
    """A syntax or lookup error, with the file and line where it happened."""

    def __init__(self, message: str, filename: str | None = None, line: int | None = None):
        where = ""
        if filename is not None:
            where = f"{filename}"
            if line is not None:
                where += f":{line}"
            where += ": "
        super().__init__(where + message)
        self.filename = filename
        self.line = line


# --------------------------------------------------------------------------------------
# Tokeniser
# --------------------------------------------------------------------------------------

# A number as the format writes them (C/C++ strtod style, no hex, no nan/inf).
_NUMBER_RE = re.compile(r"[+-]?(?:\d+\.?\d*|\.\d+)(?:[eE][+-]?\d+)?\Z")
_PUNCT = "{}();"


class _Tok:
    __slots__ = ("kind", "value", "line")

    def __init__(self, kind: str, value: Any, line: int):
        # kind: 'punct' | 'number' | 'word' | 'string' | 'macro' | 'directive' | 'eof'
        self.kind = kind
        self.value = value
        self.line = line

    def __repr__(self) -> str:  # for debugging only
        return f"_Tok({self.kind}, {self.value!r}, line {self.line})"


def _tokenise(text: str, filename: str) -> list[_Tok]:
    toks: list[_Tok] = []
    i, n, line = 0, len(text), 1
    while i < n:
        c = text[i]
        if c == "\n":
            line += 1
            i += 1
        elif c.isspace():
            i += 1
        elif text.startswith("//", i):
            j = text.find("\n", i)
            i = n if j < 0 else j
        elif text.startswith("/*", i):
            j = text.find("*/", i + 2)
            if j < 0:
                raise FoamDictError("unterminated /* comment", filename, line)
            line += text.count("\n", i, j)
            i = j + 2
        elif c in _PUNCT:
            toks.append(_Tok("punct", c, line))
            i += 1
        elif c == '"':
            start_line = line
            j = i + 1
            buf = []
            while True:
                if j >= n:
                    raise FoamDictError("unterminated string", filename, start_line)
                d = text[j]
                if d == "\\" and j + 1 < n:
                    buf.append(text[j + 1])
                    j += 2
                    continue
                if d == '"':
                    break
                if d == "\n":
                    line += 1
                buf.append(d)
                j += 1
            toks.append(_Tok("string", "".join(buf), start_line))
            i = j + 1
        else:
            # A word runs to the next whitespace, punctuation, quote or comment start.
            j = i
            while j < n and not text[j].isspace() and text[j] not in _PUNCT and text[j] != '"':
                if text.startswith("//", j) or text.startswith("/*", j):
                    break
                j += 1
            word = text[i:j]
            if word.startswith("#"):
                toks.append(_Tok("directive", word, line))
            elif word.startswith("$"):
                name = word[1:]
                if name.startswith("{") and name.endswith("}"):
                    name = name[1:-1]
                if not name:
                    raise FoamDictError("empty macro name after '$'", filename, line)
                toks.append(_Tok("macro", name, line))
            elif _NUMBER_RE.match(word):
                toks.append(_Tok("number", float(word), line))
            else:
                toks.append(_Tok("word", word, line))
            i = j
    toks.append(_Tok("eof", None, line))
    return toks


# --------------------------------------------------------------------------------------
# Parser
# --------------------------------------------------------------------------------------


class _Scope:
    """A dictionary being filled, linked to its enclosing dictionary for macro lookup."""

    def __init__(self, data: dict, parent: "_Scope | None"):
        self.data = data
        self.parent = parent
        self.overridable: set[str] = set()  # keys merged by #include / $dict;


class _Parser:
    def __init__(self, text: str, filename: str, include_stack: tuple[str, ...]):
        self.filename = filename
        self.toks = _tokenise(text, filename)
        self.pos = 0
        self.include_stack = include_stack

    # -- token helpers ------------------------------------------------------------------
    def peek(self) -> _Tok:
        return self.toks[self.pos]

    def next(self) -> _Tok:
        t = self.toks[self.pos]
        self.pos += 1
        return t

    def error(self, msg: str, tok: _Tok | None = None) -> FoamDictError:
        tok = tok or self.peek()
        return FoamDictError(msg, self.filename, tok.line)

    # -- grammar ------------------------------------------------------------------------
    def parse_top(self, scope: _Scope) -> None:
        self.parse_entries(scope, closing=None)

    def parse_entries(self, scope: _Scope, closing: _Tok | None) -> None:
        """Entries up to the matching '}' (closing is its '{' token) or to end of file."""
        while True:
            t = self.peek()
            if t.kind == "eof":
                if closing is not None:
                    raise FoamDictError("unclosed '{' (end of file reached)", self.filename,
                                        closing.line)
                return
            if t.kind == "punct" and t.value == "}":
                if closing is None:
                    raise self.error("unexpected '}'")
                self.next()
                return
            if t.kind == "punct" and t.value == ";":  # stray ';' is harmless in OpenFOAM
                self.next()
                continue
            if t.kind == "directive":
                self.parse_directive(scope)
                continue
            if t.kind == "macro":
                # `$dict;` as a whole entry merges a dictionary's entries here.
                self.next()
                end = self.next()
                if not (end.kind == "punct" and end.value == ";"):
                    raise self.error(f"expected ';' after ${t.value} used as an entry", end)
                value = self.lookup(scope, t.value, t)
                if not isinstance(value, dict):
                    raise self.error(f"${t.value} used as an entry is not a dictionary", t)
                for k, v in copy.deepcopy(value).items():
                    scope.data[k] = v
                    scope.overridable.add(k)
                continue
            if t.kind not in ("word", "string", "number"):
                raise self.error(f"expected a keyword, found '{t.value}'")
            self.next()
            key = t.value if t.kind != "number" else _format_number(t.value)
            nt = self.peek()
            if nt.kind == "punct" and nt.value == "{":
                self.next()
                sub = _Scope({}, scope)
                self.parse_entries(sub, closing=nt)
                self.store(scope, key, sub.data, t)
            else:
                self.store(scope, key, self.parse_value_until_semicolon(scope, t), t)

    def store(self, scope: _Scope, key: str, value: Any, tok: _Tok) -> None:
        if key in scope.data and key not in scope.overridable:
            raise self.error(f"duplicate keyword '{key}'", tok)
        scope.overridable.discard(key)
        scope.data[key] = value

    def parse_value_until_semicolon(self, scope: _Scope, key_tok: _Tok) -> Any:
        items = []
        while True:
            t = self.peek()
            if t.kind == "punct" and t.value == ";":
                self.next()
                break
            if t.kind == "eof" or (t.kind == "punct" and t.value == "}"):
                raise FoamDictError(f"missing ';' after the value of '{key_tok.value}'",
                                    self.filename, key_tok.line)
            items.append(self.parse_item(scope))
        if not items:
            return None
        return items[0] if len(items) == 1 else items

    def parse_item(self, scope: _Scope) -> Any:
        t = self.next()
        if t.kind == "punct" and t.value == "(":
            return self.parse_list(scope, t)
        if t.kind == "punct" and t.value == "{":
            sub = _Scope({}, scope)
            self.parse_entries(sub, closing=t)
            return sub.data
        if t.kind in ("number", "word", "string"):
            return t.value
        if t.kind == "macro":
            return copy.deepcopy(self.lookup(scope, t.value, t))
        if t.kind == "directive":
            raise self.error(f"directive '{t.value}' is not allowed inside a value", t)
        raise self.error(f"unexpected '{t.value}'", t)

    def parse_list(self, scope: _Scope, open_tok: _Tok) -> list:
        out = []
        while True:
            t = self.peek()
            if t.kind == "eof":
                raise FoamDictError("unclosed '(' (end of file reached)", self.filename,
                                    open_tok.line)
            if t.kind == "punct" and t.value == ")":
                self.next()
                return out
            if t.kind == "punct" and t.value in ";}":
                raise FoamDictError(f"unclosed '(' (found '{t.value}' on line {t.line})",
                                    self.filename, open_tok.line)
            out.append(self.parse_item(scope))

    def parse_directive(self, scope: _Scope) -> None:
        t = self.next()
        if t.value not in ("#include", "#includeIfPresent"):
            raise self.error(f"unknown directive '{t.value}'", t)
        ft = self.next()
        if ft.kind not in ("string", "word"):
            raise self.error(f"{t.value} needs a file name", ft)
        path = ft.value
        if not os.path.isabs(path):
            base = os.path.dirname(self.filename) if self.filename else "."
            path = os.path.join(base, path)
        if not os.path.isfile(path):
            if t.value == "#includeIfPresent":
                return
            raise self.error(f"#include: cannot open '{ft.value}' ({path})", ft)
        real = os.path.realpath(path)
        if real in self.include_stack:
            raise self.error(f"#include: '{ft.value}' includes itself", ft)
        with open(path, encoding="utf-8") as f:
            text = f.read()
        sub = _Parser(text, path, self.include_stack + (real,))
        # The included entries land in this scope (so `$name` inside the included file
        # sees the including file's entries defined so far, as in OpenFOAM).
        inc_scope = _Scope(scope.data, scope.parent)
        inc_scope.overridable = scope.overridable
        before = set(scope.data)
        had_header = "FoamFile" in scope.data
        saved_header = scope.data.pop("FoamFile", None)
        sub.parse_top(inc_scope)
        # An included file's own FoamFile header describes that file, not this dictionary.
        scope.data.pop("FoamFile", None)
        if had_header:
            scope.data["FoamFile"] = saved_header
        scope.overridable.update(set(scope.data) - before)

    def lookup(self, scope: _Scope, name: str, tok: _Tok) -> Any:
        s: _Scope | None = scope
        if name.startswith(":"):  # `$:a/b`: from the top-level dictionary
            while s.parent is not None:
                s = s.parent
            name = name[1:]
        parts = [p for p in name.split("/") if p]
        while parts and parts[0] == "..":  # `$../a`: start in the enclosing dictionary
            parts.pop(0)
            s = s.parent if s is not None else None
            if s is None:
                raise self.error(f"macro ${name}: no enclosing dictionary", tok)
        if not parts:
            raise self.error(f"bad macro ${name}", tok)
        while s is not None and parts[0] not in s.data:
            s = s.parent
        if s is None:
            raise self.error(f"macro ${name}: '{parts[0]}' is not defined", tok)
        value = s.data[parts[0]]
        for p in parts[1:]:
            if not isinstance(value, dict) or p not in value:
                raise self.error(f"macro ${name}: '{p}' is not defined", tok)
            value = value[p]
        return value


def parse_string(text: str, filename: str = "<string>") -> dict:
    """Parse dictionary text. `filename` is used for messages and to resolve #include."""
    parser = _Parser(text, filename, (os.path.realpath(filename),) if filename else ())
    scope = _Scope({}, None)
    parser.parse_top(scope)
    return scope.data


def parse_file(path: str | os.PathLike) -> dict:
    path = os.fspath(path)
    with open(path, encoding="utf-8") as f:
        text = f.read()
    return parse_string(text, path)


def complex_of(value: Any, what: str = "value") -> complex:
    """A complex number written as the list (re im)."""
    if (not isinstance(value, list) or len(value) != 2
            or not all(isinstance(x, float) for x in value)):
        raise FoamDictError(f"{what}: expected a complex number (re im), found {value!r}")
    return complex(value[0], value[1])


# --------------------------------------------------------------------------------------
# Writer
# --------------------------------------------------------------------------------------


class Raw(str):
    """Text written verbatim. As a value: e.g. Raw('$centreOfMass'). As a dictionary key
    (with value None): a whole line, e.g. {Raw('#include "directions"'): None}."""


_WORD_RE = re.compile(r"[A-Za-z_][A-Za-z0-9_.:<>,+\-]*\Z")


def _format_number(x: float) -> str:
    if isinstance(x, bool):
        raise TypeError("booleans are not dictionary values")
    if isinstance(x, int):
        return str(x)
    if not math.isfinite(x):
        raise ValueError(f"cannot write non-finite number {x!r}")
    # repr is the shortest string that reads back to the same double.
    return repr(float(x))


def format_value(v: Any, indent: int = 0) -> str:
    """One value as dictionary text: numbers, words/strings, complex, (nested) lists, dicts."""
    pad = " " * indent
    if isinstance(v, Raw):
        return str(v)
    if isinstance(v, str):
        if _WORD_RE.match(v) and v not in ("nan", "inf", "NaN", "Inf"):
            return v
        return '"' + v.replace("\\", "\\\\").replace('"', '\\"') + '"'
    if isinstance(v, complex):
        return f"({_format_number(v.real)} {_format_number(v.imag)})"
    if hasattr(v, "dtype") and getattr(v, "shape", None) == ():  # numpy scalar
        kind = v.dtype.kind
        v = complex(v) if kind == "c" else int(v) if kind in "iu" else float(v)
        return format_value(v, indent)
    if isinstance(v, (int, float)):
        return _format_number(v)
    if isinstance(v, dict):
        return "{\n" + format_dict(v, indent + 4) + pad + "}"
    if isinstance(v, (list, tuple)) or hasattr(v, "tolist"):
        items = v.tolist() if hasattr(v, "tolist") else list(v)
        parts = [format_value(x, indent + 4) for x in items]
        flat = "(" + " ".join(parts) + ")"
        # Lists of lists (matrices, tables) one row per line when long, for readable cases.
        if len(flat) > 100 and any(isinstance(x, (list, tuple))
                                   or getattr(x, "ndim", 0) > 0 for x in items):
            inner = " " * (indent + 4)
            return "(\n" + "".join(inner + p + "\n" for p in parts) + pad + ")"
        return flat
    if v is None:
        return ""
    raise TypeError(f"cannot write {type(v).__name__} as a dictionary value")


def format_dict(d: dict, indent: int = 0) -> str:
    """The entries of a dictionary (without braces), `indent` spaces deep."""
    pad = " " * indent
    out = []
    for k, v in d.items():
        if isinstance(k, Raw):
            out.append(pad + str(k) + "\n")
            continue
        key = format_value(k) if isinstance(k, str) else _format_number(k)
        if isinstance(v, dict):
            out.append(f"{pad}{key}\n{pad}{{\n{format_dict(v, indent + 4)}{pad}}}\n")
        elif v is None:
            out.append(f"{pad}{key};\n")
        else:
            out.append(f"{pad}{key:<15} {format_value(v, indent)};\n")
    return "".join(out)


def header(foam_class: str = "dictionary", location: str | None = None,
           object_name: str | None = None) -> dict:
    h: dict = {"version": 2.0, "format": "ascii", "class": foam_class}
    if location is not None:
        h["location"] = Raw('"' + location + '"')
    if object_name is not None:
        h["object"] = object_name
    return h


def write_file(path: str | os.PathLike, entries: dict, foam_class: str | None = "dictionary",
               location: str | None = None, object_name: str | None = None,
               banner: str | None = None) -> None:
    """Write a dictionary file, with a FoamFile header unless foam_class is None."""
    path = os.fspath(path)
    os.makedirs(os.path.dirname(path) or ".", exist_ok=True)
    text = []
    if banner:
        text.append("/*" + "-" * 76 + "*\\\n")
        for line in banner.splitlines():
            text.append("  " + line + "\n")
        text.append("\\*" + "-" * 76 + "*/\n")
    if foam_class is not None:
        if object_name is None:
            object_name = os.path.basename(path)
        text.append("FoamFile\n{\n" + format_dict(header(foam_class, location, object_name), 4)
                    + "}\n// " + "* " * 37 + "//\n\n")
    text.append(format_dict(entries))
    with open(path, "w", encoding="utf-8") as f:
        f.write("".join(text))
