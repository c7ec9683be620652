#pragma once
// The mirror symmetry a hydrodynamic database may declare (`symmetry xz;`, docs/hydro-data.md): a hull symmetric
// about the global plane y = 0 has, at heading -beta, the excitation of heading beta with sway, roll and yaw
// reversed, so a database for 0..180 degrees serves 180..360 as well.
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/Dofs.hpp"
#include "core/Types.hpp"
#include "hydro/Interpolation.hpp"

namespace ofreq {

struct HydroDatabase;

enum class HydroSymmetry { none, xz };

std::string_view symmetryName(HydroSymmetry s);
// The symmetry of a word (`none`, `xz`), or nothing.
std::optional<HydroSymmetry> parseSymmetry(std::string_view word);
inline constexpr const char* symmetryValues = "none or xz";

// Under the reflection y -> -y: +1 for surge, heave, pitch; -1 for sway, roll, yaw (a translation's y component
// changes sign; rotations are pseudovectors, so those about x and z change sign and the one about y does not).
int xzParity(Dof d);

// Whether a database's reference point lies on the mirror plane y = 0, to the reference-point tolerance
// 1e-9 max(1, |p|) (the excitation's phase is relative to the global origin, its moments are about p).
bool onMirrorPlane(const Vector3& referencePoint);

// The mirror of the heading beta (degrees) in the plane y = 0, -beta + 360 k, for the integer k that puts it in
// [first, last] of `directions` (the 1e-9 tolerance of bracket()), or nothing when no k does.
std::optional<double> mirroredHeading(const std::vector<double>& directions, double beta);

// Where a database finds the excitation of heading beta: between two of its directions (bracket), directly or,
// when mirrored, at mirroredHeading(beta) with X_i(beta) = xzParity(dof_i) X_i(mirroredHeading(beta)).
struct HeadingSource {
    Bracket bracket;
    bool mirrored = false;
};

// beta itself when it lies in the database's range (as without symmetry), else its mirror under `symmetry`,
// else nothing.
std::optional<HeadingSource> headingSource(const std::vector<double>& directions, HydroSymmetry symmetry, double beta);

// What the run may ask of a database's directions, for the message about a heading outside it: "its range
// [0, 180] degrees", and with symmetry xz "or, by its symmetry xz, the mirrored range [180, 360] degrees
// (+ 360 k)"; without symmetry, a hint that `symmetry xz;` exists for hulls symmetric about xz.
std::string headingCoverage(const std::vector<double>& directions, HydroSymmetry symmetry);

// The data's consistency with a declared symmetry xz, as one warning (or nothing): the worst coupling between
// DOFs of opposite parity in hydrostaticStiffness, addedMass, damping, their limits and the crossBody blocks
// beyond 1e-3 sqrt(|M_ii M_jj|), or odd-parity excitation at a database heading that is its own mirror (0, 180)
// beyond 1e-3 of the largest even-parity excitation there. A warning, not an error: BEM meshes are symmetric
// only to their noise. others[c] is the database of crossBody block c, or null when the case leaves it out.
std::optional<std::string> symmetryWarning(const HydroDatabase& db, const std::vector<const HydroDatabase*>& others);

}  // namespace ofreq
