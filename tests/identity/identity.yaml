# The byte-identity check of issue 8 ("One house"): every tutorial's import and solve, every reference case, every
# importer on the test data and one case with every output and every spectrum, each run from a fresh copy of its
# git-tracked inputs, and every file it writes (logs aside) compared byte for byte with manifest.json, made on the
# main of before the refactor (tag issue8-base). It proves that a reshaping changes no output byte; the values
# themselves are proved right by the tests that check them (the regression cases, the tutorials' checks, the
# importers' validations). Usage: check_identity.py --bin BUILD [--work DIR] [--write] [--only NAME].
#
# A run: `copy` a folder (git-tracked files, without frequency folders, postProcessing/, reference/ and logs)
# into the case, then its `inputs` (below), then an optional `overlay` folder of this directory, then `steps`,
# each an application of BUILD and its arguments, run in the case. Nothing in an output may depend on where the
# project or the case lies (CI runs in another folder): a step names its inputs relative to the case.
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
  # The importers' inputs are copied into the case (`inputs`: name in the case -> path from the project's top) and
  # named relatively, as a tutorial does: the importers write the path they were given into their outputs.
  - name: import/nemoh/singleBody
    inputs: {nemoh: tests/importers/nemoh/data/singleBody}
    steps: [[nemohToOFreq, -case, ., nemoh]]
  - name: import/nemoh/twoBodies
    inputs: {nemoh: tests/importers/nemoh/data/twoBodies}
    steps: [[nemohToOFreq, -case, ., nemoh]]
  - name: import/aqwa/box1
    inputs: {ANALYSIS.LIS: tests/importers/aqwa/data/ANALYSIS.LIS}
    steps: [[aqwaToOFreq, -case, ., -body, box, ANALYSIS.LIS]]
  - name: import/capytaine/sphere
    inputs: {sphere.nc: tests/importers/capytaine/data/sphere.nc}
    steps: [[capytaineToOFreq, -case, ., sphere.nc]]
  - name: import/capytaine/barge
    inputs: {barge.nc: tests/importers/capytaine/data/barge.nc}
    steps: [[capytaineToOFreq, -case, ., barge.nc]]
  - name: import/capytaine/twoCylinders
    inputs: {twoCylinders.nc: tests/importers/capytaine/data/twoCylinders.nc}
    steps: [[capytaineToOFreq, -case, ., twoCylinders.nc]]
  - name: import/capytaine/bargeSurgeHeavePitch
    inputs: {bargeSurgeHeavePitch.nc: tests/importers/capytaine/data/bargeSurgeHeavePitch.nc}
    steps: [[capytaineToOFreq, -case, ., bargeSurgeHeavePitch.nc, -referencePoint, "(0.5 0 0)"]]
  - name: import/capytaine/halfSymmetric
    inputs: {half.nc: tests/importers/capytaine/symmetry/half.nc}
    steps: [[capytaineToOFreq, -case, ., half.nc, -body, hull, -referencePoint, "(0.5 0 -0.1)", -symmetry, xz]]
