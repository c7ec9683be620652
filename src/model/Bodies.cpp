#include "model/Bodies.hpp"

#include <Eigen/Eigenvalues>
#include <array>

#include "dictionary/DofList.hpp"
#include "dictionary/ValueReader.hpp"

namespace ofreq {

namespace {

// The components of the inertia tensor in the order of the list form (Ixx Ixy Ixz Iyy Iyz Izz): names and
// their (row, column) in the tensor, rows and columns 0, 1, 2 for the rotations about x (roll), y (pitch) and
// z (yaw).
constexpr std::array<const char*, 6> inertiaNames{"Ixx", "Ixy", "Ixz", "Iyy", "Iyz", "Izz"};
constexpr std::array<std::array<int, 2>, 6> inertiaAt{{{0, 0}, {0, 1}, {0, 2}, {1, 1}, {1, 2}, {2, 2}}};

// The inertia about the centre of mass, as the list (Ixx Ixy Ixz Iyy Iyz Izz) or as the components
// { Iyy 7; ... }, where a component that no DOF of the body uses may be left out (and is zero): I_kl enters the
// momentum matrix only in the rows and columns of the rotations k and l, so a body that keeps only surge, heave
// and pitch needs only Iyy. The tensor of the rotations the body keeps must be positive semi-definite.
Matrix3 readInertia(const dict::Entry& ie, const std::vector<Dof>& dofs, const std::string& name,
                    std::vector<std::string>& notes) {
    bool kept[3] = {false, false, false};  // roll, pitch, yaw
    for (Dof dof : dofs)
        if (isRotation(dof)) kept[dofIndex(dof) - 3] = true;
    double v[6] = {0, 0, 0, 0, 0, 0};
    if (ie.isDict()) {
        const dict::Dictionary& id = ie.dict();
        id.allowOnly({"Ixx", "Ixy", "Ixz", "Iyy", "Iyz", "Izz"});
        std::string omitted;
        for (std::size_t c = 0; c < 6; ++c) {
            const auto [k, l] = inertiaAt[c];
            const bool needed = kept[k] && kept[l];
            if (const dict::Entry* e = id.find(inertiaNames[c])) {
                v[c] = dict::readNumber(*e);
            } else if (needed) {
                const std::string uses = k == l ? "the DOF " + std::string(dofName(static_cast<Dof>(k + 3)))
                                                : "the DOFs " + std::string(dofName(static_cast<Dof>(k + 3))) +
                                                      " and " + std::string(dofName(static_cast<Dof>(l + 3)));
                throw InputError(ie.location(), std::string("found no ") + inertiaNames[c] +
                                                    " in inertia, expected it: " + uses + " of body " + name +
                                                    " use it");
            } else {
                omitted += std::string(omitted.empty() ? "" : " ") + inertiaNames[c];
            }
        }
        if (!omitted.empty())
            notes.push_back("bodies/" + name + ": inertia omits " + omitted +
                            ", which no DOF of the body uses (taken as zero)");
    } else {
        dict::ValueReader r(ie);
        dict::readNumbersInto(r, v, 6, "the inertia (Ixx Ixy Ixz Iyy Iyz Izz) in kg m^2");
        r.finish();
    }
    Matrix3 inertia;
    inertia << v[0], v[1], v[2], v[1], v[3], v[4], v[2], v[4], v[5];
    // The check covers the rotations the body keeps (all three for the list form, whose every component is
    // given), since only they enter its equations.
    Matrix3 used = inertia;
    if (ie.isDict())
        for (int k = 0; k < 3; ++k)
            if (!kept[k]) {
                used.row(k).setZero();
                used.col(k).setZero();
            }
    const Eigen::SelfAdjointEigenSolver<Matrix3> es(used, Eigen::EigenvaluesOnly);
    const double scale = used.cwiseAbs().maxCoeff();
    if (es.eigenvalues().minCoeff() < -1e-12 * scale || used(0, 0) < 0 || used(1, 1) < 0 || used(2, 2) < 0)
        throw InputError(ie.location(),
                         "found an inertia tensor with principal moments (" + std::to_string(es.eigenvalues()(0)) +
                             " " + std::to_string(es.eigenvalues()(1)) + " " + std::to_string(es.eigenvalues()(2)) +
                             "), expected a positive semi-definite tensor");
    return inertia;
}

}  // namespace

Body readBodyProperties(const dict::Dictionary& d, const std::string& name, std::vector<std::string>& notes) {
    d.allowOnly(
        {"mass", "inertia", "centreOfMass", "referencePoint", "dofs", "hydroBody", "forces", "crossBodyForces"});
    Body b;
    b.name = name;
    b.mass = dict::readPositive(d.lookup("mass"), "mass in kg");
    b.where = d.location();
    b.massAt = d.lookup("mass").location();

    if (const dict::Entry* de = d.find("dofs")) {
        b.dofs = readDofList(*de);
    } else {
        b.dofs = {Dof::surge, Dof::sway, Dof::heave, Dof::roll, Dof::pitch, Dof::yaw};
        notes.push_back("bodies/" + name + ": dofs not given, using all six");
    }

    if (const dict::Entry* ie = d.find("inertia")) {
        b.inertia = readInertia(*ie, b.dofs, name, notes);
    } else {
        bool rotates = false;
        for (Dof dof : b.dofs) rotates = rotates || isRotation(dof);
        if (rotates) d.lookup("inertia");  // required: the message names the keyword and the dictionary
        notes.push_back("bodies/" + name + ": inertia not given, using zero (the body has no rotational DOF)");
    }

    b.centreOfMass = dict::readVector3(d.lookup("centreOfMass"));
    b.centreOfMassAt = b.referencePointAt = d.lookup("centreOfMass").location();
    if (const dict::Entry* re = d.find("referencePoint")) {
        b.referencePoint = dict::readVector3(*re);
        b.referencePointAt = re->location();
    } else {
        b.referencePoint = b.centreOfMass;
        notes.push_back("bodies/" + name + ": referencePoint not given, using the centreOfMass");
    }
    return b;
}

}  // namespace ofreq
