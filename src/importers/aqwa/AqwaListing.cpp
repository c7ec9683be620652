#include "importers/aqwa/AqwaListing.hpp"

#include <cctype>
#include <cmath>
#include <optional>
#include <string>

#include "core/NumberFormat.hpp"
#include "core/Text.hpp"

namespace ofreq::import::aqwa {
namespace {

constexpr double twoPi = 6.283185307179586;
const char* const rowLabels[6] = {"X", "Y", "Z", "RX", "RY", "RZ"};

// The line without blanks, upper case: AQWA spaces out its titles ("F O R   S T R U C T U R E   1").
std::string collapse(std::string_view s) {
    std::string c;
    for (char ch : s)
        if (ch != ' ' && ch != '\t' && ch != '\r') c += static_cast<char>(std::toupper(static_cast<unsigned char>(ch)));
    return c;
}

bool startsWith(const std::string& s, const char* prefix) {
    return s.rfind(prefix, 0) == 0;
}
bool isBlank(const std::string& c) {
    return c.empty();
}
bool isDashes(const std::string& c) {
    return !c.empty() && c.find_first_not_of('-') == std::string::npos;
}
// Fortran carriage control: a "1" alone in the first column starts a new page (a new section).
bool isPageBreak(const std::string& c) {
    return c == "1";
}

std::string num(double x) {
    return formatNumber(x, 8);
}


bool isNumber(std::string_view field) {
    double v;
    return parseNumber(field, v);
}

// The number after the '=' of a "NAME . . . . = value" line.
double valueAfterEquals(const TextFile& f, std::size_t i, const std::string& what) {
    const std::string_view l = f.line(i);
    const auto eq = l.find('=');
    if (eq == std::string_view::npos) f.fail(i, "found no '=', expected '" + what + " . . . = value'");
    const auto fs = splitFields(l.substr(eq + 1));
    if (fs.empty()) f.fail(i, "found nothing after '=', expected the " + what);
    return f.finiteField(i, fs[0], 0, what);
}

// Six rows labelled X Y Z RX RY RZ after line `from` (blank, dashed and column-header lines are skipped).
std::size_t readMatrix6(const TextFile& f, std::size_t from, const std::string& what, Matrix6& m) {
    int row = 0;
    std::size_t i = from + 1;
    for (; i < f.lines() && row < 6; ++i) {
        const std::string c = collapse(f.line(i));
        if (isBlank(c) || isDashes(c) || c == "XYZRXRYRZ") continue;
        const auto fs = f.fields(i);
        if (isPageBreak(c) || fs[0] != rowLabels[row])
            f.fail(i, "found '" + quoteInput(fs[0]) + "', expected row " + rowLabels[row] + " of the " + what +
                          " (rows X Y Z RX RY RZ, six numbers each)");
        if (fs.size() != 7)
            f.fail(i, "found " + std::to_string(fs.size() - 1) + " numbers in row " + rowLabels[row] +
                          ", expected 6 (" + what + ")");
        for (int j = 0; j < 6; ++j) m(row, j) = f.finiteField(i, fs[j + 1], j + 1, what);
        ++row;
    }
    if (row < 6)
        f.fail(f.lines() - 1,
               std::string("found the end of the file, expected row ") + rowLabels[row] + " of the " + what);
    return i - 1;
}

// MASS AND INERTIA PROPERTIES OF STRUCTURE n: total mass, centre of gravity, inertia matrix.
std::size_t readMass(const TextFile& f, std::size_t title, AqwaListing& out) {
    bool haveMass = false, haveCog = false, haveInertia = false;
    std::size_t i = title + 1;
    for (; i < f.lines(); ++i) {
        const std::string c = collapse(f.line(i));
        if (isPageBreak(c)) break;
        const auto fs = f.fields(i);
        if (startsWith(c, "TOTAL")) {
            std::vector<std::string_view> nums;
            for (auto fld : fs)
                if (isNumber(fld)) nums.push_back(fld);
            if (nums.size() < 2)
                f.fail(i, "found no mass in the TOTAL line, expected 'T O T A L  count  mass  weight'");
            out.mass = f.finiteField(i, nums[nums.size() - 2], fs.size() - 2, "total mass");
            haveMass = true;
        } else if (startsWith(c, "CENTREOFGRAVITY")) {
            if (fs.size() < 6)
                f.fail(i, "found " + std::to_string(fs.size() - 3) + " coordinates, expected x y z of the CoG");
            for (int k = 0; k < 3; ++k)
                out.centreOfGravity[k] =
                    f.finiteField(i, fs[fs.size() - 3 + k], fs.size() - 3 + k, "centre of gravity");
            haveCog = true;
        } else if (startsWith(c, "INERTIAMATRIX")) {
            int row = 0;
            for (std::size_t j = i; j < f.lines() && row < 3; ++j) {
                const auto rf = f.fields(j);
                if (rf.empty()) continue;
                if (rf.size() < 3)
                    f.fail(j, "found " + std::to_string(rf.size()) + " fields, expected a row of 3 inertias");
                for (int k = 0; k < 3; ++k)
                    out.inertia(row, k) = f.finiteField(j, rf[rf.size() - 3 + k], rf.size() - 3 + k, "inertia matrix");
                ++row;
                i = j;
            }
            if (row < 3) f.fail(f.lines() - 1, "found the end of the file, expected the 3 rows of the inertia matrix");
            haveInertia = true;
        }
    }
    if (!haveMass || !haveCog || !haveInertia)
        f.fail(i < f.lines() ? i : f.lines() - 1,
               std::string("found the end of the mass and inertia properties, expected their ") +
                   (!haveMass  ? "T O T A L mass"
                    : !haveCog ? "CENTRE OF GRAVITY"
                               : "INERTIA MATRIX") +
                   " line");
    return i;
}

// WAVE FREQUENCIES/PERIODS AND DIRECTIONS: one row per frequency (..., number, rad/s, Hz, s, ...), then
// "DIRECTIONS 1 2 ..." and the directions in degrees.
std::size_t readGrid(const TextFile& f, std::size_t title, AqwaListing& out) {
    std::size_t i = title + 1;
    int row = 0;
    for (; i < f.lines(); ++i) {
        const std::string c = collapse(f.line(i));
        if (isPageBreak(c) || startsWith(c, "DIRECTIONS")) break;
        const auto fs = f.fields(i);
        if (fs.empty() || !isNumber(fs[0])) continue;  // headers and rules
        ++row;
        // Find "row omega f T" with f = omega / 2 pi and T = 2 pi / omega to the printed precision.
        std::optional<double> omega;
        for (std::size_t j = 0; j + 3 < fs.size() && !omega; ++j) {
            double n, w, hz, t;
            if (!parseNumber(fs[j], n) || n != row || !parseNumber(fs[j + 1], w) || !parseNumber(fs[j + 2], hz) ||
                !parseNumber(fs[j + 3], t))
                continue;
            if (std::isfinite(w) && w > 0 && std::abs(hz - w / twoPi) <= 1e-5 + 1e-3 * hz &&
                std::abs(t - twoPi / w) <= 0.01 + 2e-3 * t)
                omega = w;
        }
        if (!omega)
            f.fail(i, "found '" + quoteInput(f.line(i)) + "', expected frequency row " + std::to_string(row) +
                          ": number, frequency (rad/s), frequency (Hz), period (s)");
        out.frequencies.push_back(*omega);
        out.frequencyLines.push_back(static_cast<int>(i) + 1);
    }
    if (out.frequencies.empty())
        f.fail(i < f.lines() ? i : f.lines() - 1, "found no frequency rows, expected one row per wave frequency");
    if (i >= f.lines()) f.fail(f.lines() - 1, "found the end of the file, expected the DIRECTIONS of the wave grid");
    // Directions: indices on the DIRECTIONS line(s), values on the numeric lines that follow, up to the page end.
    std::vector<double> index;
    for (; i < f.lines(); ++i) {
        const std::string c = collapse(f.line(i));
        if (isPageBreak(c)) break;
        const auto fs = f.fields(i);
        if (fs.empty() || isDashes(c)) continue;
        if (startsWith(c, "DIRECTIONS")) {
            for (std::size_t k = 1; k < fs.size(); ++k)
                index.push_back(f.finiteField(i, fs[k], k, "direction number"));
            continue;
        }
        if (!isNumber(fs[0])) continue;
        if (out.directions.empty()) out.directionsLine = static_cast<int>(i) + 1;
        for (std::size_t k = 0; k < fs.size(); ++k)
            out.directions.push_back(f.finiteField(i, fs[k], k, "direction (degrees)"));
    }
    if (out.directions.empty() || out.directions.size() != index.size())
        f.fail(i < f.lines() ? i : f.lines() - 1, "found " + std::to_string(out.directions.size()) +
                                                      " directions, expected " + std::to_string(index.size()) +
                                                      " (one per number on the DIRECTIONS line)");
    return i;
}

// FROUDE KRYLOV + DIFFRACTION FORCES-VARIATION WITH WAVE PERIOD/FREQUENCY: per direction, one row per frequency:
// period, frequency, [direction on the first row], then amplitude and phase of X Y Z RX RY RZ.
std::size_t readExcitation(const TextFile& f, std::size_t title, AqwaListing& out) {
    const std::size_t nf = out.frequencies.size(), nd = out.directions.size();
    if (nf == 0)
        f.fail(title,
               "found the excitation table before the WAVE FREQUENCIES/PERIODS AND DIRECTIONS table, expected "
               "the grid first");
    out.excitationAmplitude.assign(nd, std::vector<std::array<double, 6>>(nf));
    out.excitationPhase = out.excitationAmplitude;
    int block = -1;
    std::size_t rowInBlock = 0;
    std::size_t i = title + 1;
    const std::string what = "total excitation";
    auto closeBlock = [&](std::size_t at) {
        if (block >= 0 && rowInBlock != nf)
            f.fail(at, "found " + std::to_string(rowInBlock) + " rows for direction " + num(out.directions[block]) +
                           ", expected " + std::to_string(nf) + " (one per frequency)");
    };
    for (; i < f.lines(); ++i) {
        const std::string c = collapse(f.line(i));
        if (isPageBreak(c)) break;
        const auto fs = f.fields(i);
        if (fs.empty() || !isNumber(fs[0])) continue;
        std::size_t first = 2;
        if (fs.size() == 15) {
            closeBlock(i);
            ++block;
            rowInBlock = 0;
            if (block >= static_cast<int>(nd))
                f.fail(i, "found a direction block beyond the " + std::to_string(nd) +
                              " directions of the grid, expected " + std::to_string(nd) + " blocks");
            const double dir = f.finiteField(i, fs[2], 2, "direction (degrees)");
            if (std::abs(dir - out.directions[block]) > 0.006)
                f.fail(i, "found direction " + num(dir) + ", expected " + num(out.directions[block]) +
                              " (the directions in the order of the grid)");
            first = 3;
        } else if (fs.size() != 14) {
            f.fail(i, "found " + std::to_string(fs.size()) +
                          " fields, expected 15 (period, frequency, direction and "
                          "6 amplitude/phase pairs) or 14 (without the direction)");
        } else if (block < 0) {
            f.fail(i, "found a row without a direction, expected the first row of a direction block (15 fields)");
        }
        if (rowInBlock >= nf)
            f.fail(i, "found more than " + std::to_string(nf) + " rows for direction " + num(out.directions[block]) +
                          ", expected one per frequency");
        const double w = f.finiteField(i, fs[1], 1, "frequency (rad/s)");
        if (std::abs(w - out.frequencies[rowInBlock]) > 6e-4 + 1e-4 * std::abs(w))
            f.fail(i, "found frequency " + num(w) + ", expected " + num(out.frequencies[rowInBlock]) +
                          " (the frequencies in the order of the grid)");
        for (int k = 0; k < 6; ++k) {
            const double a = f.finiteField(i, fs[first + 2 * k], first + 2 * k, what + " amplitude");
            const double p = f.finiteField(i, fs[first + 2 * k + 1], first + 2 * k + 1, what + " phase (degrees)");
            if (a < 0) f.fail(i, "found the negative amplitude " + num(a) + ", expected an amplitude >= 0");
            out.excitationAmplitude[block][rowInBlock][k] = a;
            out.excitationPhase[block][rowInBlock][k] = p;
        }
        ++rowInBlock;
    }
    const std::size_t last = i < f.lines() ? i : f.lines() - 1;
    closeBlock(last);
    if (block + 1 != static_cast<int>(nd))
        f.fail(last, "found " + std::to_string(block + 1) + " direction blocks, expected " + std::to_string(nd) +
                         " (one per direction of the grid)");
    return i;
}

}  // namespace

AqwaListing readAqwaListing(const TextFile& f) {
    AqwaListing out;
    if (f.lines() == 0) throw InputError({f.name(), 0, 0, ""}, "found an empty file, expected an AQWA-LINE listing");
    bool haveDepth = false, haveRho = false, haveG = false, haveMass = false, haveGrid = false, haveStiffness = false,
         haveExcitation = false;
    // The frequency of the HYDRODYNAMIC PARAMETERS page being read ("WAVE PERIOD = .. WAVE FREQUENCY = .."), whose
    // ADDED MASS and DAMPING matrices follow; none on the low/high frequency pages, which are not read.
    bool onPage = false;
    double pageFrequency = 0;
    std::size_t pageLine = 0;
    bool pageHasAddedMass = false, pageHasDamping = false;
    for (std::size_t i = 0; i < f.lines(); ++i) {
        const std::string c = collapse(f.line(i));
        if (c.empty()) continue;
        if (isPageBreak(c)) onPage = false;
        for (const char* key : {"FORSTRUCTURE", "OFSTRUCTURE"}) {
            const auto at = c.find(key);
            if (at == std::string::npos) continue;
            std::size_t k = at + std::char_traits<char>::length(key), e = k;
            while (e < c.size() && std::isdigit(static_cast<unsigned char>(c[e]))) ++e;
            if (e > k && c.substr(k, e - k) != "1")
                f.fail(i, "found structure " + c.substr(k, e - k) +
                              ", expected a listing of one structure (aqwaToOFreq reads structure 1 only)");
        }
        if (startsWith(c, "WATERDEPTH")) {
            out.waterDepth = valueAfterEquals(f, i, "water depth");
            haveDepth = true;
        } else if (startsWith(c, "DENSITYOFWATER")) {
            out.rho = valueAfterEquals(f, i, "density of water");
            haveRho = true;
        } else if (startsWith(c, "ACCELERATIONDUETOGRAVITY")) {
            out.g = valueAfterEquals(f, i, "acceleration due to gravity");
            haveG = true;
        } else if (c.find("MASSANDINERTIAPROPERTIESOFSTRUCTURE") != std::string::npos && !haveMass) {
            i = readMass(f, i, out);
            haveMass = true;
        } else if (c.find("WAVEFREQUENCIES/PERIODSANDDIRECTIONS") != std::string::npos && !haveGrid) {
            i = readGrid(f, i, out);
            haveGrid = true;
        } else if (c == "STIFFNESSMATRIX" && !haveStiffness) {
            i = readMatrix6(f, i, "stiffness matrix", out.stiffness);
            haveStiffness = true;
        } else if (c.find("WAVEFREQUENCY=") != std::string::npos) {
            onPage = false;
            if (c.find("WAVEPERIOD=") != std::string::npos) {
                const std::string_view l = f.line(i);
                const auto at = l.find("FREQUENCY");
                const auto eq = l.find('=', at);
                const auto fs = splitFields(l.substr(eq + 1));
                if (fs.empty()) f.fail(i, "found nothing after 'WAVE FREQUENCY =', expected a frequency in rad/s");
                pageFrequency = f.finiteField(i, fs[0], 0, "wave frequency (rad/s)");
                onPage = true;
                pageLine = i;
                pageHasAddedMass = pageHasDamping = false;
            }
        } else if ((c == "ADDEDMASS" || c == "DAMPING") && onPage) {
            const bool am = c == "ADDEDMASS";
            bool& have = am ? pageHasAddedMass : pageHasDamping;
            if (have)
                f.fail(i, "found a second " + std::string(am ? "ADDED MASS" : "DAMPING") +
                              " matrix, expected one per frequency");
            std::vector<Matrix6>& series = am ? out.addedMass : out.damping;
            const std::size_t k = series.size();
            if (!haveGrid)
                f.fail(i,
                       "found hydrodynamic parameters before the WAVE FREQUENCIES/PERIODS AND DIRECTIONS table, "
                       "expected the grid first");
            if (k >= out.frequencies.size())
                f.fail(pageLine, "found a hydrodynamic parameters page for frequency " + num(pageFrequency) +
                                     " beyond the " + std::to_string(out.frequencies.size()) +
                                     " frequencies of the grid");
            if (std::abs(pageFrequency - out.frequencies[k]) > 6e-5 + 1e-4 * out.frequencies[k])
                f.fail(pageLine, "found wave frequency " + num(pageFrequency) + ", expected " +
                                     num(out.frequencies[k]) + " (frequency " + std::to_string(k + 1) +
                                     " of the grid)");
            Matrix6 m;
            i = readMatrix6(
                f, i, std::string(am ? "added mass" : "damping") + " matrix at " + num(out.frequencies[k]) + " rad/s",
                m);
            series.push_back(m);
            have = true;
        } else if (c == "FROUDEKRYLOV+DIFFRACTIONFORCES-VARIATIONWITHWAVEPERIOD/FREQUENCY" && !haveExcitation) {
            i = readExcitation(f, i, out) - 1;
            haveExcitation = true;
        }
    }
    const SourceLocation file{f.name(), 0, 0, ""};
    auto missing = [&](bool have, const std::string& what) {
        if (!have)
            throw InputError(file, "found no " + what + " in the listing, expected an AQWA-LINE listing with it");
    };
    missing(haveDepth, "WATER DEPTH (GLOBAL PARAMETERS)");
    missing(haveRho, "DENSITY OF WATER (GLOBAL PARAMETERS)");
    missing(haveG, "ACCELERATION DUE TO GRAVITY (GLOBAL PARAMETERS)");
    missing(haveMass, "MASS AND INERTIA PROPERTIES section");
    missing(haveGrid, "WAVE FREQUENCIES/PERIODS AND DIRECTIONS table");
    missing(haveStiffness, "STIFFNESS MATRIX (HYDRODYNAMIC PARAMETERS)");
    missing(haveExcitation, "FROUDE KRYLOV + DIFFRACTION FORCES-VARIATION WITH WAVE PERIOD/FREQUENCY table");
    const std::size_t nf = out.frequencies.size();
    if (out.addedMass.size() != nf || out.damping.size() != nf)
        throw InputError(file, "found " + std::to_string(out.addedMass.size()) + " ADDED MASS and " +
                                   std::to_string(out.damping.size()) + " DAMPING matrices, expected " +
                                   std::to_string(nf) + " of each (one per frequency of the grid)");
    return out;
}

}  // namespace ofreq::import::aqwa
