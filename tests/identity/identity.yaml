# The byte-identity check of issue 8 ("One house"): every tutorial's import and solve, every reference case, every
# importer on the test data and one case with every output and every spectrum, each run from a fresh copy of its
# git-tracked inputs, and every file it writes (logs aside) compared byte for byte with manifest.json, made on the
# main of before the refactor (tag issue8-base). It proves that a reshaping changes no output byte; the values
# themselves are proved right by the tests that check them (the regression cases, the tutorials' checks, the
# importers' validations). Usage: check_identity.py --bin BUILD [--work DIR] [--write] [--only NAME].
#
# A run: `copy` folders (git-tracked files, without frequency folders, postProcessing/, reference/ and logs)
# into the case, then an optional `overlay` folder of this directory, then `steps`, each an application of
# BUILD and its arguments, run in the case; an argument starting with "@/" is a path from the project's top.
runs:
  - name: cases/singleBody
    copy: cases/singleBody
    steps: [[oFreq]]
  - name: cases/twoBody
    copy: cases/twoBody
    steps: [[oFreq]]
  - name: cases/twoBodyUnsymmetric
    copy: cases/twoBodyUnsymmetric
    steps: [[oFreq]]
  - name: tutorials/singleBody
    copy: tutorials/oFreq/singleBody
    steps: [[oFreq]]
  - name: tutorials/twoBody
    copy: tutorials/oFreq/twoBody
    steps: [[oFreq]]
  - name: tutorials/RM3wamit
    copy: tutorials/oFreq/RM3wamit
    steps:
      - [wamitToOFreq, wamit/rm3, -rho, "1000", -g, "9.81", -bodies, "(float spar)",
         -referencePoint, "((0 0 -0.72) (0 0 -21.29))"]
      - [oFreq]
  - name: tutorials/RM3capytaine
    copy: tutorials/oFreq/RM3capytaine
    steps:
      - [capytaineToOFreq, rm3_hydrodynamics.nc, -bodies, "(float spar)", -referencePoint, "float (0 0 -0.72)",
         -referencePoint, "spar (0 0 -21.29)", -hydroOnly]
      - [oFreq]
  # Every output (derivative3, points, forces, power, statistics with spectra, natural frequencies) and every
  # spectrum type with spreading, on the two-body tutorial at 21 headings.
  - name: everyOutput
    copy: tutorials/oFreq/twoBody
    overlay: everyOutput
    steps: [[oFreq]]
  - name: import/nemoh/singleBody
    steps: [[nemohToOFreq, -case, ., "@/tests/importers/nemoh/data/singleBody"]]
  - name: import/nemoh/twoBodies
    steps: [[nemohToOFreq, -case, ., "@/tests/importers/nemoh/data/twoBodies"]]
  - name: import/aqwa/box1
    steps: [[aqwaToOFreq, -case, ., -body, box, "@/tests/importers/aqwa/data/ANALYSIS.LIS"]]
  - name: import/capytaine/sphere
    steps: [[capytaineToOFreq, -case, ., "@/tests/importers/capytaine/data/sphere.nc"]]
  - name: import/capytaine/barge
    steps: [[capytaineToOFreq, -case, ., "@/tests/importers/capytaine/data/barge.nc"]]
  - name: import/capytaine/twoCylinders
    steps: [[capytaineToOFreq, -case, ., "@/tests/importers/capytaine/data/twoCylinders.nc"]]
  - name: import/capytaine/bargeSurgeHeavePitch
    steps: [[capytaineToOFreq, -case, ., "@/tests/importers/capytaine/data/bargeSurgeHeavePitch.nc",
               -referencePoint, "(0.5 0 0)"]]
  - name: import/capytaine/halfSymmetric
    steps: [[capytaineToOFreq, -case, ., "@/tests/importers/capytaine/symmetry/half.nc", -body, hull,
               -referencePoint, "(0.5 0 -0.1)", -symmetry, xz]]
