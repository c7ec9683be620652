#!/usr/bin/env python3
"""oFreqPlot's options and figures, and the units in the header of every .dat table oFreq writes (unittest).

    test_plot_features.py --bin BUILD_DIR [unittest options]

Two kinds of case:
- a copy of tutorials/oFreq/twoBody run by oFreq with every output (motion derivative3 points forces power
  statistics naturalFrequencies), 21 headings (0 to 180 by 9 degrees), a point on each body, an absorber and a
  sea state: the .dat headers, the power and point-statistics figures, the colour map and -directions;
- synthetic postProcessing/ tables written here (a phase that wraps, a pitch of known amplitude), so that what is
  plotted can be compared with numbers computed here from the same formula, not from oFreq.

What is plotted is read from the matplotlib figures themselves: the test loads bin/oFreqPlot as a module, replaces
its _save(fig, plt, path) by one that keeps the figures, and calls its run() with -jobs 1.
"""
import contextlib
import importlib.machinery
import importlib.util
import io
import math
import os
import re
import shutil
import subprocess
import sys
import tempfile
import unittest

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
TOP = os.path.dirname(os.path.dirname(HERE))
PLOT = os.path.join(TOP, "bin", "oFreqPlot")
TUTORIAL = os.path.join(TOP, "tutorials", "oFreq", "twoBody")
sys.path.insert(0, os.path.join(TOP, "python"))
from ofreq import foamdict  # noqa: E402

BIN = None
WORK = None
FULL = None  # the twoBody case with every output
HEADINGS = [9.0 * k for k in range(21)]


def load_plot_module():
    loader = importlib.machinery.SourceFileLoader("oFreqPlot_under_test", PLOT)
    spec = importlib.util.spec_from_loader(loader.name, loader)
    module = importlib.util.module_from_spec(spec)
    loader.exec_module(module)
    return module


def figures_of(args, only):
    """{file name: figure} of the figures named in `only` that oFreqPlot run(args) would write, drawn by its own
    functions and kept open (its render_all replaced; with -jobs 1 the base's _save is replaced too)."""
    module = load_plot_module()
    kept = {}

    def keep(fig, plt, path):
        if os.path.basename(path) in only:
            kept[os.path.basename(path)] = fig

    def render_all(jobs, processes):
        for path, make in jobs:
            if os.path.basename(path) in only:
                kept[os.path.basename(path)] = make()

    module._save = keep
    module.render_all = render_all
    import matplotlib.pyplot as plt
    plt.close("all")  # the figures of the previous test
    with contextlib.redirect_stdout(io.StringIO()):
        # one process, so the figures stay here (an oFreqPlot without -jobs draws in this process anyway)
        module.run(list(args) + (["-jobs", "1"] if "-jobs" in module.USAGE else []))
    missing = set(only) - set(kept)
    if missing:
        raise AssertionError(f"oFreqPlot {' '.join(args)} draws no {sorted(missing)}")
    return kept


CLI = {}


def cli_figures():
    """The folder of the figures oFreqPlot (the command) writes for the full case, made once."""
    if "out" not in CLI:
        out = os.path.join(WORK, "cli")
        r = run_plot("-case", FULL, "-output", out)
        if r.returncode != 0:
            raise AssertionError(f"oFreqPlot failed: {r.stderr}")
        CLI["out"], CLI["log"] = out, r.stdout
    return CLI["out"]


def run_plot(*args):
    return subprocess.run([sys.executable, PLOT, *args], capture_output=True, text=True, timeout=600)


def panel(fig, ylabel_start):
    """The axes whose y label starts with this text."""
    found = [ax for ax in fig.axes if ax.get_ylabel().startswith(ylabel_start)]
    if not found:
        raise AssertionError(f"no panel '{ylabel_start}...' in {[ax.get_ylabel() for ax in fig.axes]}")
    return found[0]


def data_lines(ax):
    """The plotted series (not the natural-frequency markers, which are vertical lines of two points)."""
    return [ln for ln in ax.get_lines() if len(ln.get_xdata()) > 2]


def write_full_case():
    case = os.path.join(WORK, "twoBodyFull")
    shutil.copytree(TUTORIAL, case, ignore=shutil.ignore_patterns("postProcessing", "[0-9]*", "log.*"))
    control = os.path.join(case, "system", "controlDict")
    with open(control) as f:
        text = f.read()
    text = re.sub(r"directions\s+\([^)]*\);", "directions (%s);" % " ".join("%g" % h for h in HEADINGS), text)
    text = re.sub(r"frequencies\s+\{[^}]*\}", "frequencies { start 0.1; end 2.5; number 25; }", text)
    text = re.sub(r"outputs\s+\([^)]*\);",
                  "outputs (motion derivative3 points forces power statistics naturalFrequencies);", text)
    with open(control, "w") as f:
        f.write(text)
    head = "FoamFile { version 2.0; format ascii; class dictionary; location \"constant\"; object %s; }\n"
    with open(os.path.join(case, "constant", "points"), "w") as f:
        f.write(head % "points" + "bow { body barge; position (30 0 5); }\nmast { body buoy; position (20 1 8); }\n")
    with open(os.path.join(case, "constant", "power"), "w") as f:
        f.write(head % "power" + "rho 1025;\ng 9.81;\nhawser { forces (hawserToBuoy hawserToBarge buoyLine); }\n")
    with open(os.path.join(case, "constant", "waves"), "w") as f:
        f.write(head % "waves" + "storm { spectrum JONSWAP; Hs 4; Tp 10; heading 45; duration 10800; }\n")
    r = subprocess.run([os.path.join(BIN, "oFreq"), "-case", case], capture_output=True, text=True, timeout=600)
    if r.returncode != 0:
        raise RuntimeError(f"oFreq failed on {case}:\n{r.stdout[-2000:]}\n{r.stderr[-2000:]}")
    return case


def write_table(case, quantity, body, rows, header_units=True):
    """postProcessing/<quantity>/<body>.dat in oFreq's layout from rows (omega, direction, dof, complex value)."""
    folder = os.path.join(case, "postProcessing", quantity)
    os.makedirs(folder, exist_ok=True)
    lines = [f"# oFreq {quantity} of body {body} = X, per unit wave amplitude; time dependence exp(+i omega t)",
             "# translations in m/m, rotations in rad/m; phase in degrees",
             "# omega[rad/s] direction[deg] dof amplitude[m/m|rad/m] phase[deg] real[m/m|rad/m] imag[m/m|rad/m]"
             if header_units else "# omega[rad/s] direction[deg] dof amplitude phase[deg] real imag"]
    for w, d, dof, z in rows:
        z = complex(z)
        lines.append(f"{float(w)!r} {float(d)!r} {dof} {abs(z)!r} {math.degrees(math.atan2(z.imag, z.real))!r} "
                     f"{z.real!r} {z.imag!r}")
    with open(os.path.join(folder, body + ".dat"), "w") as f:
        f.write("\n".join(lines) + "\n")


def setUpModule():
    global WORK, FULL
    WORK = tempfile.mkdtemp(prefix="oFreqPlot-features-")
    FULL = write_full_case()


def tearDownModule():
    if WORK and not os.environ.get("KEEP_PLOT_TEST"):
        shutil.rmtree(WORK, ignore_errors=True)


class Headers(unittest.TestCase):
    """Every .dat table oFreq writes names the unit of every column that is not a label (docs/output.md)."""

    # The expected columns, written from the documentation of each table (docs/output.md), not from the program.
    RESPONSE = {"motion": "m/m|rad/m", "derivative3": "(m/s^3)/m|(rad/s^3)/m"}

    def expected(self, rel):
        parts = rel.split(os.sep)
        if parts[0] in self.RESPONSE:
            u = self.RESPONSE[parts[0]]
            return ["omega[rad/s]", "direction[deg]", "dof", f"amplitude[{u}]", "phase[deg]", f"real[{u}]",
                    f"imag[{u}]"]
        if parts[0] == "points":
            u = {"motion": "m/m", "derivative3": "(m/s^3)/m"}[parts[1]]
            return ["omega[rad/s]", "direction[deg]", "component", f"amplitude[{u}]", "phase[deg]", f"real[{u}]",
                    f"imag[{u}]"]
        if parts[0] == "forces":
            u = "N/m|N*m/m"
            return ["omega[rad/s]", "direction[deg]", "label", f"amplitude[{u}]", "phase[deg]", f"real[{u}]",
                    f"imag[{u}]"]
        if parts[0] == "power":
            return ["omega[rad/s]", "direction[deg]", "power[W/m^2]", "captureWidth[m]"]
        if parts[0] == "statistics":
            return ["quantity", "dof", "m0[u^2]", "m1[u^2*rad/s]", "m2[u^2*(rad/s)^2]", "m4[u^2*(rad/s)^4]", "rms[u]",
                    "significantAmplitude[u]", "significantDoubleAmplitude[u]", "Tz[s]", "mostProbableMaximum[u]"]
        if parts[0] == "spectra":
            dofs = {"barge": ["surge", "sway", "heave", "roll", "pitch", "yaw"], "buoy": ["surge", "heave", "pitch"]}
            return ["omega[rad/s]", "S_wave[m^2/(rad/s)]"] + [
                f"S_{d}[{'rad' if d in ('roll', 'pitch', 'yaw') else 'm'}^2/(rad/s)]" for d in dofs[parts[-1][:-4]]]
        raise AssertionError(f"a table this test does not know: postProcessing/{rel}")

    def test_every_table_names_its_units(self):
        post = os.path.join(FULL, "postProcessing")
        tables = sorted(os.path.relpath(os.path.join(d, f), post) for d, _, fs in os.walk(post) for f in fs
                        if f.endswith(".dat"))
        kinds = {t.split(os.sep)[0] for t in tables}
        self.assertEqual(kinds, {"motion", "derivative3", "points", "forces", "power", "statistics", "spectra"})
        for rel in tables:
            with open(os.path.join(post, rel)) as f:
                header = [line for line in f.read().splitlines() if line.startswith("#")]
            columns = header[-1][1:].split()
            with self.subTest(table=rel):
                self.assertEqual(columns, self.expected(rel))
                for c in columns:  # a number column without a unit is what the issue is about
                    self.assertTrue(c in ("dof", "component", "label", "quantity") or re.fullmatch(r"\w+\[\S+\]", c),
                                    c)
                if rel.startswith("statistics"):
                    self.assertTrue(any(h.startswith("# u = ") for h in header), "the statistics say what u is")

    def test_numeric_lines_match_the_columns(self):
        """The header still has one word per column of every data line (the readers split on whitespace)."""
        post = os.path.join(FULL, "postProcessing")
        for d, _, fs in os.walk(post):
            for f in fs:
                if f.endswith(".dat"):
                    with open(os.path.join(d, f)) as fh:
                        lines = fh.read().splitlines()
                    n = len([ln for ln in lines if ln.startswith("#")][-1][1:].split())
                    self.assertTrue(all(len(ln.split()) == n for ln in lines if ln and not ln.startswith("#")), f)


class Options(unittest.TestCase):
    def test_directions_forms(self):
        """Every documented form of -directions selects 0, 45 and 90 of the 21 headings."""
        forms = [["-directions", "(0 45 90)"], ["-directions", "0 45 90"], ["-directions", "0,45,90"],
                 ["-directions", "( 0, 45, 90 )"], ["-directions", "0", "45", "90"],
                 ["-directions", "(", "0", "45", "90", ")"], ["-directions", "(0", "45", "90)"]]
        for form in forms:
            with self.subTest(form=form):
                figs = figures_of(["-case", FULL] + form, ["motion_barge.png", "power_hawser.png"])
                ax = panel(figs["motion_barge.png"], "surge [")
                self.assertEqual(sorted(ln.get_label() for ln in data_lines(ax)), ["0", "45", "90"])
                power = panel(figs["power_hawser.png"], "P [")
                self.assertEqual(len(data_lines(power)), 3)

    def test_directions_after_other_options(self):
        figs = figures_of(["-directions", "0", "90", "-case", FULL], ["motion_buoy.png"])
        self.assertEqual(sorted(ln.get_label() for ln in data_lines(panel(figs["motion_buoy.png"], "heave ["))),
                         ["0", "90"])

    def test_bad_options(self):
        out = os.path.join(WORK, "badOptions")
        for args, words in [(["-directions", "30"], ["no heading 30", "0 9 18"]),
                            (["-directions", "(0 45"], ["unbalanced"]),
                            (["-directions", "(0 fortyfive)"], ["fortyfive"]),
                            (["-directions", "()"], ["empty"]),
                            (["-directions"], ["needs"]),
                            (["-rotationUnits", "grad"], ["rad or deg"]),
                            (["-dpi", "5000"], ["50 to 600"]),
                            (["-jobs", "0"], ["1 to 64"])]:
            with self.subTest(args=args):
                r = run_plot("-case", FULL, "-output", out, *args)
                lines = r.stderr.strip().splitlines()
                self.assertEqual(r.returncode, 1, r.stderr)
                self.assertEqual(len(lines), 1, r.stderr)
                self.assertTrue(lines[0].startswith("oFreqPlot: -"), lines[0])
                for w in words:
                    self.assertIn(w, lines[0])
                self.assertFalse(os.path.exists(out), "nothing written")

    def test_bad_tables(self):
        """A table with a word, a non-finite number or binary where a number belongs: one line naming the file and
        the line, at most about 80 characters of what was found, exit 1, no figure."""
        for what, word in (("a word", "abc"), ("nan", "nan"), ("inf", "-inf"), ("binary", "\x01\x02" + "z" * 5000)):
            with self.subTest(what=what):
                case = os.path.join(WORK, "badTable")
                shutil.rmtree(case, ignore_errors=True)
                write_table(case, "motion", "float", [(w, 0.0, "heave", complex(1, w)) for w in (0.5, 1.0, 1.5)])
                path = os.path.join(case, "postProcessing", "motion", "float.dat")
                with open(path) as f:
                    lines = f.read().splitlines()
                fields = lines[4].split()
                fields[3] = word
                lines[4] = " ".join(fields)
                with open(path, "w") as f:
                    f.write("\n".join(lines) + "\n")
                r = run_plot("-case", case)
                err = r.stderr.strip().splitlines()
                self.assertEqual(r.returncode, 1, r.stderr[-500:])
                self.assertEqual(len(err), 1, r.stderr[-500:])
                self.assertIn("float.dat: data line 2", err[0])
                self.assertIn("expected a finite number", err[0])
                self.assertLess(len(err[0]), 400)
                self.assertFalse(os.path.exists(os.path.join(case, "postProcessing", "plots")))

    def test_no_writing_through_a_symlink_out_of_the_case(self):
        case = os.path.join(WORK, "symlinkedPlots")
        outside = os.path.join(WORK, "outsideTheCase")
        shutil.rmtree(case, ignore_errors=True)
        os.makedirs(outside, exist_ok=True)
        write_table(case, "motion", "float", [(w, 0.0, "heave", complex(1, w)) for w in (0.5, 1.0, 1.5)])
        os.symlink(outside, os.path.join(case, "postProcessing", "plots"))
        r = run_plot("-case", case)
        self.assertEqual(r.returncode, 1, r.stderr)
        self.assertIn("outside the case", r.stderr)
        self.assertEqual(os.listdir(outside), [])
        r = run_plot("-case", case, "-output", outside)  # asked for: written there
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertEqual(os.listdir(outside), ["motion_float.png"])

    def test_help_names_every_option(self):
        r = run_plot("-help")
        self.assertEqual(r.returncode, 0)
        for o in ("-case", "-output", "-directions", "-rotationUnits", "-dpi", "-jobs"):
            self.assertIn(o, r.stdout)

    def test_dpi_and_jobs(self):
        """-dpi sets the pixels per inch; the figures of 1 and 2 processes are the same bytes."""
        import matplotlib.image
        case = os.path.join(WORK, "twoTables")
        omega = np.linspace(0.2, 2.0, 12)
        for body in ("a", "b"):
            write_table(case, "motion", body, [(w, 0.0, "heave", complex(1 / (1 + w), -w)) for w in omega])
        a, b = os.path.join(WORK, "jobs1"), os.path.join(WORK, "jobs2")
        for out, jobs in ((a, "1"), (b, "2")):
            r = run_plot("-case", case, "-output", out, "-jobs", jobs, "-dpi", "60")
            self.assertEqual(r.returncode, 0, r.stderr)
        self.assertEqual(sorted(os.listdir(a)), ["motion_a.png", "motion_b.png"])
        self.assertEqual(sorted(os.listdir(a)), sorted(os.listdir(b)))
        for f in os.listdir(a):
            with open(os.path.join(a, f), "rb") as fa, open(os.path.join(b, f), "rb") as fb:
                self.assertEqual(fa.read(), fb.read(), f)
        height, width = matplotlib.image.imread(os.path.join(a, "motion_a.png")).shape[:2]
        self.assertEqual(width, 11 * 60)  # the RAO figures are 11 inches wide


class Colours(unittest.TestCase):
    def test_distinct_colours_and_colour_bar_past_eight_headings(self):
        fig = figures_of(["-case", FULL], ["motion_barge.png"])["motion_barge.png"]
        for label in ("surge [", "pitch phase"):
            lines = data_lines(panel(fig, label))
            self.assertEqual(len(lines), 21)
            rgb = np.array([np.array(__import__("matplotlib").colors.to_rgb(ln.get_color())) for ln in lines])
            dist = np.sqrt(((rgb[:, None, :] - rgb[None, :, :]) ** 2).sum(-1)) + np.eye(len(rgb))
            self.assertGreater(dist.min(), 0.02, f"{label}: two headings share a colour")
            by_heading = {float(ln.get_label() or "nan"): c for ln, c in zip(lines, rgb)} if label == "surge [" else {}
            if by_heading:
                self.assertGreater(np.linalg.norm(by_heading[0.0] - by_heading[90.0]), 0.3, "0 and 90 look alike")
        bars = [ax for ax in fig.axes if ax.get_ylabel() == "wave heading [deg]" or
                "wave heading" in ax.get_ylabel()]
        self.assertTrue(bars, "a colour bar of the headings")
        self.assertIsNone(fig.legends[0] if fig.legends else None, "no legend of 21 entries")

    def test_legend_up_to_eight_headings(self):
        fig = figures_of(["-case", FULL, "-directions", "(0 27 45 63 90 117 153 180)"], ["motion_barge.png"])[
            "motion_barge.png"]
        self.assertEqual(len(fig.legends), 1)
        self.assertEqual([t.get_text() for t in fig.legends[0].get_texts()],
                         ["0", "27", "45", "63", "90", "117", "153", "180"])
        self.assertFalse([ax for ax in fig.axes if "wave heading" in ax.get_ylabel()])


class Phases(unittest.TestCase):
    def test_phase_is_unwrapped_along_frequency(self):
        """A heave whose true phase runs from 30 to -1170 degrees: the table holds it wrapped to (-180, 180], the
        plot must show the true, continuous phase (per heading: the second heading runs the other way)."""
        case = os.path.join(WORK, "wrapping")
        omega = np.linspace(0.1, 3.0, 60)
        true = {0.0: 30 - 400 * (omega - 0.1), 90.0: -60 + 300 * (omega - 0.1)}
        rows = [(w, d, dof, (1.0 + 0.1 * w) * np.exp(1j * math.radians(true[d][k] + (45 if dof == "surge" else 0))))
                for k, w in enumerate(omega) for d in (0.0, 90.0) for dof in ("surge", "heave")]
        write_table(case, "motion", "float", rows)
        fig = figures_of(["-case", case], ["motion_float.png"])["motion_float.png"]
        for dof, shift in (("surge", 45), ("heave", 0)):
            lines = {float(ln.get_label()): ln for ln in data_lines(panel(fig, f"{dof} ["))}
            phase_lines = data_lines(panel(fig, f"{dof} phase"))
            self.assertEqual(len(phase_lines), 2)
            for d, ln in zip(sorted(lines), phase_lines):
                y = np.asarray(ln.get_ydata(), dtype=float)
                want = true[d] + shift
                want = want - 360 * np.round((want[0] - math.degrees(math.atan2(math.sin(math.radians(want[0])),
                                                                              math.cos(math.radians(want[0]))))) / 360)
                self.assertTrue(np.all(np.isfinite(y)), "no gaps")
                self.assertLess(np.abs(np.diff(y)).max(), 180, "continuous")
                np.testing.assert_allclose(y, want, atol=1e-9)
                np.testing.assert_allclose(np.asarray(ln.get_xdata()), omega)


class RotationUnits(unittest.TestCase):
    def test_degrees_per_metre(self):
        case = os.path.join(WORK, "rotations")
        omega = np.linspace(0.2, 2.0, 10)
        rows = [(w, 0.0, dof, complex(a * w, -0.5 * a)) for w in omega
                for dof, a in (("surge", 0.8), ("pitch", 0.01))]
        write_table(case, "motion", "float", rows)
        for units, factor, label in (("rad", 1.0, "pitch [rad/m]"), ("deg", 180 / math.pi, "pitch [deg/m]")):
            with self.subTest(units=units):
                args = ["-case", case] + (["-rotationUnits", units] if units == "deg" else [])
                fig = figures_of(args, ["motion_float.png"])["motion_float.png"]
                ax = panel(fig, "pitch [")
                self.assertEqual(ax.get_ylabel(), label)
                got = np.asarray(data_lines(ax)[0].get_ydata(), dtype=float)
                np.testing.assert_allclose(got, factor * np.abs(0.01 * omega - 0.005j), rtol=1e-12)
                surge = np.asarray(data_lines(panel(fig, "surge ["))[0].get_ydata(), dtype=float)
                np.testing.assert_allclose(surge, np.abs(0.8 * omega - 0.4j), rtol=1e-12)  # translations unchanged

    def test_spectra_in_degrees_squared(self):
        cols = np.loadtxt(os.path.join(FULL, "postProcessing", "spectra", "storm", "buoy.dat"))
        fig = figures_of(["-case", FULL, "-rotationUnits", "deg"], ["spectra_storm_buoy.png"])["spectra_storm_buoy.png"]
        ax = panel(fig, "S_pitch")
        self.assertIn("deg²", ax.get_ylabel())
        got = np.asarray(data_lines(ax)[0].get_ydata(), dtype=float)
        np.testing.assert_allclose(got, cols[:, 4] * (180 / math.pi) ** 2, rtol=1e-12)
        stats = foamdict.parse_file(os.path.join(FULL, "postProcessing", "statistics", "storm", "motion"))["buoy"]
        pitch = stats["significantAmplitude"][stats["dofs"].index("pitch")]
        texts = " ".join(t.get_text() for t in ax.texts)
        self.assertIn(f"significant amplitude {pitch * 180 / math.pi:.3g}°", texts)


class PowerAndStatistics(unittest.TestCase):
    def test_power_figures(self):
        table = np.loadtxt(os.path.join(FULL, "postProcessing", "power", "hawser.dat"))
        figs = figures_of(["-case", FULL], ["power_hawser.png", "power_seaStates.png"])
        fig = figs["power_hawser.png"]
        for column, label in ((2, "P ["), (3, "capture width [")):
            lines = data_lines(panel(fig, label))
            self.assertEqual(len(lines), 21)
            for ln in lines:
                d = float(ln.get_label()) if ln.get_label() and not ln.get_label().startswith("_") else None
                rows = table[np.isclose(table[:, 1], d)] if d is not None else None
                if rows is not None:
                    order = np.argsort(rows[:, 0])
                    np.testing.assert_allclose(np.asarray(ln.get_ydata(), dtype=float), rows[order, column],
                                               rtol=1e-12)
        sea = foamdict.parse_file(os.path.join(FULL, "postProcessing", "statistics", "storm", "power"))
        fig = figs["power_seaStates.png"]
        heights = [p.get_height() for p in panel(fig, "mean power").patches]
        self.assertEqual(heights, [sea["hawser"]["power"]])
        self.assertEqual([p.get_height() for p in panel(fig, "capture width").patches], [sea["hawser"]["captureWidth"]])

    def test_power_written_by_the_command(self):
        out = cli_figures()
        self.assertNotIn("postProcessing/power (not", CLI["log"])
        for f in ("power_hawser.png", "power_seaStates.png", "points_statistics_storm.png"):
            self.assertTrue(os.path.isfile(os.path.join(out, f)), f)

    def test_point_statistics(self):
        stats = foamdict.parse_file(os.path.join(FULL, "postProcessing", "statistics", "storm", "pointMotion"))
        fig = figures_of(["-case", FULL], ["points_statistics_storm.png"])["points_statistics_storm.png"]
        ax = panel(fig, "motion [m]")
        bars = ax.patches
        # grouped by component (x bars of every point, then y, then z), points in the file's order
        want = [stats[p]["significantAmplitude"][k] for k in range(3) for p in ("bow", "mast")]
        self.assertEqual(len(bars), 6)
        np.testing.assert_allclose([b.get_height() for b in bars], want, rtol=1e-12)
        self.assertTrue(any(w > 0 for w in want))


def write_rao_case(name, headings, dofs=("surge", "sway", "heave", "roll", "pitch", "yaw")):
    """A case of motion, velocity and acceleration tables of body float (one layout), 30 frequencies; in motion,
    heave is zero (a panel with a note) and in the others it is not, so a figure drawn after motion must lose it."""
    case = os.path.join(WORK, name)
    omega = np.linspace(0.2, 2.5, 30)
    for quantity, power in (("motion", 0), ("velocity", 1), ("acceleration", 2)):
        rows = [(w, d, dof, 0 if (dof == "heave" and power == 0) else
                 (1j * w) ** power * (k + 1) / (1 + (w - 0.3 * k) ** 2) * np.exp(-1j * (w + d / 90)))
                for w in omega for d in headings for k, dof in enumerate(dofs)]
        write_table(case, quantity, "float", rows)
    return case


def run_module(module, args):
    with contextlib.redirect_stdout(io.StringIO()):
        module.run(list(args))


class Speed(unittest.TestCase):
    """docs/plots.md, Speed: the figures of one layout are drawn in one matplotlib figure, each emptied of the one
    before, and a glyph is rasterised once per process; the PNGs are the same bytes as fresh figures drawn by
    matplotlib's own text rendering."""

    def counting(self, module, args):
        """(axes made, glyphs rasterised by FreeType) while oFreqPlot run(args) draws and writes its figures."""
        import matplotlib.axes
        from matplotlib import ft2font
        counts = {"axes": 0, "glyphs": 0}
        init, render = matplotlib.axes.Axes.__init__, getattr(ft2font.FT2Font, "_render_glyph", None)

        def counted_init(self, *a, **k):
            counts["axes"] += 1
            init(self, *a, **k)

        def counted_render(self, *a, **k):
            counts["glyphs"] += 1
            return render(self, *a, **k)
        matplotlib.axes.Axes.__init__ = counted_init
        if render is not None:
            ft2font.FT2Font._render_glyph = counted_render
        try:
            run_module(module, args)
        finally:
            matplotlib.axes.Axes.__init__ = init
            if render is not None:
                ft2font.FT2Font._render_glyph = render
        return counts["axes"], counts["glyphs"]

    def test_one_set_of_axes_per_layout(self):
        """Three RAO figures of 6 DOFs (12 panels each) make 12 axes, not 36; drawing them again makes no axes and
        rasterises no glyph (everything drawn is already drawn once in this process)."""
        case = write_rao_case("oneLayout", [0.0, 45.0, 90.0])  # 3 headings: a legend, no colour bar (an axes)
        module = load_plot_module()
        out = os.path.join(WORK, "oneLayoutFigures")
        args = ["-case", case, "-output", out, "-jobs", "1"]
        axes, glyphs = self.counting(module, args)
        self.assertEqual(sorted(os.listdir(out)), ["acceleration_float.png", "motion_float.png", "velocity_float.png"])
        self.assertEqual(axes, 12)
        self.assertGreater(glyphs, 0)
        self.assertEqual(self.counting(module, args), (0, 0))

    def test_same_bytes_as_fresh_figures(self):
        """Every figure of two cases (the synthetic one, 21 headings with colour bars, and the full twoBody case:
        RAOs of bodies and points, power, spectra, statistics) drawn with reuse and the glyph cache is the same PNG
        as the same figure drawn in a new matplotlib figure with matplotlib's own text drawing."""
        for case in (write_rao_case("sameBytes", HEADINGS), FULL):
            with self.subTest(case=os.path.basename(case)):
                fast, fresh = os.path.join(case + "Fast"), os.path.join(case + "Fresh")
                run_module(load_plot_module(), ["-case", case, "-output", fast, "-jobs", "1"])
                module = load_plot_module()
                module._CANVAS[:] = []
                module._glyph_cache_canvas = lambda: None  # matplotlib's FigureCanvasAgg
                module.release_figure = lambda fig: None  # every figure new
                run_module(module, ["-case", case, "-output", fresh, "-jobs", "1"])
                self.assertEqual(sorted(os.listdir(fast)), sorted(os.listdir(fresh)))
                self.assertGreater(len(os.listdir(fast)), 2)
                for f in sorted(os.listdir(fast)):
                    with open(os.path.join(fast, f), "rb") as a, open(os.path.join(fresh, f), "rb") as b:
                        self.assertTrue(a.read() == b.read(), f"{f}: not the bytes of a fresh figure")


class Layout(unittest.TestCase):
    def test_nothing_drawn_at_the_edges(self):
        """Nothing is clipped: the outermost 2 pixels of every figure are background (titles, keys, axis labels
        all inside), for a wide and a narrow (one-column spectra) figure."""
        import matplotlib.image
        out = cli_figures()
        for f in sorted(os.listdir(out)):
            with self.subTest(figure=f):
                img = matplotlib.image.imread(os.path.join(out, f))[:, :, :3]
                border = np.concatenate([img[:2].reshape(-1, 3), img[-2:].reshape(-1, 3), img[:, :2].reshape(-1, 3),
                                         img[:, -2:].reshape(-1, 3)])
                self.assertGreater(border.min(), 0.97, "ink at the edge: something is clipped")


if __name__ == "__main__":
    argv = sys.argv[:1]
    rest = sys.argv[1:]
    while rest:
        a = rest.pop(0)
        if a == "--bin":
            BIN = rest.pop(0)
        else:
            argv.append(a)
    if not BIN or not os.access(os.path.join(BIN, "oFreq"), os.X_OK):
        sys.exit("usage: test_plot_features.py --bin BUILD_DIR (the folder of oFreq)")
    unittest.main(argv=argv)
