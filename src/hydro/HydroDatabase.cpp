#include "hydro/HydroDatabase.hpp"

#include <cmath>
#include <tuple>

#include "core/NumberFormat.hpp"
#include "dictionary/DofList.hpp"
#include "dictionary/ValueReader.hpp"

namespace ofreq {

namespace {

std::vector<double> readIncreasing(const dict::Entry& e, const char* what) {
    dict::ValueReader r(e);
    r.open(what);
    std::vector<double> v;
    v.reserve(r.countItems());
    while (!r.closeIfNext()) {
        const dict::Token& t = r.peek();
        const double x = r.number(what);
        if (!v.empty() && !(x > v.back()))
            r.fail(t, "found " + std::string(t.text) + " after " + std::to_string(v.back()) +
                          ", expected strictly increasing " + what);
        v.push_back(x);
    }
    r.finish();
    if (v.empty())
        throw InputError(e.location(), std::string("found an empty list, expected at least one of the ") + what);
    return v;
}

// The list's closing ')', or a message naming what stands in its place.
void closeList(dict::ValueReader& r) {
    if (!r.closeIfNext()) r.failFound(r.peek(), "')'");
}

// ( N x M matrix ) repeated count times.
std::vector<MatrixX> readMatrixSeries(const dict::Entry& e, std::size_t count, Eigen::Index rows, Eigen::Index cols,
                                      const char* what) {
    dict::ValueReader r(e);
    const dict::Token& start = r.peek();
    r.open(what);
    const std::size_t found = r.countItems();
    if (found != count)
        r.fail(start, "found " + std::to_string(found) + " matrices, expected one " + std::to_string(rows) + "x" +
                          std::to_string(cols) + " matrix per database frequency (" + std::to_string(count) + ")");
    std::vector<MatrixX> out(count, MatrixX(rows, cols));
    for (std::size_t k = 0; k < count; ++k) dict::readMatrixInto(r, out[k], what);
    closeList(r);
    r.finish();
    return out;
}

// `symmetry none;` or `symmetry xz;`. The mirror is the global plane y = 0, because the excitation's phase is
// relative to the global origin and its moments are about the reference point: both must lie on the plane.
HydroSymmetry readSymmetry(const dict::Entry& e, HydroDatabase& db) {
    dict::ValueReader r(e);
    const dict::Token& t = r.peek();
    const std::optional<HydroSymmetry> s = parseSymmetry(r.word(symmetryValues));
    if (!s) r.failFound(t, symmetryValues);
    r.finish();
    db.symmetryAt = e.location();
    if (*s == HydroSymmetry::xz && !onMirrorPlane(db.referencePoint)) {
        throw InputError(e.location(), std::string("symmetry xz mirrors in the global plane y = 0; referencePoint "
                                                   "(line ") +
                                           std::to_string(db.referencePointAt.firstLine) + ") has y = " +
                                           formatG(db.referencePoint.y(), 10) + ", expected y = 0 (or symmetry none)");
    }
    return *s;
}

void readMetadata(const dict::Dictionary& d, HydroDatabase& db) {
    if (const dict::Entry* m = d.find("metadata")) {
        for (const dict::Entry& e : m->dict().entries()) {
            std::string line = e.keyword();
            for (const dict::Token& t : e.tokens()) line += " " + std::string(t.text);
            db.metadata.push_back(line);
        }
    }
}

// The DOFs, reference point, symmetry and the frequency and direction grids the matrices are tabulated on.
void readGrids(const dict::Dictionary& d, HydroDatabase& db) {
    db.dofs = readDofList(d.lookup("dofs"));
    db.referencePoint = dict::readVector3(d.lookup("referencePoint"));
    db.referencePointAt = d.lookup("referencePoint").location();
    if (const dict::Entry* s = d.find("symmetry")) db.symmetry = readSymmetry(*s, db);
    db.frequencies = readIncreasing(d.lookup("frequencies"), "frequencies (rad/s)");
    db.frequenciesAt = d.lookup("frequencies").location();
    for (double w : db.frequencies)
        if (w < 0) throw InputError(db.frequenciesAt, "found a negative frequency, expected frequencies >= 0 rad/s");
    db.directions = readIncreasing(d.lookup("directions"), "directions (degrees)");
    db.directionsAt = d.lookup("directions").location();
}

// C, A(omega) with its limits A(0) and A(inf), B(omega): the seed's hydrodynamic reactive terms (section 3).
void readRadiation(const dict::Dictionary& d, HydroDatabase& db) {
    const auto n = static_cast<Eigen::Index>(db.dofs.size());
    const std::size_t nf = db.frequencies.size();
    db.hydrostaticStiffness = dict::readMatrix(d.lookup("hydrostaticStiffness"), n, n);
    db.addedMass = readMatrixSeries(d.lookup("addedMass"), nf, n, n, "added mass matrices");
    if (const dict::Entry* z = d.find("addedMassZero")) {
        if (db.frequencies.front() == 0)
            throw InputError(z->location(),
                             "found addedMassZero and the database frequency 0, expected A(0) once: "
                             "as the first addedMass matrix or as addedMassZero");
        db.addedMassZero = dict::readMatrix(*z, n, n);
    }
    if (const dict::Entry* i = d.find("addedMassInfinite")) db.addedMassInfinite = dict::readMatrix(*i, n, n);
    db.damping = readMatrixSeries(d.lookup("damping"), nf, n, n, "damping matrices");
}

// The opening '(' of one level of the excitation's nested lists, whose item count must be `expected`.
void openCounted(dict::ValueReader& r, const char* what, std::size_t expected, const char* found,
                 const std::string& expectedText) {
    const dict::Token& start = r.peek();
    r.open(what);
    if (r.countItems() != expected)
        r.fail(start, "found " + std::to_string(r.countItems()) + " " + found + ", expected " + expectedText + " (" +
                          std::to_string(expected) + ")");
}

// The excitation X(omega, beta): one list per direction of one list per frequency of one (re im) per DOF.
void readExcitation(const dict::Entry& e, HydroDatabase& db) {
    const auto n = static_cast<Eigen::Index>(db.dofs.size());
    const std::size_t nf = db.frequencies.size();
    const std::size_t nd = db.directions.size();
    dict::ValueReader r(e);
    openCounted(r, "the excitation, one list per direction", nd, "lists", "one per database direction");
    db.excitation.assign(nd, MatrixXc(n, static_cast<Eigen::Index>(nf)));
    for (std::size_t j = 0; j < nd; ++j) {
        openCounted(r, "the excitation of one direction, one list per frequency", nf, "lists",
                    "one per database frequency");
        for (std::size_t k = 0; k < nf; ++k) {
            openCounted(r, "the excitation of one frequency, one (re im) per DOF", db.dofs.size(), "complex numbers",
                        "one per DOF");
            for (Eigen::Index i = 0; i < n; ++i) db.excitation[j](i, static_cast<Eigen::Index>(k)) = r.complex();
            closeList(r);
        }
        closeList(r);
    }
    closeList(r);
    r.finish();
}

// One crossBody/<other> block: the coupling of this body's rows to the other body's motions (seed eq. 3.5).
HydroCrossBlock readCrossBlock(const dict::Entry& e, const HydroDatabase& db) {
    const auto n = static_cast<Eigen::Index>(db.dofs.size());
    const std::size_t nf = db.frequencies.size();
    const dict::Dictionary& b = e.dict();
    b.allowOnly({"addedMass", "damping", "stiffness", "addedMassZero", "addedMassInfinite"});
    HydroCrossBlock block;
    block.otherName = e.keyword();
    block.where = e.location();
    // Shapes are checked against the other database later; read with this database's row count and
    // the column count the first row gives.
    const dict::Entry& am = b.lookup("addedMass");
    dict::ValueReader probe(am);
    Eigen::Index cols = 0;
    {
        probe.open("cross-body added mass");
        probe.open("a matrix");
        probe.open("a matrix row");
        cols = static_cast<Eigen::Index>(probe.countItems());
    }
    if (cols == 0)
        throw InputError(am.location(), "found an empty matrix row, expected one number per DOF of " + block.otherName);
    block.addedMass = readMatrixSeries(am, nf, n, cols, "cross-body added mass matrices");
    block.damping = readMatrixSeries(b.lookup("damping"), nf, n, cols, "cross-body damping matrices");
    if (const dict::Entry* s = b.find("stiffness")) block.stiffness = dict::readMatrix(*s, n, cols);
    // The limits come as the database's own do: a coupling's A(0) is needed wherever the body's is used.
    for (const auto& [key, into, own] :
         {std::tuple{"addedMassZero", &block.addedMassZero, &db.addedMassZero},
          std::tuple{"addedMassInfinite", &block.addedMassInfinite, &db.addedMassInfinite}}) {
        const dict::Entry* x = b.find(key);
        if ((x != nullptr) != (own->size() > 0))
            throw InputError(x ? x->location() : e.location(),
                             std::string(x ? "found " : "found no ") + key + " in crossBody/" + block.otherName +
                                 ", expected it exactly when the database has its own " + key);
        if (x) *into = dict::readMatrix(*x, n, cols);
    }
    return block;
}

}  // namespace

HydroDatabase readHydroDatabase(const dict::Dictionary& d, const std::string& name) {
    d.checkClass("hydroData");
    d.allowOnly({"metadata", "dofs", "referencePoint", "frequencies", "directions", "hydrostaticStiffness", "addedMass",
                 "addedMassZero", "addedMassInfinite", "damping", "excitation", "crossBody", "symmetry"});
    HydroDatabase db;
    db.name = name;
    db.file = d.location().file;
    readMetadata(d, db);
    readGrids(d, db);
    readRadiation(d, db);
    readExcitation(d.lookup("excitation"), db);
    if (const dict::Entry* c = d.find("crossBody"))
        for (const dict::Entry& e : c->dict().entries()) db.crossBody.push_back(readCrossBlock(e, db));
    return db;
}

void checkCrossBlockShapes(const HydroDatabase& /*owner*/, const HydroDatabase& other, const HydroCrossBlock& block) {
    const auto cols = static_cast<Eigen::Index>(other.dofs.size());
    const Eigen::Index found = block.addedMass.empty() ? 0 : block.addedMass.front().cols();
    if (found != cols)
        throw InputError(block.where, "found cross-body matrices with " + std::to_string(found) +
                                          " columns, expected " + std::to_string(cols) + " (one per DOF of " +
                                          other.name + ")");
}

}  // namespace ofreq
