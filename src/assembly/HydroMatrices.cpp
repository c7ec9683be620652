#include "assembly/HydroMatrices.hpp"

#include <stdexcept>

namespace ofreq {

namespace {

// (1 - w) a + w b, picked at rows x cols.
void blend(const MatrixX& a, const MatrixX& b, double w, const std::vector<Eigen::Index>& rows,
           const std::vector<Eigen::Index>& cols, MatrixX& out) {
    const auto n = static_cast<Eigen::Index>(rows.size()), m = static_cast<Eigen::Index>(cols.size());
    out.resize(n, m);
    for (Eigen::Index j = 0; j < m; ++j) {
        const Eigen::Index cj = cols[static_cast<std::size_t>(j)];
        for (Eigen::Index i = 0; i < n; ++i) {
            const Eigen::Index ri = rows[static_cast<std::size_t>(i)];
            out(i, j) = (1.0 - w) * a(ri, cj) + w * b(ri, cj);
        }
    }
}

// Where omega sits for the added mass and damping: inside the grid, or (belowGrid) between omega = 0, where the
// database's addedMassZero holds A(0) and the radiation damping vanishes, and the lowest frequency, with weight
// omega / omega_lowest (docs/hydro-data.md).
struct RadiationBracket {
    Bracket f;
    bool belowGrid = false;
};

RadiationBracket radiationBracket(const HydroDatabase& db, const MatrixX& zero, double omega) {
    if (const auto f = bracket(db.frequencies, omega)) return {*f, false};
    // Range checked on reading (wave frequencies) or by GlobalAssembler::radiationGrid (natural frequencies).
    if (zero.size() == 0 || !(omega >= 0 && omega < db.frequencies.front()))
        throw std::logic_error("hydro database " + db.name + " evaluated outside its frequencies");
    return {Bracket{0, 0, omega / db.frequencies.front()}, true};
}

// Added mass and damping at omega (weights of the radiation bracket).
void radiation(const std::vector<MatrixX>& addedMass, const std::vector<MatrixX>& damping, const MatrixX& zero,
               const RadiationBracket& r, const std::vector<Eigen::Index>& rows, const std::vector<Eigen::Index>& cols,
               MatrixX& outAddedMass, MatrixX& outDamping) {
    if (!r.belowGrid) {
        blend(damping[r.f.lower], damping[r.f.upper], r.f.weight, rows, cols, outDamping);
        blend(addedMass[r.f.lower], addedMass[r.f.upper], r.f.weight, rows, cols, outAddedMass);
        return;
    }
    blend(damping.front(), damping.front(), 0.0, rows, cols, outDamping);
    outDamping *= r.f.weight;  // B(0) = 0
    blend(zero, addedMass.front(), r.f.weight, rows, cols, outAddedMass);
}

}  // namespace

std::vector<HeadingSource> directionBrackets(const HydroDatabase& db, const std::vector<double>& directions) {
    std::vector<HeadingSource> out;
    out.reserve(directions.size());
    for (double beta : directions) {
        const std::optional<HeadingSource> s = headingSource(db.directions, db.symmetry, beta);
        if (!s) throw std::logic_error("hydro database " + db.name + " evaluated outside its directions");
        out.push_back(*s);  // range checked on reading (CaseModel)
    }
    return out;
}

void hydroMatrices(const HydroDatabase& db, const std::vector<Eigen::Index>& index, double omega,
                   const std::vector<HeadingSource>& directions, HydroMatrices& out) {
    const RadiationBracket r = radiationBracket(db, db.addedMassZero, omega);
    blend(db.hydrostaticStiffness, db.hydrostaticStiffness, 0.0, index, index, out.stiffness);
    radiation(db.addedMass, db.damping, db.addedMassZero, r, index, index, out.addedMass, out.damping);
    if (r.belowGrid && !directions.empty())
        throw std::logic_error("hydro database " + db.name + ": no excitation below its lowest frequency");
    const Bracket& f = r.f;
    const auto n = static_cast<Eigen::Index>(index.size());
    out.excitation.resize(n, static_cast<Eigen::Index>(directions.size()));
    const auto fl = static_cast<Eigen::Index>(f.lower), fu = static_cast<Eigen::Index>(f.upper);
    for (std::size_t j = 0; j < directions.size(); ++j) {
        const Bracket& d = directions[j].bracket;
        const MatrixXc& lo = db.excitation[d.lower];
        const MatrixXc& hi = db.excitation[d.upper];
        for (Eigen::Index i = 0; i < n; ++i) {
            const Eigen::Index r = index[static_cast<std::size_t>(i)];
            const Complex atLo = (1.0 - f.weight) * lo(r, fl) + f.weight * lo(r, fu);
            const Complex atHi = (1.0 - f.weight) * hi(r, fl) + f.weight * hi(r, fu);
            out.excitation(i, static_cast<Eigen::Index>(j)) = (1.0 - d.weight) * atLo + d.weight * atHi;
        }
    }
    // A heading served by its mirror in y = 0: X_i(beta) = p_i X_i(-beta + 360 k) (docs/hydro-data.md).
    for (std::size_t j = 0; j < directions.size(); ++j)
        if (directions[j].mirrored)
            for (Eigen::Index i = 0; i < n; ++i)
                out.excitation(i, static_cast<Eigen::Index>(j)) *=
                    xzParity(db.dofs[static_cast<std::size_t>(index[static_cast<std::size_t>(i)])]);
}

void hydroCross(const HydroDatabase& owner, const HydroCrossBlock& block, const std::vector<Eigen::Index>& rows,
                const std::vector<Eigen::Index>& cols, double omega, MatrixX out[3]) {
    const RadiationBracket r = radiationBracket(owner, block.addedMassZero, omega);
    if (block.stiffness.size() > 0)
        blend(block.stiffness, block.stiffness, 0.0, rows, cols, out[0]);
    else
        out[0] = MatrixX::Zero(static_cast<Eigen::Index>(rows.size()), static_cast<Eigen::Index>(cols.size()));
    radiation(block.addedMass, block.damping, block.addedMassZero, r, rows, cols, out[2], out[1]);
}

}  // namespace ofreq
