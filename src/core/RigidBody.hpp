#pragma once
// What a rigid body is in every room: its name, mass properties and degrees of freedom. The case model's Body and
// an importer's ImportedBody each add what their room needs.
#include <string>
#include <vector>

#include "core/Dofs.hpp"
#include "core/Types.hpp"

namespace ofreq {

struct RigidBody {
    std::string name;
    double mass = 0;                           // kg
    Matrix3 inertia = Matrix3::Zero();         // about the centre of mass, kg m^2
    Vector3 centreOfMass = Vector3::Zero();    // m, global axes
    Vector3 referencePoint = Vector3::Zero();  // the point whose motions are solved for, m
    std::vector<Dof> dofs;                     // the body's equations (see the derived type for an empty list)
};

}  // namespace ofreq
