#include "hydro/HydroDatabase.hpp"

#include <cmath>
#include <cstdio>
#include <tuple>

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
    if (v.empty()) throw InputError(e.location(), std::string("found an empty list, expected at least one of the ") + what);
    return v;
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
    if (!r.closeIfNext()) r.failFound(r.peek(), "')'");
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
        char buf[40];
        std::snprintf(buf, sizeof buf, "%.10g", db.referencePoint.y());
        throw InputError(e.location(), std::string("symmetry xz mirrors in the global plane y = 0; referencePoint "
                                                   "(line ") +
                                           std::to_string(db.referencePointAt.firstLine) + ") has y = " + buf +
                                           ", expected y = 0 (or symmetry none)");
    }
    return *s;
}

}  // namespace

HydroDatabase readHydroDatabase(const dict::Dictionary& d, const std::string& name) {
    d.checkClass("hydroData");
    d.allowOnly({"metadata", "dofs", "referencePoint", "frequencies", "directions", "hydrostaticStiffness", "addedMass",
                 "addedMassZero", "addedMassInfinite", "damping", "excitation", "crossBody", "symmetry"});
    HydroDatabase db;
    db.name = name;
    db.file = d.location().file;

    if (const dict::Entry* m = d.find("metadata")) {
        for (const dict::Entry& e : m->dict().entries()) {
            std::string line = e.keyword();
            for (const dict::Token& t : e.tokens()) line += " " + std::string(t.text);
            db.metadata.push_back(line);
        }
    }

    const dict::Entry& dofsEntry = d.lookup("dofs");
    db.dofs = readDofList(dofsEntry);
    const auto n = static_cast<Eigen::Index>(db.dofs.size());

    db.referencePoint = dict::readVector3(d.lookup("referencePoint"));
    db.referencePointAt = d.lookup("referencePoint").location();
    if (const dict::Entry* s = d.find("symmetry")) db.symmetry = readSymmetry(*s, db);
    db.frequencies = readIncreasing(d.lookup("frequencies"), "frequencies (rad/s)");
    db.frequenciesAt = d.lookup("frequencies").location();
    for (double w : db.frequencies)
        if (w < 0) throw InputError(db.frequenciesAt, "found a negative frequency, expected frequencies >= 0 rad/s");
    db.directions = readIncreasing(d.lookup("directions"), "directions (degrees)");
    db.directionsAt = d.lookup("directions").location();
    const std::size_t nf = db.frequencies.size();
    const std::size_t nd = db.directions.size();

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

    {
        const dict::Entry& e = d.lookup("excitation");
        dict::ValueReader r(e);
        const dict::Token& start = r.peek();
        r.open("the excitation, one list per direction");
        if (r.countItems() != nd)
            r.fail(start, "found " + std::to_string(r.countItems()) + " lists, expected one per database direction (" +
                              std::to_string(nd) + ")");
        db.excitation.assign(nd, MatrixXc(n, static_cast<Eigen::Index>(nf)));
        for (std::size_t j = 0; j < nd; ++j) {
            const dict::Token& dirStart = r.peek();
            r.open("the excitation of one direction, one list per frequency");
            if (r.countItems() != nf)
                r.fail(dirStart, "found " + std::to_string(r.countItems()) +
                                     " lists, expected one per database frequency (" + std::to_string(nf) + ")");
            for (std::size_t k = 0; k < nf; ++k) {
                const dict::Token& fs = r.peek();
                r.open("the excitation of one frequency, one (re im) per DOF");
                if (r.countItems() != db.dofs.size())
                    r.fail(fs, "found " + std::to_string(r.countItems()) + " complex numbers, expected one per DOF (" +
                                   std::to_string(db.dofs.size()) + ")");
                for (Eigen::Index i = 0; i < n; ++i) db.excitation[j](i, static_cast<Eigen::Index>(k)) = r.complex();
                if (!r.closeIfNext()) r.failFound(r.peek(), "')'");
            }
            if (!r.closeIfNext()) r.failFound(r.peek(), "')'");
        }
        if (!r.closeIfNext()) r.failFound(r.peek(), "')'");
        r.finish();
    }

    if (const dict::Entry* c = d.find("crossBody")) {
        for (const dict::Entry& e : c->dict().entries()) {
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
            if (cols == 0) throw InputError(am.location(), "found an empty matrix row, expected one number per DOF of " + block.otherName);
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
                                     std::string(x ? "found " : "found no ") + key + " in crossBody/" +
                                         block.otherName + ", expected it exactly when the database has its own " +
                                         key);
                if (x) *into = dict::readMatrix(*x, n, cols);
            }
            db.crossBody.push_back(std::move(block));
        }
    }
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
