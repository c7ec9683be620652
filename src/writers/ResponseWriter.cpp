#include "writers/ResponseWriter.hpp"

#include <cmath>

#include "core/FoamHeader.hpp"
#include "core/ListText.hpp"
#include "core/NumberFormat.hpp"

namespace ofreq {

namespace {

void appendComplex(std::string& s, Complex z, int p) {
    s += '(';
    appendNumber(s, z.real(), p);
    s += ' ';
    appendNumber(s, z.imag(), p);
    s += ')';
}

}  // namespace

std::string responseFile(const CaseModel& model, const RunResults& results, std::size_t frequency, Quantity q,
                         const std::string& timeName) {
    const int p = model.control.writePrecision;
    const double omega = model.control.frequencies[frequency];
    const Complex factor = q.factor(omega);
    const MatrixXc& x = results.motion[frequency];
    std::string s;
    s.reserve(512 + static_cast<std::size_t>(x.size()) * (2 * p + 12));
    appendFoamFileHeader(s, "bodyResponse", timeName, q.name());
    s += "// oFreq ";
    s += q.name();
    s += " = ";
    s += q.meaning();
    s += ": complex amplitudes per unit wave amplitude, time dependence exp(+i omega t):\n"
         "// x(t) = Re{X exp(i omega t)}; ";
    s += q.units();
    s += ".\n// value: one row per direction (degrees, wave travel direction from +x towards +y), one (re im) "
         "per DOF.\n";
    appendFrequencyAndDirections(s, model, omega);
    for (std::size_t b = 0; b < model.bodies.size(); ++b) {
        const Body& body = model.bodies[b];
        const Eigen::Index o = results.layout.offset[b];
        s += '\n';
        s += body.name;
        s += "\n{\n    dofs    (";
        for (std::size_t i = 0; i < body.dofs.size(); ++i) {
            if (i) s += ' ';
            s += dofName(body.dofs[i]);
        }
        s += ");\n    value\n";
        appendValueRows(s, factor * x.middleRows(o, static_cast<Eigen::Index>(body.dofs.size())), p, "    ");
        s += ";\n}\n";
    }
    return s;
}

void appendFrequencyAndDirections(std::string& s, const CaseModel& model, double omega) {
    s += "\nfrequency   ";
    appendNumber(s, omega, 17);
    s += ";\ndirections  (";
    for (std::size_t j = 0; j < model.control.directions.size(); ++j) {
        if (j) s += ' ';
        appendNumber(s, model.control.directions[j], 17);
    }
    s += ");\n";
}

void appendTableRow(std::string& s, double omega, double direction, std::string_view label, Complex z, int p) {
    static const double toDeg = 180.0 / std::acos(-1.0);
    appendNumber(s, omega, 17);
    s += ' ';
    appendNumber(s, direction, 17);
    s += ' ';
    s += label;
    s += ' ';
    appendNumber(s, std::abs(z), p);
    s += ' ';
    // + 0.0 turns a -0 imaginary part into +0, so that the phase lies in (-180, 180]; a phase that rounds to
    // -180 at this precision is written as 180, to stay in that range.
    const std::size_t at = s.size();
    appendNumber(s, std::arg(Complex(z.real() + 0.0, z.imag() + 0.0)) * toDeg, p);
    if (s.compare(at, std::string::npos, "-180") == 0) s.replace(at, 4, "180");
    s += ' ';
    appendNumber(s, z.real(), p);
    s += ' ';
    appendNumber(s, z.imag(), p);
    s += '\n';
}

void appendValueRows(std::string& s, const Eigen::Ref<const MatrixXc>& values, int p, const char* indent) {
    // Each column of `values` is written as one row.
    s += indent;
    appendListOfLists(s, values.cols(), values.rows(), indent,
                      [&](std::string& t, Eigen::Index j, Eigen::Index i) { appendComplex(t, values(i, j), p); });
}

std::string responseTable(const CaseModel& model, const RunResults& results, std::size_t b, Quantity q) {
    const int p = model.control.writePrecision;
    const Body& body = model.bodies[b];
    const Eigen::Index o = results.layout.offset[b];
    std::string s;
    s += "# oFreq ";
    s += q.name();
    s += " of body " + body.name + " = ";
    s += q.meaning();
    s += ", per unit wave amplitude; time dependence exp(+i omega t): x(t) = Re{X exp(i omega t)}\n# ";
    s += q.units();
    s += "; phase in degrees, arg(X); direction: wave travel direction from +x towards +y\n";
    // Column units without spaces, so that the names stay whitespace-separated words: [translations|rotations].
    const std::string u = "[" + q.translationUnit() + "|" + q.rotationUnit() + "]";
    s += "# omega[rad/s] direction[deg] dof amplitude" + u + " phase[deg] real" + u + " imag" + u + "\n";
    for (std::size_t f = 0; f < model.control.frequencies.size(); ++f) {
        const double omega = model.control.frequencies[f];
        const Complex factor = q.factor(omega);
        for (std::size_t j = 0; j < model.control.directions.size(); ++j) {
            for (std::size_t i = 0; i < body.dofs.size(); ++i) {
                const Complex z =
                    factor * results.motion[f](o + static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j));
                appendTableRow(s, omega, model.control.directions[j], dofName(body.dofs[i]), z, p);
            }
        }
    }
    return s;
}

}  // namespace ofreq
