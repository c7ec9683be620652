#pragma once
// constant/bodies and constant/forces from the Force Control File: each body's mass properties from its
// diagonal 6x6 block of EXMASS (about its XBODY origin, the referencePoint; in form 1 the .mmx file's matrix,
// put in ForceControl::mass by the caller), and EXDAMP and EXSTIF as reactive user forces listed in the
// body's `forces`.
//
// A mass matrix of rigid-body form [[m I, -m S(r)], [m S(r), I_O]] gives mass, centre of mass and inertia
// (rigidBodyFromMassMatrix). WAMIT takes EXMASS as given, whatever its form; when it is not a rigid body's,
// the body is written with m = M11, the centre of mass (XCG, YCG, ZCG) and the inertia of the rotational
// block, and the difference to EXMASS becomes the reactive force <body>MassResidual (order 2), so that oFreq
// solves with WAMIT's matrix exactly (a warning says so).
//
// Blocks coupling two bodies in EXMASS, EXDAMP or EXSTIF are refused (ImportedCase writes reactive forces
// only, not crossBody forces).
#include <string>
#include <vector>

#include "importers/ImportedCase.hpp"
#include "importers/wamit/BodySplit.hpp"
#include "importers/wamit/ForceControlFile.hpp"

namespace ofreq::import::wamit {

struct MassProperties {
    std::vector<import::ImportedBody> bodies;
    std::vector<import::ImportedForce> forces;
    std::vector<std::string> notes;  // for the log
    std::vector<std::string> warnings;
};

MassProperties massPropertiesFromForceControl(const import::TextFile& f, const ForceControl& frc,
                                              const BodyLayout& layout);

// The rigid-body mass matrix about the referencePoint, r = centreOfMass - referencePoint:
// [[m I, -m S(r)], [m S(r), I_G - m S(r) S(r)]].
Matrix6 rigidBodyMassMatrix(double mass, const Vector3& r, const Matrix3& inertiaAboutCentre);

}  // namespace ofreq::import::wamit
