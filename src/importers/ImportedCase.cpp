#include "importers/ImportedCase.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <iostream>
#include <stdexcept>
#include <utility>

#include "core/CrossProduct.hpp"
#include "core/Errors.hpp"
#include "core/FoamHeader.hpp"
#include "core/ListText.hpp"
#include "core/NumberFormat.hpp"
#include "core/Text.hpp"
#include "hydro/HydroDatabaseWriter.hpp"

namespace ofreq::import {
namespace fs = std::filesystem;

ImportedBody rigidBodyFromMassMatrix(const Matrix6& m, const Vector3& referencePoint, const std::string& what) {
    ImportedBody b;
    b.referencePoint = referencePoint;
    const double mass = m(0, 0);
    const double tol = 1e-6 * m.cwiseAbs().maxCoeff();
    if (!(mass > 0))
        throw std::runtime_error(what + ": the mass matrix has M11 = " + formatNumber(mass, 10) +
                                 ", expected a positive mass");
    // Translational block m I.
    if ((m.topLeftCorner<3, 3>() - mass * Matrix3::Identity()).cwiseAbs().maxCoeff() > tol)
        throw std::runtime_error(what + ": the translational block of the mass matrix is not m I");
    // Coupling block -m S(r): S(r) = -(top right) / m.
    const Matrix3 s = -m.topRightCorner<3, 3>() / mass;
    const Vector3 r(s(2, 1), s(0, 2), s(1, 0));
    if ((crossProductMatrix(r) - s).cwiseAbs().maxCoeff() * mass > tol ||
        (m.bottomLeftCorner<3, 3>() - m.topRightCorner<3, 3>().transpose()).cwiseAbs().maxCoeff() > tol)
        throw std::runtime_error(what + ": the coupling blocks of the mass matrix are not of the form -m S(r), m S(r)");
    b.mass = mass;
    b.centreOfMass = referencePoint + r;
    b.inertia = m.bottomRightCorner<3, 3>() + mass * crossProductMatrix(r) * crossProductMatrix(r);
    b.inertia = 0.5 * (b.inertia + b.inertia.transpose()).eval();
    return b;
}

namespace {

std::string foamHeader(const char* cls, const char* location, const std::string& object) {
    return foamFileHeader(cls, location, object);
}

constexpr const char* inertiaNames[6] = {"Ixx", "Ixy", "Ixz", "Iyy", "Iyz", "Izz"};
constexpr int inertiaRow[6] = {0, 0, 0, 1, 1, 2}, inertiaCol[6] = {0, 1, 2, 1, 2, 2};

// Which of (Ixx Ixy Ixz Iyy Iyz Izz) a body with `dofs` (empty: all six) uses: I_kl for kept rotations k and l.
std::array<bool, 6> usedComponents(const std::vector<Dof>& dofs) {
    bool kept[3] = {dofs.empty(), dofs.empty(), dofs.empty()};
    for (Dof d : dofs)
        if (isRotation(d)) kept[dofIndex(d) - 3] = true;
    std::array<bool, 6> used{};
    for (int c = 0; c < 6; ++c) used[static_cast<std::size_t>(c)] = kept[inertiaRow[c]] && kept[inertiaCol[c]];
    return used;
}

// The inertia as the list (Ixx Ixy Ixz Iyy Iyz Izz); for a body with a DOF subset, the components its rotations
// use as { Iyy ...; } (docs/case-format.md), none when it only translates: what a dataset of those DOFs
// determines, nothing it does not.
void inertiaText(std::string& s, const ImportedBody& b) {
    const std::array<bool, 6> used = usedComponents(b.dofs);
    const bool all = std::all_of(used.begin(), used.end(), [](bool u) { return u; });
    if (std::none_of(used.begin(), used.end(), [](bool u) { return u; })) return;
    s += all ? "    inertia         (" : "    inertia         {";
    for (int c = 0, n = 0; c < 6; ++c) {
        if (!used[static_cast<std::size_t>(c)]) continue;
        if (n++ || !all) s += ' ';
        if (!all) s += std::string(inertiaNames[c]) + ' ';
        appendExact(s, b.inertia(inertiaRow[c], inertiaCol[c]));
        if (!all) s += ';';
    }
    s += all ? ");\n" : " }\n";
}

}  // namespace

std::string usedInertiaComponents(const std::vector<Dof>& dofs) {
    const std::array<bool, 6> used = usedComponents(dofs);
    std::string s;
    for (int c = 0; c < 6; ++c)
        if (used[static_cast<std::size_t>(c)]) s += (s.empty() ? "" : " ") + std::string(inertiaNames[c]);
    return s;
}

// constant/bodies and constant/forces: the header, the line that says where they came from, then one
// sub-dictionary per body or force, opened with its name and its comment.
std::string constantDictionaryStart(const char* object, const std::string& header) {
    return foamHeader("dictionary", "constant", object) + "// " + header + "\n";
}
void openEntry(std::string& s, const std::string& name, const std::string& comment) {
    s += "\n" + name + "\n{\n";
    if (!comment.empty()) s += "    // " + comment + "\n";
}

std::string bodiesText(const std::vector<ImportedBody>& bodies, const std::string& header) {
    std::string s = constantDictionaryStart("bodies", header);
    for (const ImportedBody& b : bodies) {
        openEntry(s, b.name, b.comment);
        s += "    mass            ";
        appendExact(s, b.mass);
        s += ";\n";
        inertiaText(s, b);
        s += "    centreOfMass    " + vectorText(b.centreOfMass) + ";\n    referencePoint  " +
             vectorText(b.referencePoint) + ";\n";
        if (!b.dofs.empty()) s += "    dofs            " + dofListText(b.dofs) + ";\n";
        if (!b.hydroBody.empty()) s += "    hydroBody       " + b.hydroBody + ";\n";
        if (!b.forces.empty()) {
            s += "    forces          (";
            for (std::size_t k = 0; k < b.forces.size(); ++k) s += (k ? " " : "") + b.forces[k];
            s += ");\n";
        }
        s += "}\n";
    }
    return s;
}

std::string forcesText(const std::vector<ImportedForce>& forces, const std::string& header) {
    std::string s = constantDictionaryStart("forces", header);
    for (const ImportedForce& f : forces) {
        openEntry(s, f.name, f.comment);
        s += "    type    reactive;\n";
        for (const auto& [order, m] : f.orders) {
            s += "    order" + std::to_string(order) + "  ";
            appendMatrix(s, m, "    ");
            s += ";\n";
        }
        s += "}\n";
    }
    return s;
}

std::string starterControlDictText(const std::string& header) {
    std::string s = foamHeader("dictionary", "system", "controlDict");
    s += "// " + header +
         "\n"
         "// A starter written by the importer because the case had none (an importer never overwrites it).\n"
         "// `database` takes the frequencies and directions of constant/hydroData (docs/case-format.md).\n\n"
         "application     oFreq;\n"
         "frequencies     database;\n"
         "directions      database;\n"
         "outputs         (motion);\n";
    return s;
}

namespace {
const char* const controlDictFile = "system/controlDict";
}

std::string controlDictLogLine(const std::vector<std::string>& written) {
    for (const std::string& f : written)
        if (f == controlDictFile)
            return "wrote a starter system/controlDict: frequencies database; directions database; outputs (motion);";
    return "kept the existing system/controlDict (an importer never overwrites it)";
}

void OptionsGivenOnce::seen(const std::string& option, const std::string& value, const std::string& spelling) {
    const std::string given =
        spelling.empty() ? quoteInput(value) : spelling + (value.empty() ? "" : " ") + quoteInput(value);
    const auto [it, inserted] = first_.emplace(option, given);
    if (inserted) return;
    throw InputError({"", 0, 0, option}, "found it twice" +
                                             (given.empty() ? std::string() : " (" + it->second + ", " + given + ")") +
                                             ", expected it once");
}

HydroSymmetry parseSymmetryOption(const std::string& value) {
    if (const std::optional<HydroSymmetry> s = parseSymmetry(value)) return *s;
    throw InputError({"", 0, 0, "-symmetry"}, "found '" + quoteInput(value) + "', expected " + symmetryValues +
                                                  " (the mirror plane of the hull)");
}

std::vector<std::string> declareSymmetry(ImportedCase& c, HydroSymmetry symmetry) {
    std::vector<std::string> log;
    if (symmetry == HydroSymmetry::none) return log;
    for (HydroDatabase& db : c.databases) {
        if (!onMirrorPlane(db.referencePoint))
            throw InputError({"", 0, 0, "-symmetry"},
                             "symmetry xz mirrors in the global plane y = 0; the reference point of " + db.name +
                                 " has y = " + formatNumber(db.referencePoint.y(), 10) +
                                 ", expected y = 0 (leave out -symmetry)");
        db.symmetry = symmetry;
    }
    for (const HydroDatabase& db : c.databases) {
        std::vector<const HydroDatabase*> others;
        for (const HydroCrossBlock& b : db.crossBody) {
            others.push_back(nullptr);
            for (const HydroDatabase& o : c.databases)
                if (o.name == b.otherName && !b.addedMass.empty() &&
                    o.dofs.size() == static_cast<std::size_t>(b.addedMass.front().cols()))
                    others.back() = &o;
        }
        log.push_back("symmetry " + std::string(symmetryName(symmetry)) +
                      " (-symmetry): written into constant/hydroData/" + db.name +
                      "; oFreq serves the headings past its directions by mirroring in y = 0");
        if (const std::optional<std::string> w = symmetryWarning(db, others)) log.push_back("warning: " + *w);
    }
    return log;
}

void noteLines(Log& log, const std::vector<std::string>& lines) {
    for (const std::string& line : lines) {
        if (line.rfind("warning: ", 0) == 0)
            log.warning(line.substr(9));
        else
            log.note(line);
    }
}

namespace {

// Throws when m has a non-finite entry; entry names the matrix ("frequency 3" or ""), the message its (row col).
template <class M>
void requireFinite(const M& m, const std::string& file, const std::string& keyword, const std::string& entry) {
    for (Eigen::Index i = 0; i < m.rows(); ++i)
        for (Eigen::Index j = 0; j < m.cols(); ++j)
            if (!std::isfinite(std::abs(m(i, j))))
                throw InputError({file, 0, 0, keyword},
                                 "the import converted entry (" + std::to_string(i + 1) + " " + std::to_string(j + 1) +
                                     ")" + (entry.empty() ? "" : " of " + entry) +
                                     " to a non-finite number, expected " +
                                     "a finite one (nothing was written: check the BEM files and -rho, -g, -ulen)");
}

void requireFinite(const std::vector<double>& v, const std::string& file, const std::string& keyword) {
    requireFinite(Eigen::Map<const VectorX>(v.data(), static_cast<Eigen::Index>(v.size())), file, keyword, "");
}

template <class M>
void requireFinite(const std::vector<M>& ms, const std::string& file, const std::string& keyword, const char* each) {
    for (std::size_t k = 0; k < ms.size(); ++k)
        requireFinite(ms[k], file, keyword, std::string(each) + " " + std::to_string(k + 1));
}

}  // namespace

void checkFiniteImport(const ImportedCase& c) {
    for (const HydroDatabase& db : c.databases) {
        const std::string file = "constant/hydroData/" + db.name;
        requireFinite(db.frequencies, file, "frequencies");
        requireFinite(db.directions, file, "directions");
        requireFinite(db.referencePoint, file, "referencePoint", "");
        requireFinite(db.hydrostaticStiffness, file, "hydrostaticStiffness", "");
        requireFinite(db.addedMass, file, "addedMass", "frequency");
        requireFinite(db.damping, file, "damping", "frequency");
        requireFinite(db.addedMassZero, file, "addedMassZero", "");
        requireFinite(db.addedMassInfinite, file, "addedMassInfinite", "");
        requireFinite(db.excitation, file, "excitation", "direction");
        for (const HydroCrossBlock& x : db.crossBody) {
            const std::string at = "crossBody/" + x.otherName + "/";
            requireFinite(x.addedMass, file, at + "addedMass", "frequency");
            requireFinite(x.damping, file, at + "damping", "frequency");
            requireFinite(x.stiffness, file, at + "stiffness", "");
            requireFinite(x.addedMassZero, file, at + "addedMassZero", "");
            requireFinite(x.addedMassInfinite, file, at + "addedMassInfinite", "");
        }
    }
    for (const ImportedBody& b : c.bodies) {
        requireFinite(Eigen::Matrix<double, 1, 1>::Constant(b.mass), "constant/bodies", b.name + "/mass", "");
        requireFinite(b.inertia, "constant/bodies", b.name + "/inertia", "");
        requireFinite(b.centreOfMass, "constant/bodies", b.name + "/centreOfMass", "");
        requireFinite(b.referencePoint, "constant/bodies", b.name + "/referencePoint", "");
    }
    for (const ImportedForce& f : c.forces)
        for (const auto& [order, m] : f.orders)
            requireFinite(m, "constant/forces", f.name + "/order" + std::to_string(order), "");
}

std::vector<std::string> writeImportedCase(const fs::path& caseDir, const ImportedCase& c, const std::string& header,
                                           const WriteLog& log) {
    checkFiniteImport(c);
    std::vector<OutputTarget> files;  // one file each, made when the transaction writes it
    for (const HydroDatabase& db : c.databases)
        files.push_back({"constant/hydroData/" + db.name, {{"", [&db] { return hydroDataText(db); }}}});
    if (!c.bodies.empty())
        files.push_back({"constant/bodies", {{"", [&c, &header] { return bodiesText(c.bodies, header); }}}});
    if (!c.forces.empty())
        files.push_back({"constant/forces", {{"", [&c, &header] { return forcesText(c.forces, header); }}}});
    // Any entry at that name, a dangling symlink too, is the user's: symlink_status does not follow it.
    std::error_code controlEc;
    if (fs::symlink_status(caseDir / controlDictFile, controlEc).type() == fs::file_type::not_found)
        files.push_back({controlDictFile, {{"", [&header] { return starterControlDictText(header); }}}});
    const WriteLog say = log ? log : WriteLog([](const std::string& s) { std::cout << s << '\n'; });
    try {
        std::vector<std::string> paths;
        for (const OutputTarget& f : files) paths.push_back(f.path);
        checkInsideCase(caseDir, paths);
        CaseTransaction transaction(caseDir, say);
        transaction.commit(files, {});
    } catch (const std::exception& e) {
        throw std::runtime_error(std::string("writing the imported case failed: ") + e.what());
    }
    std::vector<std::string> written;
    for (const OutputTarget& f : files) written.push_back(f.path);
    return written;
}

}  // namespace ofreq::import
