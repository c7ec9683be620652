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

// "T O T A L  count  mass  weight": the mass is the last number but one.
void readTotalMass(const TextFile& f, std::size_t i, AqwaListing& out) {
    const auto fs = f.fields(i);
    std::vector<std::string_view> nums;
    for (auto fld : fs)
        if (isNumber(fld)) nums.push_back(fld);
    if (nums.size() < 2) f.fail(i, "found no mass in the TOTAL line, expected 'T O T A L  count  mass  weight'");
    out.mass = f.finiteField(i, nums[nums.size() - 2], fs.size() - 2, "total mass");
}

// "CENTRE OF GRAVITY  x y z": the last three fields.
void readCentreOfGravity(const TextFile& f, std::size_t i, AqwaListing& out) {
    const auto fs = f.fields(i);
    if (fs.size() < 6) f.fail(i, "found " + std::to_string(fs.size() - 3) + " coordinates, expected x y z of the CoG");
    for (int k = 0; k < 3; ++k)
        out.centreOfGravity[k] = f.finiteField(i, fs[fs.size() - 3 + k], fs.size() - 3 + k, "centre of gravity");
}

// "INERTIA MATRIX" and its three rows, the last three fields of each (the first row shares the title's line);
// returns the index of the last row's line.
std::size_t readInertiaMatrix(const TextFile& f, std::size_t i, AqwaListing& out) {
    int row = 0;
    for (std::size_t j = i; j < f.lines() && row < 3; ++j) {
        const auto rf = f.fields(j);
        if (rf.empty()) continue;
        if (rf.size() < 3) f.fail(j, "found " + std::to_string(rf.size()) + " fields, expected a row of 3 inertias");
        for (int k = 0; k < 3; ++k)
            out.inertia(row, k) = f.finiteField(j, rf[rf.size() - 3 + k], rf.size() - 3 + k, "inertia matrix");
        ++row;
        i = j;
    }
    if (row < 3) f.fail(f.lines() - 1, "found the end of the file, expected the 3 rows of the inertia matrix");
    return i;
}

// MASS AND INERTIA PROPERTIES OF STRUCTURE n: total mass, centre of gravity, inertia matrix.
std::size_t readMass(const TextFile& f, std::size_t title, AqwaListing& out) {
    bool haveMass = false, haveCog = false, haveInertia = false;
    std::size_t i = title + 1;
    for (; i < f.lines(); ++i) {
        const std::string c = collapse(f.line(i));
        if (isPageBreak(c)) break;
        if (startsWith(c, "TOTAL")) {
            readTotalMass(f, i, out);
            haveMass = true;
        } else if (startsWith(c, "CENTREOFGRAVITY")) {
            readCentreOfGravity(f, i, out);
            haveCog = true;
        } else if (startsWith(c, "INERTIAMATRIX")) {
            i = readInertiaMatrix(f, i, out);
            haveInertia = true;
        }
    }
    const char* missing = !haveMass ? "T O T A L mass" : !haveCog ? "CENTRE OF GRAVITY" : "INERTIA MATRIX";
    if (!haveMass || !haveCog || !haveInertia)
        f.fail(i < f.lines() ? i : f.lines() - 1,
               std::string("found the end of the mass and inertia properties, expected their ") + missing + " line");
    return i;
}

// The omega of frequency row `row`: the first "row omega f T" in the fields with f = omega / 2 pi and
// T = 2 pi / omega to the printed precision (AQWA prints the row number, then the frequency three ways).
std::optional<double> rowFrequency(const std::vector<std::string_view>& fs, int row) {
    for (std::size_t j = 0; j + 3 < fs.size(); ++j) {
        double n, w, hz, t;
        if (!parseNumber(fs[j], n) || n != row || !parseNumber(fs[j + 1], w)) continue;
        if (!parseNumber(fs[j + 2], hz) || !parseNumber(fs[j + 3], t)) continue;
        const bool hzAgrees = std::abs(hz - w / twoPi) <= 1e-5 + 1e-3 * hz;
        if (std::isfinite(w) && w > 0 && hzAgrees && std::abs(t - twoPi / w) <= 0.01 + 2e-3 * t) return w;
    }
    return std::nullopt;
}

// The frequency rows up to the DIRECTIONS line; returns the index of that line.
std::size_t readFrequencies(const TextFile& f, std::size_t title, AqwaListing& out) {
    std::size_t i = title + 1;
    int row = 0;
    for (; i < f.lines(); ++i) {
        const std::string c = collapse(f.line(i));
        if (isPageBreak(c) || startsWith(c, "DIRECTIONS")) break;
        const auto fs = f.fields(i);
        if (fs.empty() || !isNumber(fs[0])) continue;  // headers and rules
        ++row;
        const std::optional<double> omega = rowFrequency(fs, row);
        if (!omega)
            f.fail(i, "found '" + quoteInput(f.line(i)) + "', expected frequency row " + std::to_string(row) +
                          ": number, frequency (rad/s), frequency (Hz), period (s)");
        out.frequencies.push_back(*omega);
        out.frequencyLines.push_back(static_cast<int>(i) + 1);
    }
    if (out.frequencies.empty())
        f.fail(i < f.lines() ? i : f.lines() - 1, "found no frequency rows, expected one row per wave frequency");
    if (i >= f.lines()) f.fail(f.lines() - 1, "found the end of the file, expected the DIRECTIONS of the wave grid");
    return i;
}

// Directions: indices on the DIRECTIONS line(s), values on the numeric lines that follow, up to the page end.
std::size_t readDirections(const TextFile& f, std::size_t i, AqwaListing& out) {
    std::vector<double> index;
    for (; i < f.lines(); ++i) {
        const std::string c = collapse(f.line(i));
        if (isPageBreak(c)) break;
        const auto fs = f.fields(i);
        if (fs.empty() || isDashes(c)) continue;
        if (startsWith(c, "DIRECTIONS")) {
            for (std::size_t k = 1; k < fs.size(); ++k) index.push_back(f.finiteField(i, fs[k], k, "direction number"));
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

// WAVE FREQUENCIES/PERIODS AND DIRECTIONS: one row per frequency (..., number, rad/s, Hz, s, ...), then
// "DIRECTIONS 1 2 ..." and the directions in degrees.
std::size_t readGrid(const TextFile& f, std::size_t title, AqwaListing& out) {
    return readDirections(f, readFrequencies(f, title, out), out);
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

// "FOR STRUCTURE n" or "OF STRUCTURE n" with n other than 1: a listing of several structures.
void checkOneStructure(const TextFile& f, std::size_t i, const std::string& c) {
    for (const char* key : {"FORSTRUCTURE", "OFSTRUCTURE"}) {
        const auto at = c.find(key);
        if (at == std::string::npos) continue;
        std::size_t k = at + std::char_traits<char>::length(key), e = k;
        while (e < c.size() && std::isdigit(static_cast<unsigned char>(c[e]))) ++e;
        if (e > k && c.substr(k, e - k) != "1")
            f.fail(i, "found structure " + c.substr(k, e - k) +
                          ", expected a listing of one structure (aqwaToOFreq reads structure 1 only)");
    }
}

// Reads the listing's sections in one pass, in whatever order AQWA printed its pages.
class ListingReader {
public:
    ListingReader(const TextFile& f, AqwaListing& out) : f_(f), out_(out) {}

    // The section line i starts (c: the line collapsed), read; returns the index of the section's last line.
    std::size_t readLine(std::size_t i, const std::string& c) {
        if (isPageBreak(c)) onPage_ = false;
        checkOneStructure(f_, i, c);
        for (const Section& s : sections) {
            const bool matches = s.match == Match::prefix     ? startsWith(c, s.text)
                                 : s.match == Match::contains ? c.find(s.text) != std::string::npos
                                                              : c == s.text;
            if (!matches || (s.once && this->*s.have) || (s.onPage && !onPage_)) continue;
            i = (this->*s.read)(i, c);
            this->*s.have = true;
            return i;
        }
        return i;
    }

    void checkComplete() const {
        const SourceLocation file{f_.name(), 0, 0, ""};
        for (const Section& s : sections)
            if (s.required && !(this->*s.have))
                throw InputError(file, "found no " + std::string(s.required) +
                                           " in the listing, expected an AQWA-LINE listing with it");
        const std::size_t nf = out_.frequencies.size();
        if (out_.addedMass.size() != nf || out_.damping.size() != nf)
            throw InputError(file, "found " + std::to_string(out_.addedMass.size()) + " ADDED MASS and " +
                                       std::to_string(out_.damping.size()) + " DAMPING matrices, expected " +
                                       std::to_string(nf) + " of each (one per frequency of the grid)");
    }

private:
    std::size_t readDepth(std::size_t i, const std::string&) {
        out_.waterDepth = valueAfterEquals(f_, i, "water depth");
        return i;
    }
    std::size_t readRho(std::size_t i, const std::string&) {
        out_.rho = valueAfterEquals(f_, i, "density of water");
        return i;
    }
    std::size_t readG(std::size_t i, const std::string&) {
        out_.g = valueAfterEquals(f_, i, "acceleration due to gravity");
        return i;
    }
    std::size_t readMassSection(std::size_t i, const std::string&) { return readMass(f_, i, out_); }
    std::size_t readGridSection(std::size_t i, const std::string&) { return readGrid(f_, i, out_); }
    std::size_t readStiffness(std::size_t i, const std::string&) {
        return readMatrix6(f_, i, "stiffness matrix", out_.stiffness);
    }
    std::size_t readExcitationSection(std::size_t i, const std::string&) { return readExcitation(f_, i, out_) - 1; }

    // "WAVE PERIOD = .. WAVE FREQUENCY = ..": a HYDRODYNAMIC PARAMETERS page, whose ADDED MASS and DAMPING
    // matrices follow; a WAVE FREQUENCY line without WAVE PERIOD (the low/high frequency pages) ends the page.
    std::size_t readPageFrequency(std::size_t i, const std::string& c) {
        onPage_ = false;
        if (c.find("WAVEPERIOD=") == std::string::npos) return i;
        const std::string_view l = f_.line(i);
        const auto at = l.find("FREQUENCY");
        const auto eq = l.find('=', at);
        const auto fs = splitFields(l.substr(eq + 1));
        if (fs.empty()) f_.fail(i, "found nothing after 'WAVE FREQUENCY =', expected a frequency in rad/s");
        pageFrequency_ = f_.finiteField(i, fs[0], 0, "wave frequency (rad/s)");
        onPage_ = true;
        pageLine_ = i;
        pageHasAddedMass_ = pageHasDamping_ = false;
        return i;
    }

    // The ADDED MASS or DAMPING matrix of the page: the next of its series, at the grid's next frequency.
    std::size_t readPageMatrix(std::size_t i, const std::string& c) {
        const bool am = c == "ADDEDMASS";
        bool& have = am ? pageHasAddedMass_ : pageHasDamping_;
        if (have)
            f_.fail(i, "found a second " + std::string(am ? "ADDED MASS" : "DAMPING") +
                           " matrix, expected one per frequency");
        std::vector<Matrix6>& series = am ? out_.addedMass : out_.damping;
        const std::size_t k = series.size();
        if (!haveGrid_)
            f_.fail(i,
                    "found hydrodynamic parameters before the WAVE FREQUENCIES/PERIODS AND DIRECTIONS table, "
                    "expected the grid first");
        if (k >= out_.frequencies.size())
            f_.fail(pageLine_, "found a hydrodynamic parameters page for frequency " + num(pageFrequency_) +
                                   " beyond the " + std::to_string(out_.frequencies.size()) +
                                   " frequencies of the grid");
        if (std::abs(pageFrequency_ - out_.frequencies[k]) > 6e-5 + 1e-4 * out_.frequencies[k])
            f_.fail(pageLine_, "found wave frequency " + num(pageFrequency_) + ", expected " +
                                   num(out_.frequencies[k]) + " (frequency " + std::to_string(k + 1) + " of the grid)");
        Matrix6 m;
        i = readMatrix6(
            f_, i, std::string(am ? "added mass" : "damping") + " matrix at " + num(out_.frequencies[k]) + " rad/s", m);
        series.push_back(m);
        have = true;
        return i;
    }

    enum class Match { prefix, contains, equals };
    // A section by its collapsed title: `once`, read only the first (later ones are other structures' or
    // repeats); `onPage`, only on a HYDRODYNAMIC PARAMETERS page; `required`, the name an error gives a listing
    // without it. The first section that matches a line reads it.
    struct Section {
        const char* text;
        Match match;
        bool once, onPage;
        bool ListingReader::*have;
        std::size_t (ListingReader::*read)(std::size_t, const std::string&);
        const char* required;
    };
    static const Section sections[10];

    const TextFile& f_;
    AqwaListing& out_;
    bool haveDepth_ = false, haveRho_ = false, haveG_ = false, haveMass_ = false, haveGrid_ = false,
         haveStiffness_ = false, haveExcitation_ = false, havePageFrequency_ = false, havePageMatrix_ = false;
    // The frequency of the HYDRODYNAMIC PARAMETERS page being read; none on the low/high frequency pages.
    bool onPage_ = false;
    double pageFrequency_ = 0;
    std::size_t pageLine_ = 0;
    bool pageHasAddedMass_ = false, pageHasDamping_ = false;
};

// In the order the checks of the listing's completeness name them.
const ListingReader::Section ListingReader::sections[10] = {
    {"WATERDEPTH", Match::prefix, false, false, &ListingReader::haveDepth_, &ListingReader::readDepth,
     "WATER DEPTH (GLOBAL PARAMETERS)"},
    {"DENSITYOFWATER", Match::prefix, false, false, &ListingReader::haveRho_, &ListingReader::readRho,
     "DENSITY OF WATER (GLOBAL PARAMETERS)"},
    {"ACCELERATIONDUETOGRAVITY", Match::prefix, false, false, &ListingReader::haveG_, &ListingReader::readG,
     "ACCELERATION DUE TO GRAVITY (GLOBAL PARAMETERS)"},
    {"MASSANDINERTIAPROPERTIESOFSTRUCTURE", Match::contains, true, false, &ListingReader::haveMass_,
     &ListingReader::readMassSection, "MASS AND INERTIA PROPERTIES section"},
    {"WAVEFREQUENCIES/PERIODSANDDIRECTIONS", Match::contains, true, false, &ListingReader::haveGrid_,
     &ListingReader::readGridSection, "WAVE FREQUENCIES/PERIODS AND DIRECTIONS table"},
    {"STIFFNESSMATRIX", Match::equals, true, false, &ListingReader::haveStiffness_, &ListingReader::readStiffness,
     "STIFFNESS MATRIX (HYDRODYNAMIC PARAMETERS)"},
    {"WAVEFREQUENCY=", Match::contains, false, false, &ListingReader::havePageFrequency_,
     &ListingReader::readPageFrequency, nullptr},
    {"ADDEDMASS", Match::equals, false, true, &ListingReader::havePageMatrix_, &ListingReader::readPageMatrix, nullptr},
    {"DAMPING", Match::equals, false, true, &ListingReader::havePageMatrix_, &ListingReader::readPageMatrix, nullptr},
    {"FROUDEKRYLOV+DIFFRACTIONFORCES-VARIATIONWITHWAVEPERIOD/FREQUENCY", Match::equals, true, false,
     &ListingReader::haveExcitation_, &ListingReader::readExcitationSection,
     "FROUDE KRYLOV + DIFFRACTION FORCES-VARIATION WITH WAVE PERIOD/FREQUENCY table"},
};

}  // namespace

AqwaListing readAqwaListing(const TextFile& f) {
    AqwaListing out;
    if (f.lines() == 0) throw InputError({f.name(), 0, 0, ""}, "found an empty file, expected an AQWA-LINE listing");
    ListingReader reader(f, out);
    for (std::size_t i = 0; i < f.lines(); ++i) {
        const std::string c = collapse(f.line(i));
        if (!c.empty()) i = reader.readLine(i, c);
    }
    reader.checkComplete();
    return out;
}

}  // namespace ofreq::import::aqwa
