#!/usr/bin/env python3
"""Unit tests of the Python test tooling itself: the dictionary reader/writer, the reference
implementation, and the random-case harness (run against fake_ofreq.py, the reference
dressed up as an oFreq binary, with and without deliberate mistakes).

    python3 -m unittest -v test_python_tools        (from tests/python)
"""

from __future__ import annotations

import io
import os
import sys
import contextlib
import tempfile
import unittest

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "python"))
import eom_reference as ref  # noqa: E402
from ofreq import foamdict  # noqa: E402
import random_cases  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
FAKE = os.path.join(HERE, "fake_ofreq.py")


class FoamDictTest(unittest.TestCase):
    def test_constructs(self):
        text = r'''
        /* block
           comment */ FoamFile { version 2.0; format ascii; class dictionary;
                                 location "constant"; object bodies; }
        a 1;   // line comment
        b -2.5e-3;
        w word;
        s "quoted \"string\" with ; and { }";
        l (1 (2 3) ((4 5) (6 7)) ());
        c (1.5 -2);
        m a b 3;
        e;
        sub { x 1; inner { y (0 0 1); } }
        ref $sub/inner/y;
        '''
        d = foamdict.parse_string(text)
        self.assertEqual(d["FoamFile"]["object"], "bodies")
        self.assertEqual(d["FoamFile"]["location"], "constant")
        self.assertEqual(d["a"], 1.0)
        self.assertEqual(d["b"], -2.5e-3)
        self.assertEqual(d["w"], "word")
        self.assertEqual(d["s"], 'quoted "string" with ; and { }')
        self.assertEqual(d["l"], [1.0, [2.0, 3.0], [[4.0, 5.0], [6.0, 7.0]], []])
        self.assertEqual(foamdict.complex_of(d["c"]), complex(1.5, -2))
        self.assertEqual(d["m"], ["a", "b", 3.0])
        self.assertIsNone(d["e"])
        self.assertEqual(d["sub"]["inner"]["y"], [0.0, 0.0, 1.0])
        self.assertEqual(d["ref"], [0.0, 0.0, 1.0])

    def test_include_and_macros(self):
        with tempfile.TemporaryDirectory() as tmp:
            os.makedirs(os.path.join(tmp, "system", "inc"))
            with open(os.path.join(tmp, "system", "inc", "waves"), "w") as f:
                f.write('FoamFile { object waves; }\ndirections (0 $d2);\n#include "more"\n')
            with open(os.path.join(tmp, "system", "inc", "more"), "w") as f:
                f.write("extra 7;\n")
            with open(os.path.join(tmp, "system", "controlDict"), "w") as f:
                f.write('FoamFile { object controlDict; }\nd2 90;\n#include "inc/waves"\n'
                        'body { mass 5; com (1 2 3); ref $com; up $../d2; top $:d2; }\n'
                        'copy { $body; mass 6; }\n')
            d = foamdict.parse_file(os.path.join(tmp, "system", "controlDict"))
        self.assertEqual(d["FoamFile"]["object"], "controlDict")  # not the included one
        self.assertEqual(d["directions"], [0.0, 90.0])
        self.assertEqual(d["extra"], 7.0)
        self.assertEqual(d["body"]["ref"], [1.0, 2.0, 3.0])
        self.assertEqual(d["body"]["up"], 90.0)
        self.assertEqual(d["body"]["top"], 90.0)
        self.assertEqual(d["copy"]["mass"], 6.0)
        self.assertEqual(d["copy"]["ref"], [1.0, 2.0, 3.0])

    def test_errors_name_file_and_line(self):
        cases = {
            "a 1": "missing ';'",
            "x { a 1 }": "missing ';'",
            "a { b 1;": "unclosed '{'",
            "a (1 2;": "unclosed '('",
            'a "abc;': "unterminated string",
            "a 1; /* x": "unterminated /* comment",
            "a 1;\na 2;": "duplicate keyword 'a'",
            "a $nope;": "not defined",
            "}": "unexpected '}'",
            '#include "missing"': "cannot open",
            "#weird x": "unknown directive",
        }
        for text, msg in cases.items():
            with self.subTest(text=text):
                with self.assertRaises(foamdict.FoamDictError) as cm:
                    foamdict.parse_string(text, "case/system/controlDict")
                self.assertIn(msg, str(cm.exception))
                self.assertIn("case/system/controlDict:", str(cm.exception))
        with self.assertRaises(foamdict.FoamDictError) as cm:
            foamdict.parse_string("a 1;\n\nb (1\n 2;", "f")
        self.assertIn("f:3:", str(cm.exception))  # the line of the unclosed '('

    def test_writer_round_trip(self):
        rng = np.random.default_rng(3)
        data = {
            "x": float(rng.normal()), "tiny": 1e-300, "big": -1.5e300, "i": 17,
            "word": "surge", "path": "constant/hydroData", "spaces": 'a "b" c',
            "c": complex(rng.normal(), rng.normal()),
            "matrix": rng.normal(size=(4, 4)), "cube": rng.normal(size=(2, 3, 2)),
            "cmat": rng.normal(size=(2, 3)) + 1j * rng.normal(size=(2, 3)),
            "nested": {"deeper": {"list": [1.0, [2.0, [3.0]]], "empty": []}},
        }
        with tempfile.TemporaryDirectory() as tmp:
            p = os.path.join(tmp, "d")
            foamdict.write_file(p, data, location="constant", banner="a banner")
            back = foamdict.parse_file(p)
        self.assertEqual(back["FoamFile"]["object"], "d")
        self.assertEqual(back["x"], data["x"])
        self.assertEqual(back["tiny"], 1e-300)
        self.assertEqual(back["big"], -1.5e300)
        self.assertEqual(back["i"], 17.0)
        self.assertEqual(back["word"], "surge")
        self.assertEqual(back["path"], "constant/hydroData")
        self.assertEqual(back["spaces"], 'a "b" c')
        self.assertEqual(foamdict.complex_of(back["c"]), data["c"])
        np.testing.assert_array_equal(np.array(back["matrix"]), data["matrix"])
        np.testing.assert_array_equal(np.array(back["cube"]), data["cube"])
        cm = np.array(back["cmat"])
        np.testing.assert_array_equal(cm[..., 0] + 1j * cm[..., 1], data["cmat"])
        self.assertEqual(back["nested"], data["nested"])
        with self.assertRaises(ValueError):
            foamdict.format_value(float("nan"))


class ReferenceTest(unittest.TestCase):
    def test_selftest(self):
        ref.selftest(verbose=False)

    def _case(self, tmp, body_extra=None, forces=None, control=None, hydro=None):
        c = {"application": "oFreq", "frequencies": [1.0]}
        c.update(control or {})
        foamdict.write_file(os.path.join(tmp, "system", "controlDict"), c)
        body = {"mass": 1.0, "inertia": [1.0, 0, 0, 1.0, 0, 1.0], "centreOfMass": [0.0, 0, 0],
                "dofs": ["heave"], "forces": ["k", "f"]}
        body.update(body_extra or {})
        foamdict.write_file(os.path.join(tmp, "constant", "bodies"), {"b": body})
        f = {"k": {"type": "reactive", "stiffness": [[4.0]]},
             "f": {"type": "active", "values": {"heave": complex(1, 0)}}}
        f.update(forces or {})
        foamdict.write_file(os.path.join(tmp, "constant", "forces"), f)
        if hydro:
            foamdict.write_file(os.path.join(tmp, "constant", "hydroData", "h"), hydro,
                                foam_class="hydroData")
        return tmp

    def test_heave_oscillator_and_orders(self):
        # (k - omega^2 m + i omega c - i omega^3 d3 + omega^4 d4) x = f
        with tempfile.TemporaryDirectory() as tmp:
            self._case(tmp, forces={"k": {"type": "reactive", "order0": [[4.0]],
                                          "damping": {"heave": {"heave": 0.5}},
                                          "order3": [[0.25]], "order4": [[0.125]]}},
                       control={"frequencies": {"start": 0.5, "end": 1.5, "number": 3}})
            res = ref.solve_case(tmp)
        for r in res:
            w = r["frequency"]
            expect = 1.0 / (4 - w ** 2 + 0.5j * w - 0.25j * w ** 3 + 0.125 * w ** 4)
            self.assertAlmostEqual(complex(r["motion"]["b"][0, 0]), expect, places=14)
        self.assertEqual([r["frequency"] for r in res], [0.5, 1.0, 1.5])

    def test_errors(self):
        hydro = {"dofs": ["heave", "surge"], "referencePoint": [0.0, 0, 0],
                 "frequencies": [0.5, 2.0], "directions": [0.0, 89.99999999999999],
                 "hydrostaticStiffness": np.eye(2), "addedMass": np.zeros((2, 2, 2)),
                 "damping": np.zeros((2, 2, 2)), "excitation": np.zeros((2, 2, 2), complex)}
        bad = [
            ({"forces": {"f": {"type": "active", "frequencies": [1.5, 2.0],
                               "values": {"heave": [complex(1), complex(2)]}}}},
             "outside the range"),
            ({"forces": {"k": {"type": "reactive", "order0": [[1.0]], "stiffness": [[1.0]]}}},
             "given twice"),
            ({"forces": {"k": {"type": "reactive", "order0": [[1.0, 2.0]]}}}, "expected a list of 1"),
            ({"forces": {"k": {"type": "reactive", "order1": {"pitch": {"heave": 1.0}}}}},
             "not a DOF"),
            ({"body_extra": {"mass": -1.0}}, "must be > 0"),
            ({"body_extra": {"dofs": ["heave", "heave"]}}, "duplicate"),
            ({"body_extra": {"forces": ["nope"]}}, "unknown force"),
            ({"body_extra": {"hydroBody": "h"}, "hydro": hydro,
              "control": {"frequencies": [2.5]}}, "outside the range"),
            ({"body_extra": {"hydroBody": "h", "referencePoint": [0.0, 0, 1]},
              "hydro": hydro}, "reference point"),
            ({"body_extra": {"hydroBody": "h", "dofs": ["pitch"]}, "hydro": hydro},
             "not in database"),
        ]
        for kw, msg in bad:
            with self.subTest(kw=kw), tempfile.TemporaryDirectory() as tmp:
                self._case(tmp, **kw)
                with self.assertRaises(ref.CaseError) as cm:
                    ref.solve_case(tmp)
                self.assertIn(msg, str(cm.exception))
        # 90 degrees finds the database direction stored as 89.99999999999999
        with tempfile.TemporaryDirectory() as tmp:
            self._case(tmp, body_extra={"hydroBody": "h"}, hydro=hydro,
                       control={"directions": [90.0]})
            ref.solve_case(tmp)


class HarnessTest(unittest.TestCase):
    def run_harness(self, *args, mutation=None):
        env_before = os.environ.get("FAKE_OFREQ_MUTATION")
        if mutation:
            os.environ["FAKE_OFREQ_MUTATION"] = mutation
        out = io.StringIO()
        try:
            with contextlib.redirect_stdout(out), tempfile.TemporaryDirectory() as tmp:
                rc = random_cases.main(list(args) + ["--keep", tmp])
        finally:
            if env_before is None:
                os.environ.pop("FAKE_OFREQ_MUTATION", None)
            else:
                os.environ["FAKE_OFREQ_MUTATION"] = env_before
        return rc, out.getvalue()

    def test_dry(self):
        rc, out = self.run_harness("--dry", "--count", "25", "--seed", "11")
        self.assertEqual(rc, 0, out)
        self.assertTrue(out.rstrip().endswith("25 passed, 0 failed"), out)

    def test_against_fake_ofreq(self):
        rc, out = self.run_harness("--ofreq", FAKE, "--count", "12", "--seed", "12")
        self.assertEqual(rc, 0, out)
        self.assertTrue(out.rstrip().endswith("12 passed, 0 failed"), out)

    def test_detects_mistakes(self):
        for mutation in ("order3Sign", "offsetSign", "dbOrder", "conjugate"):
            with self.subTest(mutation=mutation):
                rc, out = self.run_harness("--ofreq", FAKE, "--count", "12", "--seed", "13",
                                           mutation=mutation)
                self.assertEqual(rc, 1, out)
                self.assertIn("FAIL case", out)
                self.assertRegex(out.rstrip().splitlines()[-1], r"^\d+ passed, [1-9]\d* failed$")

    def test_deterministic(self):
        with tempfile.TemporaryDirectory() as a, tempfile.TemporaryDirectory() as b:
            random_cases.build_case(4, 2, os.path.join(a, "c"))
            random_cases.build_case(4, 2, os.path.join(b, "c"))
            for rel in ("system/controlDict", "constant/bodies", "constant/forces"):
                with open(os.path.join(a, "c", rel)) as fa, open(os.path.join(b, "c", rel)) as fb:
                    self.assertEqual(fa.read(), fb.read())


if __name__ == "__main__":
    unittest.main()
