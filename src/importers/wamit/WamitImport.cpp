#include "importers/wamit/WamitImport.hpp"

#include <cmath>
#include <filesystem>
#include <memory>
#include <sstream>
#include <tuple>

#include "core/NumberFormat.hpp"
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
bool contradicts(double option, double printed) {
    return std::abs(option - printed) > 1e-5 * std::abs(printed);
}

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

void warn(std::ostream& log, const std::string& w) {
    log << "warning: " << w << '\n';
}

// --- read: the numeric files, the run log, the Force Control File (and its .mmx)

struct NumericFiles {
    std::unique_ptr<TextFile> f1, f3, fh;  // PREFIX.1, PREFIX.3 (or .2), PREFIX.hst
    bool diffraction = true;               // .3 rather than the Haskind .2
    RadiationData radiation;
    ExcitationData excitation;
    HydrostaticData hydrostatics;
};

// Non-dimensional data first: the mode count (bodies) comes from PREFIX.1.
NumericFiles readNumericFiles(const std::string& p, const FrequencyColumn& column, int expectedModes,
                              const std::string& bodiesOption, std::ostream& log) {
    NumericFiles d;
    d.f1 = required(p + ".1", "WAMIT's added mass and damping output (PREFIX.1)");
    d.radiation = readRadiationFile(*d.f1, column, expectedModes, bodiesOption);
    const int n = d.radiation.modes;
    const std::string modesSource = "the " + std::to_string(n) + " modes of " + d.f1->name();
    const std::string columns = std::string(column.name()) + "s";
    log << "read " << d.f1->name() << ": " << headerText(d.radiation.headerLines) << ", " << n << " modes (NBODY "
        << n / 6 << "), " << plural(d.radiation.blocks.size(), column.name(), columns.c_str()) << ", "
        << d.radiation.pairs << " mode pairs each\n";
    d.diffraction = present(p + ".3");
    if (!d.diffraction && !present(p + ".2"))
        throw InputError({p + ".3", 0, 0, ""}, "found neither " + p + ".3 nor " + p +
                                                   ".2, expected WAMIT's "
                                                   "excitation output (diffraction PREFIX.3 or Haskind PREFIX.2)");
    d.f3 = required(p + (d.diffraction ? ".3" : ".2"), "WAMIT's excitation output");
    d.excitation = readExcitationFile(*d.f3, column, n, modesSource);
    log << "read " << d.f3->name() << ": " << headerText(d.excitation.headerLines) << ", "
        << plural(d.excitation.blocks.size(), column.name(), columns.c_str()) << ", "
        << plural(d.excitation.headings.size(), "heading", "headings") << ", " << n << " modes ("
        << (d.diffraction ? "diffraction" : "Haskind") << " excitation)\n";
    if (d.excitation.skippedLimitRows)
        log << "  skipped " << d.excitation.skippedLimitRows << " rows with " << column.name() << " <= 0\n";
    d.fh = required(p + ".hst", "WAMIT's hydrostatic restoring output (PREFIX.hst)");
    d.hydrostatics = readHydrostaticFile(*d.fh, n, modesSource);
    log << "read " << d.fh->name() << ": " << headerText(d.hydrostatics.headerLines) << ", " << n * n
        << " restoring coefficients\n";
    return d;
}

// The run log PREFIX.out (or -out): g, ULEN, depth, density, the bodies' origins and volumes.
struct RunLog {
    std::unique_ptr<TextFile> file;  // null: no .out
    OutFileData out;
    std::string line(std::size_t l) const { return file->name() + " line " + std::to_string(l + 1); }
    bool hasBodies() const { return file && !out.bodies.empty(); }
};

RunLog readRunLog(const WamitOptions& o, const std::string& p, int nb, const std::string& f1, std::ostream& log) {
    RunLog rl;
    std::error_code ec;
    const std::string path = o.out.empty() ? p + ".out" : o.out;
    if (o.out.empty() && !fs::is_regular_file(path, ec)) return rl;
    rl.file = required(path, "WAMIT's run log (-out FILE)");
    const OutFileData& out = rl.out = readOutFile(*rl.file);
    if (!out.bodies.empty() && static_cast<int>(out.bodies.size()) != nb)
        rl.file->fail(out.bodies.back().line,
                      "found " + plural(out.bodies.size(), "body (XBODY line)", "bodies (XBODY lines)") +
                          ", expected NBODY " + std::to_string(nb) + " from " + f1 +
                          ": is this the log of the same run?");
    log << "read " << rl.file->name() << ": g " << num(out.g) << " m/s^2, ULEN " << num(out.ulen) << " m, water depth "
        << (out.depth ? num(*out.depth) + " m" : std::string("infinite"))
        << (out.rho ? ", density " + num(*out.rho) + " kg/m^3" : std::string()) << ", "
        << plural(out.bodies.size(), "body", "bodies") << " (XBODY, volumes)\n";
    for (std::size_t b = 0; b < out.bodies.size(); ++b)
        if (out.bodies[b].phibody != 0)
            warn(log, rl.file->name() + ":" + std::to_string(out.bodies[b].line + 1) + ": body " +
                          std::to_string(b + 1) + " has PHIBODY " + num(out.bodies[b].phibody) +
                          " degrees: its modes are about its rotated axes, and oFreq takes them as the global axes");
    return rl;
}

// The Force Control File, whose RHO is the run's density; in form 1 the mass (rho times the displaced volume) is
// in the .mmx file WAMIT wrote next to it, else from the run log's volumes.
struct ForceControlFiles {
    std::unique_ptr<TextFile> frcFile, mmxFile;
    ForceControl frc;
    MassMatrixData mmx;
    bool massFromOut = false;
};

void readMassMatrixBeside(ForceControlFiles& fc, const WamitOptions& o, int nb, const RunLog& rl, std::ostream& log) {
    const std::string path = fs::path(o.frc).replace_extension(".mmx").string();
    bool volumes = rl.hasBodies();
    for (const OutBody& ob : rl.out.bodies) volumes = volumes && ob.volumes && ob.buoyancy;
    fc.massFromOut = !present(path) && volumes;
    if (fc.massFromOut) return;
    if (!present(path))
        fc.frcFile->fail(fc.frc.rhoLine,
                         "found alternative form 1 (" + fc.frc.formSource +
                             "), whose mass is rho "
                             "times the displaced volume, expected " +
                             path +
                             ", where WAMIT writes the "
                             "mass matrix it used (copy it next to the .frc), or the run's .out with the "
                             "volumes (-out FILE), or alternative form 2 (IALTFRC=2)");
    fc.mmxFile = required(path, "WAMIT's mass matrix output");
    fc.mmx = readMassMatrixFile(*fc.mmxFile, nb);
    log << "read " << fc.mmxFile->name() << ": the normalized mass matrix and centre of gravity of "
        << plural(static_cast<std::size_t>(nb), "body", "bodies") << "\n";
}

ForceControlFiles readForceControl(const WamitOptions& o, int nb, const RunConfig& config, const RunLog& rl,
                                   std::ostream& log) {
    ForceControlFiles fc;
    if (o.frc.empty()) return fc;
    fc.frcFile = required(o.frc, "the Force Control File of -frc");
    const ForceControl& frc = fc.frc = readForceControlFile(*fc.frcFile, nb, config);
    if (frc.form == 2)
        log << "read " << fc.frcFile->name() << ": alternative form 2 (" << frc.formSource << "), RHO " << num(frc.rho)
            << (frc.mass.value.size() ? ", EXMASS" : "") << (frc.damping.value.size() ? ", EXDAMP" : "")
            << (frc.stiffness.value.size() ? ", EXSTIF" : "") << "\n";
    else
        log << "read " << fc.frcFile->name() << ": alternative form 1 (" << frc.formSource << "), VCG and radii of "
            << "gyration of " << plural(frc.vcg.size(), "body", "bodies") << ", no external matrices\n";
    if (frc.form == 1) readMassMatrixBeside(fc, o, nb, rl, log);
    return fc;
}

// --- check: the bodies and their points, the scales, the grid

BodyLayout bodyLayout(const ImportRequest& r, int nb, const std::string& f1, const RunLog& rl, std::ostream& log) {
    BodyLayout layout;
    layout.names = r.bodies;
    if (layout.names.empty())
        for (int b = 0; b < nb; ++b) layout.names.push_back("body" + std::to_string(b + 1));
    layout.referencePoints = referencePointsByBody(r.referencePoints, layout.names);
    if (!layout.referencePoints.empty() && static_cast<int>(layout.referencePoints.size()) != nb)
        throw InputError({"", 0, 0, "-referencePoint"}, "found " + std::to_string(layout.referencePoints.size()) +
                                                            " points, expected one per body (NBODY " +
                                                            std::to_string(nb) + " from " + f1 + ")");
    if (rl.hasBodies()) {
        for (int b = 0; b < nb && !layout.referencePoints.empty(); ++b) {
            const Vector3& given = layout.referencePoints[static_cast<std::size_t>(b)];
            const OutBody& ob = rl.out.bodies[static_cast<std::size_t>(b)];
            if ((given - ob.xbody).norm() > 1e-4 * std::max(1.0, ob.xbody.norm()))
                warn(log, "-referencePoint: body " + std::to_string(b + 1) + " at (" + num(given.x()) + " " +
                              num(given.y()) + " " + num(given.z()) + ") differs from its XBODY (" + num(ob.xbody.x()) +
                              " " + num(ob.xbody.y()) + " " + num(ob.xbody.z()) + ") in " + rl.line(ob.line) +
                              ", the origin WAMIT's modes are about");
        }
        if (layout.referencePoints.empty())
            for (const OutBody& ob : rl.out.bodies) layout.referencePoints.push_back(ob.xbody);
    }
    if (layout.referencePoints.empty()) {
        layout.referencePoints.assign(static_cast<std::size_t>(nb), Vector3::Zero());
        if (nb > 1)
            warn(log,
                 "no -referencePoint: every body's referencePoint is (0 0 0), but WAMIT's modes are about each "
                 "body's XBODY origin (in the .pot file), which the numeric files do not carry");
    }
    return layout;
}

// rho: -rho, else RHO of a form-2 .frc, else the run log's, else the default; said where it came from.
std::string density(Scales& s, const ImportRequest& r, const ForceControlFiles& fc, const RunLog& rl,
                    std::ostream& log) {
    std::string from = "default";
    const bool form2 = fc.frcFile && fc.frc.form == 2;
    if (r.rho) {
        s.rho = *r.rho;
        from = "-rho";
        if (form2 && fc.frc.rho != s.rho)
            warn(log, "-rho " + num(s.rho) + " differs from RHO " + num(fc.frc.rho) + " of " + fc.frcFile->name() +
                          ", the density of its dimensional mass matrix");
    } else if (form2) {
        s.rho = fc.frc.rho;
        from = "RHO of " + fc.frcFile->name();
    } else if (rl.file && rl.out.rho) {
        s.rho = *rl.out.rho;
        from = rl.line(rl.out.rhoLine);
    }
    if (rl.file && rl.out.rho && contradicts(s.rho, *rl.out.rho))
        warn(log, (r.rho ? "-rho " : "RHO ") + num(s.rho) + (r.rho ? "" : " of " + fc.frcFile->name()) +
                      " differs from the water density " + num(*rl.out.rho) + " printed in " + rl.line(rl.out.rhoLine) +
                      ", the run's");
    return from;
}

Scales scales(const ImportRequest& r, const WamitOptions& o, const ForceControlFiles& fc, const RunLog& rl,
              std::ostream& log) {
    Scales s;
    const std::string rhoFrom = density(s, r, fc, rl, log);
    std::string gFrom = r.g ? "-g" : "default: WAMIT's", ulenFrom = o.ulen ? "-ulen" : "default";
    if (r.g) s.g = *r.g;
    if (o.ulen) s.ulen = *o.ulen;
    if (rl.file) {
        const OutFileData& out = rl.out;
        if (!r.g) s.g = out.g, gFrom = rl.line(out.gLine);
        if (!o.ulen) s.ulen = out.ulen, ulenFrom = rl.line(out.gLine);
        if (r.g && contradicts(*r.g, out.g))
            warn(log, "-g " + num(*r.g) + " differs from the gravity " + num(out.g) + " printed in " +
                          rl.line(out.gLine) + ", the run's");
        if (o.ulen && contradicts(*o.ulen, out.ulen))
            warn(log, "-ulen " + num(*o.ulen) + " differs from the length scale " + num(out.ulen) + " printed in " +
                          rl.line(out.gLine) + ", the run's");
    }
    log << "rho " << num(s.rho) << " kg/m^3 (" << rhoFrom << "), g " << num(s.g) << " m/s^2 (" << gFrom << "), ULEN "
        << num(s.ulen) << " m (" << ulenFrom << ")"
        << (rl.file ? std::string() : "; no .out file: give -g and -ulen when the run used other values") << "\n";
    return s;
}

// The zero- and infinite-frequency rows used, and the grid; returns the limit rows skipped ("" for none).
std::string logGrid(const NumericFiles& d, const FrequencyColumn& column, const FrequencyGrid& grid,
                    std::ostream& log) {
    std::string skipped;
    for (const RadiationBlock& b : d.radiation.limits) {
        const auto at = static_cast<int>(&b - d.radiation.limits.data());
        const std::string rows = columnValueText(column, b.columnText) + " (" + d.f1->name() + " line " +
                                 std::to_string(b.firstLine + 1) + ")";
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
    return skipped;
}

// A first column read the wrong way round (a missing or wrong IPEROUT) shows in the physics: a floating body's
// heave excitation tends to its restoring coefficient C33 in long waves, and to zero in short ones.
void checkHeaveExcitation(const NumericFiles& d, const FrequencyColumn& column, const FrequencyGrid& grid,
                          const std::string& p, std::ostream& log) {
    if (grid.omega.size() < 2) return;
    for (int b = 0; b < d.radiation.modes / 6; ++b) {
        const int m = 6 * b + 2;
        const double c33 = d.hydrostatics.cbar(m, m);
        if (!(c33 > 0)) continue;
        const auto ratio = [&](std::size_t k) {
            return std::abs(d.excitation.blocks[grid.excitationBlock[k]].xbar[grid.headingIndex[0]](m)) / c33;
        };
        const double lowEnd = ratio(0), highEnd = ratio(grid.omega.size() - 1);
        if (std::abs(lowEnd - 1) > 0.5 && std::abs(highEnd - 1) < std::abs(lowEnd - 1))
            warn(log, "the heave excitation of body " + std::to_string(b + 1) + " is " + num(lowEnd) +
                          " C33 at the lowest frequency and " + num(highEnd) +
                          " C33 at the highest, where long waves "
                          "give 1: is the first column really the " +
                          column.name() + " (" + column.source() + ")? Set IPEROUT in " + p + ".cfg");
    }
}

// --- convert: the databases, and the bodies and forces of the Force Control File

std::vector<std::string> metadata(const NumericFiles& d, const ForceControlFiles& fc, const RunLog& rl, const Scales& s,
                                  const FrequencyColumn& column, const std::string& skipped) {
    std::string files = "(" + quoted(d.f1->name()) + " " + quoted(d.f3->name()) + " " + quoted(d.fh->name());
    if (fc.frcFile) files += " " + quoted(fc.frcFile->name());
    if (fc.mmxFile) files += " " + quoted(fc.mmxFile->name());
    if (rl.file) files += " " + quoted(rl.file->name());
    files += ")";
    std::vector<std::string> m = {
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
    if (rl.file) m.push_back("waterDepth " + (rl.out.depth ? exactNumber(*rl.out.depth) : std::string("infinite")));
    if (!skipped.empty()) m.push_back("skipped " + quoted(skipped));
    return m;
}

void logDatabases(const std::vector<HydroDatabase>& databases, bool pointsGiven, const RunLog& rl, std::ostream& log) {
    const int nb = static_cast<int>(databases.size());
    for (int b = 0; b < nb; ++b) {
        const HydroDatabase& db = databases[static_cast<std::size_t>(b)];
        const Vector3& at = db.referencePoint;
        std::string cross;
        for (const HydroCrossBlock& c : db.crossBody)
            cross += (cross.empty() ? "" : ", ") + c.otherName + (c.stiffness.size() ? " (with stiffness)" : "");
        log << "body " << db.name << ": WAMIT modes " << 6 * b + 1 << "-" << 6 * b + 6 << ", referencePoint ("
            << num(at.x()) << " " << num(at.y()) << " " << num(at.z()) << ")"
            << (pointsGiven      ? ""
                : rl.hasBodies() ? " (XBODY of the .out)"
                                 : " (default)")
            << ", cross-body terms: " << (cross.empty() ? "none" : cross) << '\n';
        if (nb > 1 && static_cast<int>(db.crossBody.size()) < nb - 1)
            log << "  (all-zero cross-body blocks are left out)\n";
    }
}

// The .mmx's matrices, dimensional, in place of form 2's EXMASS (form 1 has no EXDAMP or EXSTIF); or the mass
// rho VOLX of the run log.
void formOneMass(ForceControlFiles& fc, const RunLog& rl, const Scales& s, int nb, std::ostream& log) {
    ForceControl& frc = fc.frc;
    if (fc.mmxFile) {
        const MassMatrixData& mmx = fc.mmx;
        for (const auto& [what, used, printed] : {std::tuple{"g", s.g, mmx.g}, std::tuple{"ULEN", s.ulen, mmx.ulen}})
            if (printed > 0 && std::abs(used - printed) > 1e-5 * printed)
                warn(log, std::string(what) + " " + num(used) + " differs from the " + num(printed) + " printed in " +
                              fc.mmxFile->name() + ", the run's");
        frc.massName = "the mass matrix";
        frc.mass.value = MatrixX::Zero(6 * nb, 6 * nb);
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
    if (fc.massFromOut) {
        massFromOutFile(frc, rl.out, s, nb);
        frc.massName = "the mass matrix (rho VOLX of " + rl.file->name() + ", VCG and XPRDCT)";
        for (int b = 0; b < nb; ++b)
            log << "  body " << b + 1 << ": mass rho VOLX = " << num(s.rho) << " x "
                << num(rl.out.bodies[static_cast<std::size_t>(b)].volumes->x())
                << " (" + rl.line(rl.out.bodies[static_cast<std::size_t>(b)].volumesLine) +
                       "), centre of gravity (Xb Yb VCG)\n";
    }
}

void addMassProperties(ImportedCase& result, const ForceControlFiles& fc, const BodyLayout& layout, std::ostream& log) {
    MassProperties mp = massPropertiesFromForceControl(fc.mmxFile ? *fc.mmxFile : *fc.frcFile, fc.frc, layout);
    for (const std::string& note : mp.notes) log << "  " << note << '\n';
    for (const std::string& w : mp.warnings) warn(log, w);
    for (const import::ImportedBody& b : mp.bodies) {
        std::string f;
        for (const std::string& x : b.forces) f += (f.empty() ? "" : " ") + x;
        log << "body " << b.name << ": mass " << num(b.mass) << " kg, centreOfMass (" << num(b.centreOfMass.x()) << " "
            << num(b.centreOfMass.y()) << " " << num(b.centreOfMass.z()) << "), "
            << (f.empty() ? std::string("no forces") : "forces (" + f + ")") << "\n";
    }
    result.bodies = std::move(mp.bodies);
    result.forces = std::move(mp.forces);
}

}  // namespace

ImportedCase importWamit(const ImportRequest& r, const WamitOptions& o, Log& notes) {
    ImportedCase result;
    LogLines lines(notes);
    std::ostringstream& log = lines.text;
    const std::string p = r.input;

    // Read.
    const RunConfig config = readRunConfig(fs::path(p), p);
    for (const std::string& f : config.files) log << "read " << f << '\n';
    const FrequencyColumn column = frequencyColumn(config);
    log << "first column of the numeric files: " << column.name()
        << (*column.unit() ? std::string(", ") + column.unit() : "") << " (" << column.source() << ")\n";
    const NumericFiles d = readNumericFiles(p, column, 6 * static_cast<int>(r.bodies.size()), r.bodiesOption, log);
    const int nb = d.radiation.modes / 6;
    const RunLog rl = readRunLog(o, p, nb, d.f1->name(), log);

    // Check.
    const BodyLayout layout = bodyLayout(r, nb, d.f1->name(), rl, log);
    ForceControlFiles fc = readForceControl(o, nb, config, rl, log);
    const Scales s = scales(r, o, fc, rl, log);
    const FrequencyGrid grid = makeFrequencyGrid(*d.f1, d.radiation, *d.f3, d.excitation, column, s);
    const std::string skipped = logGrid(d, column, grid, log);
    checkHeaveExcitation(d, column, grid, p, log);

    // Convert.
    checkFiniteInSI(*d.f1, d.radiation, *d.f3, d.excitation, *d.fh, d.hydrostatics, grid, s, layout);
    result.databases = splitIntoBodies(d.radiation, d.excitation, d.hydrostatics, grid, s, layout,
                                       metadata(d, fc, rl, s, column, skipped));
    logDatabases(result.databases, !r.referencePoints.empty(), rl, log);
    formOneMass(fc, rl, s, nb, log);
    if (fc.frcFile) addMassProperties(result, fc, layout, log);
    result.header = "Written by wamitToOFreq from " + (fc.frcFile ? fc.frcFile->name() : d.f1->name()) + " (WAMIT)";
    return result;
}

}  // namespace ofreq::import::wamit
