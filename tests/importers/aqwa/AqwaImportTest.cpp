// aqwaToOFreq's modules on data/ANALYSIS.LIS (bemrosetta_aqwa_box1, copied unchanged): every expected number
// below is read off the listing by eye (its line is given) or worked out by hand from AQWA's documented
// conventions; none comes from the importer's output.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "../common/ImportTestSupport.hpp"
#include "core/Errors.hpp"
#include "importers/WaveNumber.hpp"
#include "importers/aqwa/AqwaConventions.hpp"
#include "importers/aqwa/AqwaImport.hpp"
#include "importers/aqwa/AqwaListing.hpp"

using namespace ofreq;
using namespace ofreq::import;
using namespace ofreq::import::aqwa;
namespace fs = std::filesystem;

#define EXPECT_HAS(text, part)                                         \
    do {                                                               \
        const std::string message_ = (text);                           \
        EXPECT_NE(message_.find(part), std::string::npos) << message_; \
    } while (0)

namespace {

using importtest::Imported;
using importtest::lines;

Imported importAqwa(const AqwaListing& l, const TextFile& f, const std::string& body, const std::string& label) {
    Log log;
    Imported out;
    out.imported = convertAqwaListing(l, f, body, label, log);
    out.log = lines(log);
    return out;
}

const fs::path listingPath = fs::path(AQWA_TEST_DATA) / "ANALYSIS.LIS";
constexpr double pi = 3.14159265358979323846;

std::string readText(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
}

const AqwaListing& box() {
    static const TextFile f(listingPath, "ANALYSIS.LIS");
    static const AqwaListing l = readAqwaListing(f);
    return l;
}

// The message of readAqwaListing + importAqwa on `text`, or "" when they succeed.
std::string errorOf(const std::string& text) {
    const fs::path p = fs::temp_directory_path() / "ofreq-aqwa-test.LIS";
    std::ofstream(p, std::ios::binary) << text;
    try {
        const TextFile f(p, "box.LIS");
        importAqwa(readAqwaListing(f), f, "box", "box.LIS");
    } catch (const InputError& e) {
        return e.what();
    }
    return "";
}

std::string replaced(std::string s, const std::string& from, const std::string& to) {
    const auto at = s.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    if (at != std::string::npos) s.replace(at, from.size(), to);
    return s;
}

// The listing up to (without) its line `n` (from 1).
std::string firstLines(const std::string& s, int n) {
    std::size_t at = 0;
    for (int k = 1; k < n; ++k) at = s.find('\n', at) + 1;
    return s.substr(0, at);
}

}  // namespace

// --- Wave number

TEST(WaveNumber, DeepWaterIsOmegaSquaredOverG) {
    EXPECT_DOUBLE_EQ(waveNumber(1.0, 0, 9.81), 1 / 9.81);  // NEMOH's depth 0: infinite
    EXPECT_DOUBLE_EQ(waveNumber(2.0, std::numeric_limits<double>::infinity(), 9.81), 4 / 9.81);
    EXPECT_DOUBLE_EQ(waveNumber(3.0, 1000, 9.81), 9 / 9.81);  // k h = 917 > 20
    EXPECT_EQ(waveNumber(0.0, 70, 9.81), 0.0);
}

TEST(WaveNumber, FiniteDepthMatchesTheWaveNumbersAqwaPrints) {
    // ANALYSIS.LIS lines 343-351, depth 70 m: WAVE NUMBER 0.00386 0.01883 0.05004 0.10194 (5 decimals).
    const double omega[] = {0.1, 0.4, 0.7, 1.0}, printed[] = {0.00386, 0.01883, 0.05004, 0.10194};
    for (int k = 0; k < 4; ++k) {
        const double kw = waveNumber(omega[k], 70, 9.81);
        EXPECT_NEAR(kw, printed[k], 0.5e-5) << omega[k];
        EXPECT_NEAR(9.81 * kw * std::tanh(kw * 70), omega[k] * omega[k], 1e-15);  // the dispersion relation itself
    }
    // Shallow water, k h = 0.0101: tanh x = x - x^3/3 gives k = omega / sqrt(g h) (1 + (kh)^2 / 6) to O((kh)^4).
    const double k0 = 0.01 / std::sqrt(98.1), kh = k0 * 10;
    EXPECT_NEAR(waveNumber(0.01, 10, 9.81), k0 * (1 + kh * kh / 6), 1e-12);
}

// --- Conventions, with numbers

TEST(AqwaConventions, PhaseLagBecomesExpMinusIPhaseAndTheReferenceMovesToTheOrigin) {
    // At the origin: A = 2, lag 30 degrees -> 2 exp(-i pi/6) = (sqrt(3), -1).
    const Complex a = aqwaToOFreq(2, 30, 0.1, Vector3::Zero(), 45);
    EXPECT_NEAR(a.real(), std::sqrt(3.0), 1e-15);
    EXPECT_NEAR(a.imag(), -1.0, 1e-15);
    // AQWA's surge force at heading 0, omega 0.1 (line 1744): 6.05E+02 at -90.00 -> +605 i (leads the crest).
    const Complex s = aqwaToOFreq(605, -90, 0.00386, Vector3(0, 2, -1), 0);
    EXPECT_NEAR(s.real(), 0, 1e-12);
    EXPECT_NEAR(s.imag(), 605, 1e-12);
    // CoG at y = 2, heading 90: the crest reaches the CoG k * 2 later than the origin: exp(-i 2 k).
    const Complex h = aqwaToOFreq(1, 0, 0.1, Vector3(0, 2, -1), 90);
    EXPECT_NEAR(h.real(), std::cos(0.2), 1e-15);
    EXPECT_NEAR(h.imag(), -std::sin(0.2), 1e-15);
    // Heading 180 with the CoG at x = 3: the wave travels towards -x and reaches x = 3 first: exp(+i 3 k).
    const Complex x = aqwaToOFreq(1, 0, 0.1, Vector3(3, 0, 0), 180);
    EXPECT_NEAR(x.imag(), std::sin(0.3), 1e-15);
    EXPECT_NEAR(std::abs(incidentWavePhase(0.1, 5, 7, 33)), 1, 1e-15);
}

// --- The listing, as printed

TEST(AqwaListing, ReadsTheBoxListing) {
    const AqwaListing& l = box();
    EXPECT_EQ(l.waterDepth, 70);                                                         // line 224
    EXPECT_EQ(l.rho, 1025);                                                              // line 226
    EXPECT_EQ(l.g, 9.81);                                                                // line 228
    EXPECT_EQ(l.mass, 8200);                                                             // line 247, T O T A L
    EXPECT_EQ(l.centreOfGravity, Vector3(0, 2, -1));                                     // line 254
    EXPECT_EQ(l.inertia, (Matrix3() << 5467, 0, 0, 0, 5467, 0, 0, 0, 5467).finished());  // lines 256-260
    EXPECT_EQ(l.frequencies, (std::vector<double>{0.1, 0.4, 0.7, 1.0}));                 // lines 346-349
    EXPECT_EQ(l.directions, (std::vector<double>{-180, -90, 0, 90, 180}));               // line 353
    // STIFFNESS MATRIX, lines 1395-1412: rows X..RZ, columns X..RZ.
    EXPECT_EQ(l.stiffness(2, 2), 4.0221e4);  // line 1406
    EXPECT_EQ(l.stiffness(3, 3), 1.3407e4);
    EXPECT_EQ(l.stiffness(3, 5), -1.1987e-3);  // line 1408, row RX, column RZ
    EXPECT_EQ(l.stiffness(5, 3), 0);
    ASSERT_EQ(l.addedMass.size(), 4u);
    EXPECT_EQ(l.addedMass[0](0, 0), 7.7952e3);  // line 1430, omega 0.1, row X
    EXPECT_EQ(l.addedMass[0](0, 4), 6.3531e2);  // row X, column RY
    EXPECT_EQ(l.addedMass[0](4, 0), 6.3926e2);  // row RY, column X (line 1438)
    EXPECT_EQ(l.addedMass[3](5, 5), 1.5250e3);  // line 1584, omega 1.0, row RZ
    EXPECT_EQ(l.damping[3](2, 2), 5.0586e2);    // line 1598, row Z
    EXPECT_EQ(l.damping[0](0, 0), 7.4770e-4);   // line 1450
    // FROUDE KRYLOV + DIFFRACTION, lines 1727-1757: [direction][frequency][dof]
    EXPECT_EQ(l.excitationAmplitude[0][0][0], 6.05e2);  // line 1734: -180, 0.1, X
    EXPECT_EQ(l.excitationPhase[0][0][0], 90.00);
    EXPECT_EQ(l.excitationAmplitude[4][3][5], 5.65e-2);  // line 1757: 180, 1.0, RZ
    EXPECT_EQ(l.excitationPhase[4][3][5], 178.05);
    EXPECT_EQ(l.excitationAmplitude[3][1][2], 3.84e4);  // line 1750: 90, 0.4, Z
    EXPECT_EQ(l.excitationPhase[3][1][2], -0.03);
}

TEST(AqwaImport, BuildsTheDatabaseAndBodyAboutTheCoG) {
    const TextFile f(listingPath, "ANALYSIS.LIS");
    const Imported imp = importAqwa(box(), f, "box", "ANALYSIS.LIS");
    ASSERT_EQ(imp.imported.databases.size(), 1u);
    const HydroDatabase& db = imp.imported.databases[0];
    EXPECT_EQ(db.referencePoint, Vector3(0, 2, -1));
    EXPECT_EQ(db.dofs.size(), 6u);
    EXPECT_EQ(db.directions, (std::vector<double>{-180, -90, 0, 90, 180}));
    EXPECT_EQ(db.addedMass[2](0, 4), 6.8260e2);  // omega 0.7, row X column RY (line 1526)
    // Heave force at heading 90, omega 1.0 (line 1752): 2.97E+04 at -1.00 degrees (lag), CoG y = 2, k = 0.10194
    // (the listing's wave number): 29700 exp(+i 1 deg) exp(-i 2 k).
    const Complex z = db.excitation[3](2, 3);
    EXPECT_NEAR(std::abs(z), 2.97e4, 1e-8);
    EXPECT_NEAR(std::arg(z), 1.0 * pi / 180 - 2 * 0.10194, 2e-5);
    // Heading 0 (x-travelling, CoG at x = 0): no shift. Pitch moment, omega 0.4 (line 1745): 3.09E+02 at -90.00.
    EXPECT_NEAR(db.excitation[2](4, 1).real(), 0, 1e-9);
    EXPECT_NEAR(db.excitation[2](4, 1).imag(), 309, 1e-9);
    const auto has = [&](const std::string& s) {
        return std::find(db.metadata.begin(), db.metadata.end(), s) != db.metadata.end();
    };
    EXPECT_TRUE(has("rho 1025"));
    EXPECT_TRUE(has("g 9.81"));
    EXPECT_TRUE(has("waterDepth 70"));
    EXPECT_TRUE(has("referencePoint (0 2 -1)"));
    EXPECT_TRUE(has("file \"ANALYSIS.LIS\""));
    ASSERT_EQ(imp.imported.bodies.size(), 1u);
    const ImportedBody& b = imp.imported.bodies[0];
    EXPECT_EQ(b.mass, 8200);
    EXPECT_EQ(b.centreOfMass, Vector3(0, 2, -1));
    EXPECT_EQ(b.referencePoint, Vector3(0, 2, -1));
    EXPECT_EQ(b.inertia(1, 1), 5467);
    EXPECT_EQ(b.hydroBody, "box");
}

TEST(AqwaImport, SortsADecreasingGridAndRejectsANonMonotonicOne) {
    const TextFile f(listingPath, "ANALYSIS.LIS");
    AqwaListing l = box();
    std::reverse(l.frequencies.begin(), l.frequencies.end());
    std::reverse(l.addedMass.begin(), l.addedMass.end());
    std::reverse(l.damping.begin(), l.damping.end());
    for (auto& d : l.excitationAmplitude) std::reverse(d.begin(), d.end());
    for (auto& d : l.excitationPhase) std::reverse(d.begin(), d.end());
    const Imported imp = importAqwa(l, f, "box", "ANALYSIS.LIS");
    EXPECT_EQ(imp.imported.databases[0].frequencies, (std::vector<double>{0.1, 0.4, 0.7, 1.0}));
    EXPECT_EQ(imp.imported.databases[0].addedMass[0](0, 0), 7.7952e3);  // omega 0.1's again
    std::swap(l.frequencies[1], l.frequencies[2]);                      // 1.0 0.4 0.7 0.1
    try {
        importAqwa(l, f, "box", "ANALYSIS.LIS");
        FAIL() << "expected an error";
    } catch (const InputError& e) {
        // the third row of the frequency table, line 348
        EXPECT_HAS(e.what(),
                   "ANALYSIS.LIS:348: found frequency 0.7 after 0.4, expected a strictly decreasing (monotonic) "
                   "frequency grid");
    }
}

// --- Bad listings: the file and the line

TEST(AqwaListing, RejectsBrokenListingsNamingTheLine) {
    const std::string good = readText(listingPath);
    // Truncated in the DAMPING matrix at 1.0 rad/s (cut before row RX, line 1599).
    EXPECT_HAS(errorOf(firstLines(good, 1599)),
               "box.LIS:1598: found the end of the file, expected row RX of the damping matrix at 1 rad/s");
    // Truncated inside the excitation table: line 1754 is the first row of heading 180, 1755 on are missing.
    EXPECT_HAS(errorOf(firstLines(good, 1755)),
               "box.LIS:1754: found 1 rows for direction 180, expected 4 (one per frequency)");
    // Truncated before the excitation: the table is missing.
    EXPECT_HAS(errorOf(firstLines(good, 1700)),
               "box.LIS: found no FROUDE KRYLOV + DIFFRACTION FORCES-VARIATION WITH WAVE PERIOD/FREQUENCY table");
    // Malformed and NaN numbers.
    EXPECT_HAS(
        errorOf(replaced(good, "7.7952E+03    2.4821E-04", "7.79S2E+03    2.4821E-04")),
        "box.LIS:1430: found '7.79S2E+03' in field 2, expected a finite number (added mass matrix at 0.1 rad/s)");
    EXPECT_HAS(errorOf(replaced(good, "   62.83   0.100   -180.00  6.05E+02", "   62.83   0.100   -180.00  NaN     ")),
               "box.LIS:1734: found 'NaN' in field 4, expected a finite number (total excitation amplitude)");
    // A mode count that does not fit: a stiffness row with 5 numbers (line 1412, row RZ).
    EXPECT_HAS(
        errorOf(replaced(
            good,
            "           RZ      0.0000E+00    0.0000E+00    0.0000E+00    0.0000E+00    0.0000E+00    0.0000E+00\n1\n",
            "           RZ      0.0000E+00    0.0000E+00    0.0000E+00    0.0000E+00    0.0000E+00\n1\n")),
        "box.LIS:1412: found 5 numbers in row RZ, expected 6 (stiffness matrix)");
    // An excitation row with a column missing.
    EXPECT_HAS(errorOf(replaced(good, "   15.71   0.400            2.92E+03   90.00  1.42E-03   52.35",
                                "   15.71   0.400            2.92E+03   90.00  1.42E-03")),
               "box.LIS:1735: found 13 fields, expected 15");
    // A second structure.
    EXPECT_HAS(errorOf(replaced(good, "* * * * F O R   S T R U C T U R E   1 * * * *",
                                "* * * * F O R   S T R U C T U R E   2 * * * *")),
               "box.LIS:266: found structure 2, expected a listing of one structure");
    // A frequency page out of the grid's order.
    EXPECT_HAS(errorOf(replaced(good, "WAVE PERIOD =  15.708   WAVE FREQUENCY =  0.4000",
                                "WAVE PERIOD =  15.708   WAVE FREQUENCY =  0.5000")),
               "box.LIS:1468: found wave frequency 0.5, expected 0.4");
    EXPECT_EQ(errorOf(good), "");
}
