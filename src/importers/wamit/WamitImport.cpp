#include "importers/wamit/WamitImport.hpp"

#include <cmath>
#include <filesystem>
#include <memory>
#include <sstream>
#include <tuple>

#include "importers/TextFile.hpp"
#include "importers/wamit/BodySplit.hpp"
#include "importers/wamit/ExcitationFile.hpp"
#include "importers/wamit/ForceControlFile.hpp"
#include "importers/wamit/FrequencyColumn.hpp"
#include "importers/wamit/FrequencyGrid.hpp"
#include "importers/wamit/HydrostaticFile.hpp"
#include "importers/wamit/MassMatrixFile.hpp"
#include "importers/wamit/MassProperties.hpp"
#include "importers/wamit/NumberText.hpp"
#include "importers/wamit/OutFile.hpp"
#include "importers/wamit/RadiationFile.hpp"
#include "importers/wamit/RunConfig.hpp"
#include "writers/NumberFormat.hpp"

namespace ofreq::import::wamit {
namespace fs = std::filesystem;

namespace {

std::string num(double x) {
    return formatNumber(x, 6);
}
std::string quoted(std::string s) {
    for (char& c : s)
        if (c == '"') c = '\'';
    return "\"" + s + "\"";
}
std::string headerText(int n) {
    return n == 0 ? "no header line" : "1 header line (NUMHDR=1)";
}

std::string plural(std::size_t n, const char* one, const char* many) {
    return std::to_string(n) + " " + (n == 1 ? one : many);
}

// Whether a file is there at all (what it is, and whether it may be read, TextFile's readRegularFile decides:
// a FIFO or a directory in its place is an error, not a missing file).
bool present(const std::string& path) {
    std::error_code ec;
    return fs::exists(path, ec);
}

// A file the import needs: a missing one is reported in the "found ..., expected ..." form.
std::unique_ptr<TextFile> required(const std::string& path, const std::string& what) {
    if (!present(path)) throw InputError({path, 0, 0, ""}, "found no file " + path + ", expected " + what);
    return std::make_unique<TextFile>(path, path);
}

// Whether an option's value and the one the run printed (to its few digits) disagree.
bool contradicts(double option, double printed) { return std::abs(option - printed) > 1e-5 * std::abs(printed); }

// Alternative form 1's mass matrix from the run log (WAMIT's own rule): the mass is rho times the displaced
// volume VOLX, the centre of gravity is (Xb, Yb, VCG), horizontally over the centre of buoyancy, and the
// rotational block about the XBODY origin is I_ij = m XPRDCT_ij |XPRDCT_ij|. Checked against the run's .mmx
// for RM3 (MASS(1,1)/RHO is VOLX to its six digits; M44 is 0 for zero radii although the centre of gravity is
// off the origin, so the radii are about the origin).
void massFromOutFile(ForceControl& frc, const OutFileData& out, const Scales& s, int nb) {
    const int n = 6 * nb;
    frc.mass.value = MatrixX::Zero(n, n);
    frc.mass.rowLines.assign(static_cast<std::size_t>(n), frc.rhoLine);
    frc.mass.flagLine = frc.rhoLine;
    frc.cg.assign(static_cast<std::size_t>(nb), Vector3::Zero());
    for (int b = 0; b < nb; ++b) {
        const OutBody& ob = out.bodies[static_cast<std::size_t>(b)];
        const double m = s.rho * ob.volumes->x() * s.ulen * s.ulen * s.ulen;
        const Vector3 r(ob.buoyancy->x() * s.ulen, ob.buoyancy->y() * s.ulen, frc.vcg[static_cast<std::size_t>(b)]);
        const Matrix3& k = frc.radii[static_cast<std::size_t>(b)];
        const Matrix3 inertiaAboutOrigin = m * k.cwiseProduct(k.cwiseAbs());
        // [[m I, -m S(r)], [m S(r), I_O]]: the rigid-body matrix about the origin with I_O as given.
        Matrix6 block = rigidBodyMassMatrix(m, r, Matrix3::Zero());
        block.bottomRightCorner<3, 3>() = inertiaAboutOrigin;
        frc.mass.value.block<6, 6>(6 * b, 6 * b) = block;
        frc.cg[static_cast<std::size_t>(b)] = r;
    }
    frc.cgLine = frc.rhoLine;
}

// The lines written to `text` as Log entries, when it goes out of scope (also on an error: the log then says what
// was read before it).
class LogLines {
public:
    explicit LogLines(Log& log) : log_(log) {}
    LogLines(const LogLines&) = delete;
    LogLines& operator=(const LogLines&) = delete;
    ~LogLines() {
        std::istringstream lines(text.str());
        for (std::string line; std::getline(lines, line);) {
            if (line.rfind("warning: ", 0) == 0)
                log_.warning(line.substr(9));
            else
                log_.note(line);
        }
    }
    std::ostringstream text;

private:
    Log& log_;
};

}  // namespace

ImportedCase importWamit(const ImportRequest& r, const WamitOptions& o, Log& notes) {
    ImportedCase result;
    LogLines lines(notes);
    std::ostringstream& log = lines.text;
    const std::string p = r.input;
    const auto warn = [&](const std::string& w) { log << "warning: " << w << '\n'; };

    const RunConfig config = readRunConfig(fs::path(p), p);
    for (const std::string& f : config.files) log << "read " << f << '\n';
    const FrequencyColumn column = frequencyColumn(config);
    log << "first column of the numeric files: " << column.name()
        << (*column.unit() ? std::string(", ") + column.unit() : "") << " (" << column.source() << ")\n";

    // Non-dimensional data first: the mode count (bodies) comes from PREFIX.1.
    const auto file1 = required(p + ".1", "WAMIT's added mass and damping output (PREFIX.1)");
    const TextFile& f1 = *file1;
    const int expectedModes = 6 * static_cast<int>(r.bodies.size());
    const RadiationData radiation = readRadiationFile(f1, column, expectedModes);
    const int n = radiation.modes, nb = n / 6;
    const std::string modesSource = "the " + std::to_string(n) + " modes of " + f1.name();
    log << "read " << f1.name() << ": " << headerText(radiation.headerLines) << ", " << n << " modes (NBODY " << nb
        << "), " << plural(radiation.blocks.size(), column.name(), (std::string(column.name()) + "s").c_str()) << ", "
        << radiation.pairs << " mode pairs each\n";
    const bool have3 = present(p + ".3");
    if (!have3 && !present(p + ".2"))
        throw InputError({p + ".3", 0, 0, ""}, "found neither " + p + ".3 nor " + p + ".2, expected WAMIT's "
                                               "excitation output (diffraction PREFIX.3 or Haskind PREFIX.2)");
    const auto file3 = required(p + (have3 ? ".3" : ".2"), "WAMIT's excitation output");
    const TextFile& f3 = *file3;
    const ExcitationData excitation = readExcitationFile(f3, column, n, modesSource);
    log << "read " << f3.name() << ": " << headerText(excitation.headerLines) << ", "
        << plural(excitation.blocks.size(), column.name(), (std::string(column.name()) + "s").c_str()) << ", "
        << plural(excitation.headings.size(), "heading", "headings") << ", " << n << " modes ("
        << (have3 ? "diffraction" : "Haskind") << " excitation)\n";
    if (excitation.skippedLimitRows)
        log << "  skipped " << excitation.skippedLimitRows << " rows with " << column.name() << " <= 0\n";

    const auto fileh = required(p + ".hst", "WAMIT's hydrostatic restoring output (PREFIX.hst)");
    const TextFile& fh = *fileh;
    const HydrostaticData hydrostatics = readHydrostaticFile(fh, n, modesSource);
    log << "read " << fh.name() << ": " << headerText(hydrostatics.headerLines) << ", " << n * n
        << " restoring coefficients\n";

    // The run log: g, ULEN, depth, density, the bodies' origins and volumes.
    std::unique_ptr<TextFile> fout;
    OutFileData out;
    {
        std::error_code ec;
        const std::string path = o.out.empty() ? p + ".out" : o.out;
        if (!o.out.empty() || fs::is_regular_file(path, ec)) {
            fout = required(path, "WAMIT's run log (-out FILE)");
            out = readOutFile(*fout);
            if (!out.bodies.empty() && static_cast<int>(out.bodies.size()) != nb)
                fout->fail(out.bodies.back().line, "found " + plural(out.bodies.size(), "body (XBODY line)",
                                                                     "bodies (XBODY lines)") +
                                                       ", expected NBODY " + std::to_string(nb) + " from " + f1.name() +
                                                       ": is this the log of the same run?");
            log << "read " << fout->name() << ": g " << num(out.g) << " m/s^2, ULEN " << num(out.ulen)
                << " m, water depth " << (out.depth ? num(*out.depth) + " m" : std::string("infinite"))
                << (out.rho ? ", density " + num(*out.rho) + " kg/m^3" : std::string()) << ", "
                << plural(out.bodies.size(), "body", "bodies") << " (XBODY, volumes)\n";
            for (std::size_t b = 0; b < out.bodies.size(); ++b)
                if (out.bodies[b].phibody != 0)
                    warn(fout->name() + ":" + std::to_string(out.bodies[b].line + 1) + ": body " +
                         std::to_string(b + 1) + " has PHIBODY " + num(out.bodies[b].phibody) +
                         " degrees: its modes are about its rotated axes, and oFreq takes them as the global axes");
        }
    }
    const auto outLine = [&](std::size_t line) { return fout->name() + " line " + std::to_string(line + 1); };

    // The bodies.
    BodyLayout layout;
    layout.names = r.bodies;
    if (layout.names.empty())
        for (int b = 0; b < nb; ++b) layout.names.push_back("body" + std::to_string(b + 1));
    layout.referencePoints = referencePointsByBody(r.referencePoints, layout.names);
    if (!layout.referencePoints.empty() && static_cast<int>(layout.referencePoints.size()) != nb)
        throw InputError({"", 0, 0, "-referencePoint"},
                         "found " + std::to_string(layout.referencePoints.size()) +
                             " points, expected one per body (NBODY " + std::to_string(nb) + " from " + f1.name() + ")");
    if (fout && !out.bodies.empty()) {
        for (int b = 0; b < nb && !layout.referencePoints.empty(); ++b) {
            const Vector3& given = layout.referencePoints[static_cast<std::size_t>(b)];
            const OutBody& ob = out.bodies[static_cast<std::size_t>(b)];
            if ((given - ob.xbody).norm() > 1e-4 * std::max(1.0, ob.xbody.norm()))
                warn("-referencePoint: body " + std::to_string(b + 1) + " at (" + num(given.x()) + " " +
                     num(given.y()) + " " + num(given.z()) + ") differs from its XBODY (" + num(ob.xbody.x()) + " " +
                     num(ob.xbody.y()) + " " + num(ob.xbody.z()) + ") in " + outLine(ob.line) +
                     ", the origin WAMIT's modes are about");
        }
        if (layout.referencePoints.empty())
            for (const OutBody& ob : out.bodies) layout.referencePoints.push_back(ob.xbody);
    }
    if (layout.referencePoints.empty()) {
        layout.referencePoints.assign(static_cast<std::size_t>(nb), Vector3::Zero());
        if (nb > 1)
            warn(
                "no -referencePoint: every body's referencePoint is (0 0 0), but WAMIT's modes are about each "
                "body's XBODY origin (in the .pot file), which the numeric files do not carry");
    }

    // The Force Control File, whose RHO is the run's density.
    ForceControl frc;
    std::unique_ptr<TextFile> ffrc;
    if (!o.frc.empty()) {
        ffrc = required(o.frc, "the Force Control File of -frc");
        frc = readForceControlFile(*ffrc, nb, config);
        if (frc.form == 2)
            log << "read " << ffrc->name() << ": alternative form 2 (" << frc.formSource << "), RHO " << num(frc.rho)
                << (frc.mass.value.size() ? ", EXMASS" : "") << (frc.damping.value.size() ? ", EXDAMP" : "")
                << (frc.stiffness.value.size() ? ", EXSTIF" : "") << "\n";
        else
            log << "read " << ffrc->name() << ": alternative form 1 (" << frc.formSource << "), VCG and radii of "
                << "gyration of " << plural(frc.vcg.size(), "body", "bodies") << ", no external matrices\n";
    }
    // Form 1: the mass (rho times the displaced volume) is in the .mmx file WAMIT wrote next to the .frc.
    std::unique_ptr<TextFile> fmmx;
    MassMatrixData mmx;
    bool massFromOut = false;
    if (ffrc && frc.form == 1) {
        const std::string path = fs::path(o.frc).replace_extension(".mmx").string();
        bool volumes = fout && !out.bodies.empty();
        for (const OutBody& ob : out.bodies) volumes = volumes && ob.volumes && ob.buoyancy;
        massFromOut = !present(path) && volumes;
        if (!massFromOut && !present(path))
            ffrc->fail(frc.rhoLine, "found alternative form 1 (" + frc.formSource + "), whose mass is rho times "
                                    "the displaced volume, expected " + path + ", where WAMIT writes the mass "
                                    "matrix it used (copy it next to the .frc), or the run's .out with the "
                                    "volumes (-out FILE), or alternative form 2 (IALTFRC=2)");
    }
    if (ffrc && frc.form == 1 && !massFromOut) {
        const std::string path = fs::path(o.frc).replace_extension(".mmx").string();
        fmmx = required(path, "WAMIT's mass matrix output");
        mmx = readMassMatrixFile(*fmmx, nb);
        log << "read " << fmmx->name() << ": the normalized mass matrix and centre of gravity of "
            << plural(static_cast<std::size_t>(nb), "body", "bodies") << "\n";
    }

    Scales s;
    std::string rhoFrom = "default";
    if (r.rho) {
        s.rho = *r.rho;
        rhoFrom = "-rho";
        if (ffrc && frc.form == 2 && frc.rho != s.rho)
            warn("-rho " + num(s.rho) + " differs from RHO " + num(frc.rho) + " of " + ffrc->name() +
                 ", the density of its dimensional mass matrix");
    } else if (ffrc && frc.form == 2) {
        s.rho = frc.rho;
        rhoFrom = "RHO of " + ffrc->name();
    } else if (fout && out.rho) {
        s.rho = *out.rho;
        rhoFrom = outLine(out.rhoLine);
    }
    if (fout && out.rho && contradicts(s.rho, *out.rho))
        warn((r.rho ? "-rho " : "RHO " ) + num(s.rho) + (r.rho ? "" : " of " + ffrc->name()) +
             " differs from the water density " + num(*out.rho) + " printed in " + outLine(out.rhoLine) +
             ", the run's");
    std::string gFrom = r.g ? "-g" : "default: WAMIT's", ulenFrom = o.ulen ? "-ulen" : "default";
    if (r.g) s.g = *r.g;
    if (o.ulen) s.ulen = *o.ulen;
    if (fout) {
        if (!r.g) s.g = out.g, gFrom = outLine(out.gLine);
        if (!o.ulen) s.ulen = out.ulen, ulenFrom = outLine(out.gLine);
        if (r.g && contradicts(*r.g, out.g))
            warn("-g " + num(*r.g) + " differs from the gravity " + num(out.g) + " printed in " + outLine(out.gLine) +
                 ", the run's");
        if (o.ulen && contradicts(*o.ulen, out.ulen))
            warn("-ulen " + num(*o.ulen) + " differs from the length scale " + num(out.ulen) + " printed in " +
                 outLine(out.gLine) + ", the run's");
    }
    log << "rho " << num(s.rho) << " kg/m^3 (" << rhoFrom << "), g " << num(s.g) << " m/s^2 (" << gFrom << "), ULEN "
        << num(s.ulen) << " m (" << ulenFrom << ")"
        << (fout ? std::string() : "; no .out file: give -g and -ulen when the run used other values") << "\n";

    const FrequencyGrid grid = makeFrequencyGrid(f1, radiation, f3, excitation, column, s);
    std::string skipped;
    for (const RadiationBlock& b : radiation.limits) {
        const auto at = static_cast<int>(&b - radiation.limits.data());
        const std::string rows =
            columnValueText(column, b.columnText) + " (" + f1.name() + " line " + std::to_string(b.firstLine + 1) + ")";
        if (at == grid.zeroLimit || at == grid.infiniteLimit)
            log << "  " << (at == grid.zeroLimit ? "zero" : "infinite") << "-frequency added mass from " << rows
                << ": addedMass" << (at == grid.zeroLimit ? "Zero" : "Infinite") << "\n";
        else
            skipped += (skipped.empty() ? "" : ", ") + rows;
    }
    if (!skipped.empty()) {
        skipped = "the limit rows " + skipped + ", whose meaning is established only for a first column of periods";
        log << "  skipped " << skipped << '\n';
    }
    log << "frequencies: " << grid.omega.size() << ", " << num(grid.omega.front()) << " to " << num(grid.omega.back())
        << " rad/s"
        << (grid.fileOrderDecreasing ? " (the files list them from high to low; written from low to high)" : "")
        << "\ndirections: " << grid.directions.size() << ", " << num(grid.directions.front())
        << (grid.directions.size() > 1 ? " to " + num(grid.directions.back()) : "") << " degrees\n";

    // A first column read the wrong way round (a missing or wrong IPEROUT) shows in the physics: a floating
    // body's heave excitation tends to its restoring coefficient C33 in long waves, and to zero in short ones.
    if (grid.omega.size() > 1) {
        for (int b = 0; b < nb; ++b) {
            const int m = 6 * b + 2;
            const double c33 = hydrostatics.cbar(m, m);
            if (!(c33 > 0)) continue;
            const auto ratio = [&](std::size_t k) {
                return std::abs(excitation.blocks[grid.excitationBlock[k]].xbar[grid.headingIndex[0]](m)) / c33;
            };
            const double lowEnd = ratio(0), highEnd = ratio(grid.omega.size() - 1);
            if (std::abs(lowEnd - 1) > 0.5 && std::abs(highEnd - 1) < std::abs(lowEnd - 1))
                warn("the heave excitation of body " + std::to_string(b + 1) + " is " + num(lowEnd) + " C33 at the "
                     "lowest frequency and " + num(highEnd) + " C33 at the highest, where long waves give 1: is the "
                     "first column really the " + column.name() + " (" + column.source() + ")? Set IPEROUT in " + p +
                     ".cfg");
        }
    }

    std::string files = "(" + quoted(f1.name()) + " " + quoted(f3.name()) + " " + quoted(fh.name());
    if (ffrc) files += " " + quoted(ffrc->name());
    if (fmmx) files += " " + quoted(fmmx->name());
    if (fout) files += " " + quoted(fout->name());
    files += ")";
    std::vector<std::string> metadata = {
        "program WAMIT",
        "files " + files,
        "rho " + exactNumber(s.rho),
        "g " + exactNumber(s.g),
        "ulen " + exactNumber(s.ulen),
        "firstColumn " + quoted(std::string(column.name()) + ", " + column.source()),
        "timeConvention \"exp(+i omega t)\"",
        "conversion " + quoted("non-dimensional to SI (rho, g, ULEN); WAMIT's exp(+i omega t), phases and headings "
                               "are oFreq's: no conversion"),
    };
    if (fout) metadata.push_back("waterDepth " + (out.depth ? exactNumber(*out.depth) : std::string("infinite")));
    if (!skipped.empty()) metadata.push_back("skipped " + quoted(skipped));
    checkFiniteInSI(f1, radiation, f3, excitation, fh, hydrostatics, grid, s, layout);
    result.databases = splitIntoBodies(radiation, excitation, hydrostatics, grid, s, layout, metadata);
    for (int b = 0; b < nb; ++b) {
        const HydroDatabase& db = result.databases[static_cast<std::size_t>(b)];
        const Vector3& at = db.referencePoint;
        std::string cross;
        for (const HydroCrossBlock& c : db.crossBody)
            cross += (cross.empty() ? "" : ", ") + c.otherName + (c.stiffness.size() ? " (with stiffness)" : "");
        log << "body " << db.name << ": WAMIT modes " << 6 * b + 1 << "-" << 6 * b + 6 << ", referencePoint ("
            << num(at.x()) << " " << num(at.y()) << " " << num(at.z()) << ")"
            << (!r.referencePoints.empty() ? "" : fout && !out.bodies.empty() ? " (XBODY of the .out)" : " (default)")
            << ", cross-body terms: " << (cross.empty() ? "none" : cross) << '\n';
        if (nb > 1 && static_cast<int>(db.crossBody.size()) < nb - 1)
            log << "  (all-zero cross-body blocks are left out)\n";
    }

    if (fmmx) {
        // The .mmx's matrices, dimensional, in place of form 2's EXMASS (form 1 has no EXDAMP or EXSTIF).
        for (const auto& [what, used, printed] : {std::tuple{"g", s.g, mmx.g}, std::tuple{"ULEN", s.ulen, mmx.ulen}})
            if (printed > 0 && std::abs(used - printed) > 1e-5 * printed)
                warn(std::string(what) + " " + num(used) + " differs from the " + num(printed) + " printed in " +
                     fmmx->name() + ", the run's");
        frc.massName = "the mass matrix";
        frc.mass.value = MatrixX::Zero(n, n);
        frc.mass.rowLines.clear();
        for (int b = 0; b < nb; ++b)
            for (int i = 0; i < 6; ++i) {
                for (int j = 0; j < 6; ++j)
                    frc.mass.value(6 * b + i, 6 * b + j) =
                        mmx.mbar[static_cast<std::size_t>(b)](i, j) * addedMassFactor(s, 6 * b + i + 1, 6 * b + j + 1);
                frc.mass.rowLines.push_back(mmx.matrixLine[static_cast<std::size_t>(b)]);
            }
        frc.cg = mmx.cg;
        frc.cgLine = mmx.matrixLine.front();
    }
    if (massFromOut) {
        massFromOutFile(frc, out, s, nb);
        frc.massName = "the mass matrix (rho VOLX of " + fout->name() + ", VCG and XPRDCT)";
        for (int b = 0; b < nb; ++b)
            log << "  body " << b + 1 << ": mass rho VOLX = " << num(s.rho) << " x "
                << num(out.bodies[static_cast<std::size_t>(b)].volumes->x()) << " (" +
                       outLine(out.bodies[static_cast<std::size_t>(b)].volumesLine) + "), centre of gravity (Xb Yb VCG)\n";
    }
    if (ffrc) {
        MassProperties mp = massPropertiesFromForceControl(fmmx ? *fmmx : *ffrc, frc, layout);
        for (const std::string& note : mp.notes) log << "  " << note << '\n';
        for (const std::string& w : mp.warnings) warn(w);
        for (const import::ImportedBody& b : mp.bodies)
            log << "body " << b.name << ": mass " << num(b.mass) << " kg, centreOfMass (" << num(b.centreOfMass.x())
                << " " << num(b.centreOfMass.y()) << " " << num(b.centreOfMass.z()) << "), " <<
                [&] {
                    std::string f;
                    for (const std::string& x : b.forces) f += (f.empty() ? "" : " ") + x;
                    return f.empty() ? std::string("no forces") : "forces (" + f + ")";
                }()
                << "\n";
        result.bodies = std::move(mp.bodies);
        result.forces = std::move(mp.forces);
    }
    result.header = "Written by wamitToOFreq from " + (ffrc ? ffrc->name() : f1.name()) + " (WAMIT)";
    return result;
}

}  // namespace ofreq::import::wamit
