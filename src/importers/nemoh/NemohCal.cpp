#include "importers/nemoh/NemohCal.hpp"

#include <cmath>

#include "core/NumberFormat.hpp"
#include "core/Text.hpp"
#include "importers/ImportText.hpp"

namespace ofreq::import::nemoh {
namespace {

std::string num(double x) {
    return formatNumber(x, 10);
}

// Reads Nemoh.cal line by line like Fortran's READ(u,*): the leading numbers of a line, before any comment.
class Reader {
public:
    explicit Reader(const TextFile& f) : f_(f) {}

    std::size_t line() const { return i_; }

    // The next line; an error at the end of the file.
    std::size_t next(const std::string& expected) {
        if (i_ >= f_.lines())
            f_.fail(f_.lines() ? f_.lines() - 1 : 0, "found the end of the file, expected " + expected);
        return i_++;
    }

    void skip(const std::string& expected) { next(expected); }

    // At least `count` numbers at the start of the next line (text after them, such as "! RHO", is a comment).
    std::vector<double> numbers(std::size_t count, const std::string& expected) {
        const std::size_t i = next(expected);
        const auto fs = fieldsBeforeComment(i);
        std::vector<double> out;
        for (std::size_t k = 0; k < count; ++k) {
            double v = 0;
            if (k >= fs.size())
                f_.fail(i, "found " + std::to_string(k) + " numbers, expected " + std::to_string(count) + " (" +
                               expected + ")");
            if (!parseNumber(fs[k], v) || !std::isfinite(v))
                f_.fail(i, "found '" + quoteInput(fs[k]) + "' in field " + std::to_string(k + 1) +
                               ", expected a finite number (" + expected + ")");
            out.push_back(v);
        }
        return out;
    }

    int integer(int min, const std::string& expected) {
        const double v = numbers(1, expected)[0];
        if (v != std::floor(v) || v < min || v > 1e6)
            f_.fail(i_ - 1,
                    "found " + num(v) + ", expected " + expected + " (an integer >= " + std::to_string(min) + ")");
        return static_cast<int>(v);
    }

    // The fields of line i up to a '!' comment.
    std::vector<std::string_view> fieldsBeforeComment(std::size_t i) const {
        std::string_view l = f_.line(i);
        const auto bang = l.find('!');
        if (bang != std::string_view::npos) l = l.substr(0, bang);
        return splitFields(l);
    }

    const TextFile& file() const { return f_; }

private:
    const TextFile& f_;
    std::size_t i_ = 0;
};

// A mode line "type nx ny nz x y z" -> the DOF along or about that axis.
NemohMode readMode(Reader& r, const std::string& what) {
    const std::vector<double> v =
        r.numbers(7, what + ": type (1 translation, 2 rotation), direction nx ny nz, point x y z");
    const std::size_t i = r.line() - 1;
    const TextFile& f = r.file();
    // Compared as a double first: a value outside int's range (1e300) must not reach the cast (undefined).
    if (v[0] != 1 && v[0] != 2)
        f.fail(i, "found mode type " + num(v[0]) + ", expected 1 (translation) or 2 (rotation) (" + what + ")");
    const int type = v[0] == 1 ? 1 : 2;
    Vector3 n(v[1], v[2], v[3]);
    if (!(n.norm() > 0)) f.fail(i, "found the direction (0 0 0), expected a coordinate axis (" + what + ")");
    n /= n.norm();
    int axis = -1;
    for (int k = 0; k < 3; ++k)
        if ((n - Vector3::Unit(k)).norm() < 1e-6) axis = k;
    if (axis < 0)
        f.fail(i, "found the direction (" + num(v[1]) + " " + num(v[2]) + " " + num(v[3]) +
                      "), expected a coordinate axis (1 0 0), (0 1 0) or (0 0 1): oFreq's DOFs are surge..yaw (" +
                      what + ")");
    NemohMode m;
    m.dof = static_cast<Dof>(axis + (type == 2 ? 3 : 0));
    m.point = Vector3(v[4], v[5], v[6]);
    m.line = static_cast<int>(i) + 1;
    return m;
}

bool samePoint(const Vector3& a, const Vector3& b) {
    return (a - b).norm() <= 1e-9 * std::max(1.0, a.norm());
}

}  // namespace

std::vector<double> NemohCal::directions() const {
    std::vector<double> out;
    for (int k = 0; k < nDirections; ++k)
        out.push_back(nDirections == 1 ? directionMin
                                       : directionMin + (directionMax - directionMin) * k / (nDirections - 1));
    return out;
}

std::size_t NemohCal::totalDofs() const {
    std::size_t n = 0;
    for (const NemohBody& b : bodies) n += b.dofs.size();
    return n;
}

namespace {

// '--- Environment ---': RHO, G, DEPTH, XEFF YEFF, one a line.
void readEnvironment(Reader& r, NemohCal& cal) {
    const TextFile& f = r.file();
    r.skip("the '--- Environment ---' line");
    cal.rho = r.numbers(1, "RHO, the water density in kg/m^3")[0];
    cal.g = r.numbers(1, "G, the gravity in m/s^2")[0];
    cal.depth = r.numbers(1, "DEPTH, the water depth in m (0 for infinite)")[0];
    const auto eff = r.numbers(2, "XEFF YEFF, the wave measurement point in m");
    cal.xEff = eff[0];
    cal.yEff = eff[1];
    if (!(cal.rho > 0)) f.fail(1, "found RHO " + num(cal.rho) + ", expected a positive density");
    if (!(cal.g > 0)) f.fail(2, "found G " + num(cal.g) + ", expected a positive gravity");
    if (cal.depth < 0) f.fail(3, "found DEPTH " + num(cal.depth) + ", expected a depth >= 0 (0: infinite)");
}

// The mesh file line of a body: its first field, without the quotes Fortran list-directed input allows.
void readMeshFile(Reader& r, NemohBody& nb, const std::string& body) {
    const std::size_t meshLine = r.next("the mesh file of " + body);
    const auto mf = r.fieldsBeforeComment(meshLine);
    if (mf.empty()) r.file().fail(meshLine, "found an empty line, expected the mesh file of " + body);
    nb.meshFile = std::string(mf[0]);
    if (nb.meshFile.size() >= 2 && (nb.meshFile.front() == '\'' || nb.meshFile.front() == '"'))
        nb.meshFile = nb.meshFile.substr(1, nb.meshFile.size() - 2);
    nb.line = static_cast<int>(meshLine) + 1;
}

// A degree of freedom after the body's earlier ones: a DOF once, every rotation about one point.
void addMotion(const Reader& r, const NemohMode& m, std::vector<NemohMode>& motions, NemohBody& nb,
               const std::string& body) {
    const TextFile& f = r.file();
    for (const NemohMode& o : motions)
        if (o.dof == m.dof)
            f.fail(r.line() - 1, "found " + std::string(dofName(m.dof)) + " twice in " + body + " (lines " +
                                     std::to_string(o.line) + " and " + std::to_string(m.line) +
                                     "), expected each DOF once");
    if (isRotation(m.dof)) {
        if (nb.rotationCentre && !samePoint(*nb.rotationCentre, m.point))
            f.fail(r.line() - 1, "found the rotation point " + pointText(m.point) + ", expected " +
                                     pointText(*nb.rotationCentre) +
                                     " like the body's other rotations (oFreq solves each body at one "
                                     "reference point)");
        nb.rotationCentre = m.point;
    }
    motions.push_back(m);
    nb.dofs.push_back(m.dof);
}

// The generalised forces: one per degree of freedom, in the same order and about the same point, since oFreq's
// force on a DOF is the one conjugate to it.
void readForces(Reader& r, const std::vector<NemohMode>& motions, const std::string& body) {
    const TextFile& f = r.file();
    const int nForces = r.integer(1, "the number of generalised forces of " + body);
    if (nForces != static_cast<int>(motions.size()))
        f.fail(r.line() - 1, "found " + std::to_string(nForces) + " generalised forces, expected " +
                                 std::to_string(motions.size()) + ", one per degree of freedom of " + body +
                                 " in the same order");
    for (int k = 0; k < nForces; ++k) {
        const NemohMode m = readMode(r, "generalised force " + std::to_string(k + 1) + " of " + body);
        const NemohMode& d = motions[static_cast<std::size_t>(k)];
        if (m.dof != d.dof || (isRotation(m.dof) && !samePoint(m.point, d.point)))
            f.fail(r.line() - 1, "found the generalised force " + std::string(dofName(m.dof)) +
                                     (isRotation(m.dof) ? " about " + pointText(m.point) : std::string()) +
                                     ", expected " + std::string(dofName(d.dof)) +
                                     (isRotation(d.dof) ? " about " + pointText(d.point) : std::string()) +
                                     " like degree of freedom " + std::to_string(k + 1) + " (line " +
                                     std::to_string(d.line) + ")");
    }
}

// '--- Body N ---': mesh file, mesh size, degrees of freedom, generalised forces, additional information.
NemohBody readBody(Reader& r, int b) {
    const std::string body = "body " + std::to_string(b + 1);
    NemohBody nb;
    r.skip("the '--- Body " + std::to_string(b + 1) + " ---' line");
    readMeshFile(r, nb, body);
    r.numbers(2, "the numbers of points and panels of the mesh of " + body);
    const int nMotions = r.integer(1, "the number of degrees of freedom of " + body);
    std::vector<NemohMode> motions;
    for (int k = 0; k < nMotions; ++k)
        addMotion(r, readMode(r, "degree of freedom " + std::to_string(k + 1) + " of " + body), motions, nb, body);
    readForces(r, motions, body);
    const int nExtra = r.integer(0, "the number of lines of additional information of " + body);
    for (int k = 0; k < nExtra; ++k) r.skip("additional information line " + std::to_string(k + 1) + " of " + body);
    return nb;
}

// '--- Load cases to be solved ---': the frequency line (read from the results instead) and the directions.
void readLoadCases(Reader& r, NemohCal& cal) {
    r.skip("the '--- Load cases to be solved ---' line");
    // v3: "type Nw wmin wmax", v2: "Nw wmin wmax"; the frequencies themselves are read from the results.
    r.numbers(3, "the wave frequencies: [type] number, min, max");
    const auto dirs = r.numbers(3, "the wave directions: number, min and max in degrees");
    cal.directionsLine = static_cast<int>(r.line());
    if (dirs[0] != std::floor(dirs[0]) || dirs[0] < 1 || dirs[0] > 1e6)  // bounded before the cast to int
        r.file().fail(r.line() - 1, "found " + num(dirs[0]) + " directions, expected an integer from 1 to 1e6");
    cal.nDirections = static_cast<int>(dirs[0]);
    cal.directionMin = dirs[1];
    cal.directionMax = dirs[2];
}

}  // namespace

NemohCal readNemohCal(const TextFile& f) {
    NemohCal cal;
    Reader r(f);
    readEnvironment(r, cal);
    r.skip("the '--- Description of floating bodies ---' line");
    const int nBodies = r.integer(1, "the number of bodies");
    for (int b = 0; b < nBodies; ++b) cal.bodies.push_back(readBody(r, b));
    readLoadCases(r, cal);
    return cal;
}

}  // namespace ofreq::import::nemoh
