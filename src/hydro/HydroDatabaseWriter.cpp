#include "hydro/HydroDatabaseWriter.hpp"

#include <utility>

#include "core/FoamHeader.hpp"
#include "core/ListText.hpp"
#include "core/NumberFormat.hpp"
#include "hydro/Symmetry.hpp"

namespace ofreq {

void appendExact(std::string& s, double x) {
    appendNumber(s, x, 17);
}

void appendMatrix(std::string& s, const MatrixX& m, const char* indent) {
    appendListOfLists(s, m.rows(), m.cols(), indent,
                      [&](std::string& t, Eigen::Index i, Eigen::Index j) { appendExact(t, m(i, j)); });
}

namespace {

void series(std::string& s, const char* keyword, const std::vector<MatrixX>& ms, const char* indent) {
    s += indent;
    s += keyword;
    s += "\n";
    s += indent;
    s += "(\n";
    std::string inner = std::string(indent) + "    ";
    for (const MatrixX& m : ms) {
        s += inner;
        appendMatrix(s, m, inner.c_str());
        s += "\n";
    }
    s += indent;
    s += ");\n";
}

// addedMassZero and addedMassInfinite, each when present.
void limits(std::string& s, const MatrixX& zero, const MatrixX& infinite, const char* indent) {
    for (const auto& [key, m] : {std::pair{"addedMassZero ", &zero}, std::pair{"addedMassInfinite ", &infinite}}) {
        if (m->size() == 0) continue;
        s += indent;
        s += key;
        appendMatrix(s, *m, indent);
        s += ";\n";
    }
}

}  // namespace

std::string dofListText(const std::vector<Dof>& dofs) {
    std::string s = "(";
    for (std::size_t i = 0; i < dofs.size(); ++i) s += (i ? " " : "") + std::string(dofName(dofs[i]));
    return s + ")";
}

std::string vectorText(const Vector3& v) {
    std::string s = "(";
    appendExact(s, v.x());
    s += ' ';
    appendExact(s, v.y());
    s += ' ';
    appendExact(s, v.z());
    return s + ")";
}

std::string hydroDataText(const HydroDatabase& db) {
    std::string s = foamFileHeader("hydroData", "constant/hydroData", db.name);
    s += "// Written by an oFreq importer; layout in docs/hydro-data.md. SI units, exp(+i omega t).\n\n";
    s += "metadata\n{\n";
    for (const std::string& line : db.metadata) s += "    " + line + ";\n";
    s += "}\n\ndofs            " + dofListText(db.dofs) + ";\nreferencePoint  " + vectorText(db.referencePoint) +
         ";\nfrequencies     (";
    for (std::size_t k = 0; k < db.frequencies.size(); ++k) {
        if (k) s += ' ';
        appendExact(s, db.frequencies[k]);
    }
    s += ");\ndirections      (";
    for (std::size_t k = 0; k < db.directions.size(); ++k) {
        if (k) s += ' ';
        appendExact(s, db.directions[k]);
    }
    s += ");\n";
    if (db.symmetry != HydroSymmetry::none)
        s += "symmetry        " + std::string(symmetryName(db.symmetry)) + ";  // requested with -symmetry\n";
    s += "\nhydrostaticStiffness ";
    appendMatrix(s, db.hydrostaticStiffness, "");
    s += ";\n\n";
    series(s, "addedMass", db.addedMass, "");
    limits(s, db.addedMassZero, db.addedMassInfinite, "");
    s += "\n";
    series(s, "damping", db.damping, "");
    s += "\nexcitation\n(\n";
    for (const MatrixXc& e : db.excitation) {
        s += "    (\n";
        for (Eigen::Index k = 0; k < e.cols(); ++k) {
            s += "        (";
            for (Eigen::Index i = 0; i < e.rows(); ++i) {
                if (i) s += ' ';
                s += '(';
                appendExact(s, e(i, k).real());
                s += ' ';
                appendExact(s, e(i, k).imag());
                s += ')';
            }
            s += ")\n";
        }
        s += "    )\n";
    }
    s += ");\n";
    if (!db.crossBody.empty()) {
        s += "\ncrossBody\n{\n";
        for (const HydroCrossBlock& c : db.crossBody) {
            s += "    " + c.otherName + "\n    {\n";
            series(s, "addedMass", c.addedMass, "        ");
            series(s, "damping", c.damping, "        ");
            if (c.stiffness.size() > 0) {
                s += "        stiffness ";
                appendMatrix(s, c.stiffness, "        ");
                s += ";\n";
            }
            limits(s, c.addedMassZero, c.addedMassInfinite, "        ");
            s += "    }\n";
        }
        s += "}\n";
    }
    return s;
}

}  // namespace ofreq
