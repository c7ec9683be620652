#pragma once
// What a BEM importer produces: hydrodynamic databases in oFreq's native format and, where the BEM files
// carry them, the bodies' mass properties and external (user) forces.
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "core/CaseTransaction.hpp"
#include "core/Log.hpp"
#include "core/RigidBody.hpp"
#include "core/Types.hpp"
#include "hydro/HydroDatabase.hpp"

namespace ofreq::import {

// dofs empty: all six; a subset writes only the inertia it uses.
struct ImportedBody : RigidBody {
    std::string hydroBody;            // empty: none
    std::vector<std::string> forces;  // reactive forces of ImportedCase::forces
    std::string comment;              // where the numbers came from
};

// A user reactive force with full matrices in the owning body's DOF order.
struct ImportedForce {
    std::string name;
    std::map<int, MatrixX> orders;
    std::string comment;
};

struct ImportedCase {
    std::vector<HydroDatabase> databases;  // written to constant/hydroData/<name>
    std::vector<ImportedBody> bodies;      // written to constant/bodies when not empty
    std::vector<ImportedForce> forces;     // written to constant/forces when not empty
    std::string header;                    // the comment line of what it writes: "Imported by ... from ..."
};

// A 6x6 rigid-body mass matrix about `referencePoint` (DOF order surge..yaw) split into mass, centre of mass and
// inertia about the centre of mass: the inverse of [[m I, -m S(r)], [m S(r), I_G - m S(r) S(r)]]. Throws
// std::runtime_error (with `what`) when the matrix does not have that form to 1e-6 of its size.
ImportedBody rigidBodyFromMassMatrix(const Matrix6& m, const Vector3& referencePoint, const std::string& what);

// constant/bodies: the inertia of a body with a DOF subset as the components its rotations use ({ Iyy ...; },
// docs/case-format.md), none for a body that only translates.
std::string bodiesText(const std::vector<ImportedBody>& bodies, const std::string& header);
// The names of the inertia components a body with `dofs` (empty: all six) uses, "Iyy" for (surge heave pitch),
// as bodiesText writes them; empty when it has no rotation.
std::string usedInertiaComponents(const std::vector<Dof>& dofs);
std::string forcesText(const std::vector<ImportedForce>& forces, const std::string& header);

// The starter system/controlDict an import writes into a case that has none: the run on the database's own
// frequencies and directions (`frequencies database;`, docs/case-format.md), motions only.
std::string starterControlDictText(const std::string& header);
// The log line for the controlDict of an import, given writeImportedCase's list: written, or kept as it was.
std::string controlDictLogLine(const std::vector<std::string>& written);

// Every importer's options are given once (a repeat was silently last-wins): `seen(option, value, spelling)`
// records one use of `option` (its canonical name; `spelling` what was typed, given for an option with two
// spellings such as -referencePoint and the old -referencePoints) and throws InputError at the option on a second use
// of any of its spellings, naming both:
// "-g: found it twice (9.7, 9.9), expected it once".
class OptionsGivenOnce {
public:
    void seen(const std::string& option, const std::string& value, const std::string& spelling = "");

private:
    std::map<std::string, std::string> first_;  // canonical option -> how it was first given, for the message
};

// `-symmetry VALUE`, the option of every importer (docs/hydro-data.md): `xz` or `none`, else an InputError naming
// the option, what was found and the allowed values.
HydroSymmetry parseSymmetryOption(const std::string& value);
// Declares `symmetry` in every database of the import (only on request, never guessed): each reference point must
// lie on the mirror plane y = 0 (an InputError naming the option and the body otherwise). Returns the log lines:
// what was declared, and the warning of symmetryWarning when the data contradict it.
std::vector<std::string> declareSymmetry(ImportedCase& c, HydroSymmetry symmetry);

// Lines of an importer's log as Log entries: a line "warning: ..." a warning, any other a note.
void noteLines(Log& log, const std::vector<std::string>& lines);

// The last guard before an import writes: every number of every database, body and force must be finite (an
// importer checks its conversions where it knows the source file and line; this catches any it missed). Throws
// InputError naming the file to be written, the keyword and the entry, e.g. constant/hydroData/body1/addedMass.
void checkFiniteImport(const ImportedCase& c);

// Writes everything into the existing case folder as one transaction (core/CaseTransaction.hpp: all or nothing,
// under the case's lock, completing or removing what a dead writer left, which `log` reports; by default on
// standard output), as oFreq writes its outputs. A missing case folder is importerMain's to create.
// Returns the files written, relative to the case. system/controlDict is written (the starter) only when the case
// has none: an importer never overwrites a controlDict. Calls checkFiniteImport first: nothing is written on inf.
std::vector<std::string> writeImportedCase(const std::filesystem::path& caseDir, const ImportedCase& c,
                                           const std::string& header, const WriteLog& log = {});

}  // namespace ofreq::import
