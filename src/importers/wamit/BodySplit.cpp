#include "importers/wamit/BodySplit.hpp"

#include <cmath>

#include "core/Text.hpp"
#include "importers/wamit/NumberText.hpp"

namespace ofreq::import::wamit {

namespace {

// The (b, c) block of a 6N x 6N non-dimensional matrix, each entry times factor(i, j) of its WAMIT modes.
template <class Factor>
MatrixX block(const MatrixX& m, int b, int c, Factor factor) {
    MatrixX out(6, 6);
    for (int i = 0; i < 6; ++i)
        for (int j = 0; j < 6; ++j) out(i, j) = m(6 * b + i, 6 * c + j) * factor(6 * b + i + 1, 6 * c + j + 1);
    return out;
}

std::string vec(const Vector3& v) {
    return "(" + exactNumber(v.x()) + " " + exactNumber(v.y()) + " " + exactNumber(v.z()) + ")";
}

// The error for a value whose SI conversion is not finite: line is 1 + the 0-based line, field the column.
[[noreturn]] void notFinite(const import::TextFile& f, std::size_t line, std::size_t field, const std::string& what,
                            const std::string& factorText, double factor, double si, const std::string& keyword,
                            const BodyLayout& layout, int mode) {
    f.fail(line - 1, "found " + what + " " + quoteInput(f.fields(line - 1)[field]) + ", which times " + factorText +
                         " (" + exactNumber(factor) + ") is " + exactNumber(si) + " in SI units, expected a value " +
                         "giving a finite " + keyword + " of body " +
                         layout.names[static_cast<std::size_t>(bodyOfMode(mode))] +
                         " (check the value, -rho, -g "
                         "and -ulen)");
}

std::string exponentText(const char* base, int k) {
    return std::string(base) + " ULEN^" + std::to_string(k);
}

}  // namespace

void checkFiniteInSI(const import::TextFile& f1, const RadiationData& radiation, const import::TextFile& f3,
                     const ExcitationData& excitation, const import::TextFile& fh, const HydrostaticData& hydrostatics,
                     const FrequencyGrid& grid, const Scales& s, const BodyLayout& layout) {
    const int n = radiation.modes;
    const auto at = [n](int i, int j) { return static_cast<std::size_t>(i - 1) * n + (j - 1); };
    const auto radiationBlock = [&](const RadiationBlock& r, double omega, const char* aName) {
        for (int i = 1; i <= n; ++i)
            for (int j = 1; j <= n; ++j) {
                const std::size_t line = r.lines[at(i, j)];
                if (!line) continue;
                const double fa = addedMassFactor(s, i, j), a = r.abar(i - 1, j - 1) * fa;
                if (!std::isfinite(a))
                    notFinite(f1, line, 3, "Abar(" + std::to_string(i) + "," + std::to_string(j) + ")",
                              exponentText("rho", addedMassExponent(i, j)), fa, a, aName, layout, i);
                if (omega <= 0) continue;
                const double fb = dampingFactor(s, i, j, omega), b = r.bbar(i - 1, j - 1) * fb;
                if (!std::isfinite(b))
                    notFinite(f1, line, 4, "Bbar(" + std::to_string(i) + "," + std::to_string(j) + ")",
                              exponentText("rho omega", addedMassExponent(i, j)), fb, b, "damping", layout, i);
            }
    };
    for (std::size_t k = 0; k < grid.omega.size(); ++k)
        radiationBlock(radiation.blocks[grid.radiationBlock[k]], grid.omega[k], "addedMass");
    if (grid.zeroLimit >= 0)
        radiationBlock(radiation.limits[static_cast<std::size_t>(grid.zeroLimit)], 0, "addedMassZero");
    if (grid.infiniteLimit >= 0)
        radiationBlock(radiation.limits[static_cast<std::size_t>(grid.infiniteLimit)], 0, "addedMassInfinite");
    for (const ExcitationBlock& b : excitation.blocks)
        for (std::size_t h = 0; h < b.xbar.size(); ++h)
            for (int i = 1; i <= n; ++i) {
                const std::size_t line = b.lines[h][static_cast<std::size_t>(i - 1)];
                if (!line) continue;
                const double fx = excitationFactor(s, i);
                const Complex x = b.xbar[h](i - 1) * fx;
                for (const auto& [part, value, field] : {std::tuple{"Re", x.real(), 5}, std::tuple{"Im", x.imag(), 6}})
                    if (!std::isfinite(value))
                        notFinite(f3, line, static_cast<std::size_t>(field),
                                  std::string(part) + "(X" + std::to_string(i) + ")",
                                  exponentText("rho g", excitationExponent(i)), fx, value, "excitation", layout, i);
            }
    for (int i = 1; i <= n; ++i)
        for (int j = 1; j <= n; ++j) {
            const double fc = restoringFactor(s, i, j), c = hydrostatics.cbar(i - 1, j - 1) * fc;
            if (!std::isfinite(c))
                notFinite(fh, hydrostatics.lines[at(i, j)], 2,
                          "Cbar(" + std::to_string(i) + "," + std::to_string(j) + ")",
                          exponentText("rho g", restoringExponent(i, j)), fc, c, "hydrostaticStiffness", layout, i);
        }
}

std::vector<HydroDatabase> splitIntoBodies(const RadiationData& radiation, const ExcitationData& excitation,
                                           const HydrostaticData& hydrostatics, const FrequencyGrid& grid,
                                           const Scales& s, const BodyLayout& layout,
                                           const std::vector<std::string>& metadata) {
    const int nb = static_cast<int>(layout.names.size());
    const std::size_t nf = grid.omega.size(), nd = grid.directions.size();
    std::vector<HydroDatabase> out(static_cast<std::size_t>(nb));
    for (int b = 0; b < nb; ++b) {
        HydroDatabase& db = out[static_cast<std::size_t>(b)];
        db.name = layout.names[static_cast<std::size_t>(b)];
        db.dofs = {Dof::surge, Dof::sway, Dof::heave, Dof::roll, Dof::pitch, Dof::yaw};
        db.referencePoint = layout.referencePoints[static_cast<std::size_t>(b)];
        db.frequencies = grid.omega;
        db.directions = grid.directions;
        db.metadata = metadata;
        db.metadata.push_back("body \"" + std::to_string(b + 1) + " of " + std::to_string(nb) + ": WAMIT modes " +
                              std::to_string(6 * b + 1) + "-" + std::to_string(6 * b + 6) + "\"");
        db.metadata.push_back("referencePoint " + vec(db.referencePoint));

        const auto restoring = [&](int i, int j) { return restoringFactor(s, i, j); };
        db.hydrostaticStiffness = block(hydrostatics.cbar, b, b, restoring);
        for (std::size_t k = 0; k < nf; ++k) {
            const RadiationBlock& r = radiation.blocks[grid.radiationBlock[k]];
            const double w = grid.omega[k];
            db.addedMass.push_back(block(r.abar, b, b, [&](int i, int j) { return addedMassFactor(s, i, j); }));
            db.damping.push_back(block(r.bbar, b, b, [&](int i, int j) { return dampingFactor(s, i, j, w); }));
        }
        const auto limit = [&](int k, int c) {
            if (k < 0) return MatrixX();
            return block(radiation.limits[static_cast<std::size_t>(k)].abar, b, c,
                         [&](int i, int j) { return addedMassFactor(s, i, j); });
        };
        db.addedMassZero = limit(grid.zeroLimit, b);
        db.addedMassInfinite = limit(grid.infiniteLimit, b);
        for (std::size_t d = 0; d < nd; ++d) {
            MatrixXc e(6, static_cast<Eigen::Index>(nf));
            for (std::size_t k = 0; k < nf; ++k) {
                const VectorXc& x = excitation.blocks[grid.excitationBlock[k]].xbar[grid.headingIndex[d]];
                for (int i = 0; i < 6; ++i)
                    e(i, static_cast<Eigen::Index>(k)) = x(6 * b + i) * excitationFactor(s, 6 * b + i + 1);
            }
            db.excitation.push_back(std::move(e));
        }
        for (int c = 0; c < nb; ++c) {
            if (c == b) continue;
            HydroCrossBlock x;
            x.otherName = layout.names[static_cast<std::size_t>(c)];
            bool nonzero = false;
            for (std::size_t k = 0; k < nf; ++k) {
                const RadiationBlock& r = radiation.blocks[grid.radiationBlock[k]];
                const double w = grid.omega[k];
                x.addedMass.push_back(block(r.abar, b, c, [&](int i, int j) { return addedMassFactor(s, i, j); }));
                x.damping.push_back(block(r.bbar, b, c, [&](int i, int j) { return dampingFactor(s, i, j, w); }));
                nonzero = nonzero || !x.addedMass.back().isZero(0) || !x.damping.back().isZero(0);
            }
            const MatrixX k0 = block(hydrostatics.cbar, b, c, restoring);
            if (!k0.isZero(0)) {
                x.stiffness = k0;
                nonzero = true;
            }
            x.addedMassZero = limit(grid.zeroLimit, c);
            x.addedMassInfinite = limit(grid.infiniteLimit, c);
            if (nonzero) db.crossBody.push_back(std::move(x));
        }
    }
    return out;
}

}  // namespace ofreq::import::wamit
