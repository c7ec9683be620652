#include "importers/wamit/MassMatrixFile.hpp"

#include <cmath>
#include <string>

#include "core/Text.hpp"

namespace ofreq::import::wamit {

namespace {

bool has(std::string_view line, const char* text) {
    return line.find(text) != std::string_view::npos;
}

// The number following `label` on the line, or NaN.
double after(const import::TextFile& f, std::size_t i, const char* label) {
    const std::string_view l = f.line(i);
    const std::size_t at = l.find(label);
    if (at == std::string_view::npos) return NAN;
    std::string_view rest = l.substr(at + std::char_traits<char>::length(label));
    while (!rest.empty() && (rest.front() == ' ' || rest.front() == '=')) rest.remove_prefix(1);
    const std::size_t end = rest.find(' ');
    double v = NAN;
    if (!import::parseNumber(rest.substr(0, end), v)) return NAN;
    return v;
}

// "WAMIT  Ouputs for body N =     1    IALTFRCN = 1": the body the lines after it belong to (0-based).
int readBodyNumber(const import::TextFile& f, std::size_t i, int bodies) {
    const std::string_view l = f.line(i);
    const double n = after(f, i, "N =");
    if (!(n >= 1 && n <= bodies && n == std::floor(n)))
        f.fail(i, "found body " + quoteInput(l.substr(l.find("N ="))) + ", expected a body from 1 to " +
                      std::to_string(bodies) + " (the bodies of the numeric files)");
    return static_cast<int>(n) - 1;
}

// "Center of Gravity  (Xg,Yg,Zg):  x y z": the last three fields.
Vector3 readCentreOfGravity(const import::TextFile& f, std::size_t i) {
    const auto fs = f.fields(i);
    Vector3 c;
    for (int k = 0; k < 3; ++k)
        if (fs.size() < 3 || !import::parseNumber(fs[fs.size() - 3 + static_cast<std::size_t>(k)], c(k)))
            f.fail(i, "found '" + quoteInput(f.line(i)) + "', expected the centre of gravity Xg Yg Zg at its end");
    return c;
}

// One row "I J MASS(I,J)/RHO" into m, or false at the first line that is not three numbers (the table's end).
bool readMatrixRow(const import::TextFile& f, std::size_t k, MatrixX& m) {
    std::vector<double> v;
    if (!f.numbers(k, v) || v.size() != 3) return false;
    const double a = v[0], b = v[1];
    const bool inRange = a >= 1 && a <= 6 && b >= 1 && b <= 6;
    if (!(inRange && a == std::floor(a) && b == std::floor(b)))
        f.fail(k, "found the mode pair (" + quoteInput(f.fields(k)[0]) + "," + quoteInput(f.fields(k)[1]) +
                      "), expected I and J from 1 to 6");
    if (!std::isfinite(v[2])) f.fail(k, "found '" + quoteInput(f.fields(k)[2]) + "', expected a finite number");
    m(static_cast<int>(a) - 1, static_cast<int>(b) - 1) = v[2];
    return true;
}

// The table after "Normalized mass matrix" at line i (and its optional "I J MASS(I,J)" header) into the body's
// matrix; returns the index of its last line.
std::size_t readMatrix(const import::TextFile& f, std::size_t i, int body, MassMatrixData& out) {
    MatrixX m = MatrixX::Zero(6, 6);
    out.matrixLine[static_cast<std::size_t>(body)] = i;
    std::size_t k = i + 1;
    if (k < f.lines() && has(f.line(k), "MASS(I,J)")) ++k;  // the column header
    std::size_t rows = 0;
    for (; k < f.lines() && readMatrixRow(f, k, m); ++k) ++rows;
    if (rows == 0) f.fail(i, "found no rows I J MASS(I,J)/RHO after it, expected the body's mass matrix");
    out.mbar[static_cast<std::size_t>(body)] = m;
    return k - 1;
}

// Every body has its matrix and its centre of gravity.
void checkEveryBody(const import::TextFile& f, const MassMatrixData& out, int bodies) {
    for (std::size_t b = 0; b < out.mbar.size(); ++b) {
        const char* missing = out.mbar[b].size() == 0  ? "normalized mass matrix"
                              : !out.cg[b].allFinite() ? "centre of gravity"
                                                       : nullptr;
        if (missing)
            throw InputError({f.name(), 0, 0, ""}, "found no " + std::string(missing) + " for body " +
                                                       std::to_string(b + 1) + ", expected one per body (" +
                                                       std::to_string(bodies) + " bodies)");
    }
}

}  // namespace

MassMatrixData readMassMatrixFile(const import::TextFile& f, int bodies) {
    MassMatrixData out;
    out.mbar.assign(static_cast<std::size_t>(bodies), MatrixX());
    out.cg.assign(static_cast<std::size_t>(bodies), Vector3::Constant(NAN));
    out.matrixLine.assign(static_cast<std::size_t>(bodies), 0);
    int body = -1;
    for (std::size_t i = 0; i < f.lines(); ++i) {
        const std::string_view l = f.line(i);
        const auto fs = f.fields(i);
        if (!fs.empty() && fs[0] == "Gravity:") {  // not "Center of Gravity:"
            out.g = after(f, i, "Gravity:");
            if (has(l, "Length scale:")) out.ulen = after(f, i, "Length scale:");
        }
        if (has(l, "for body N")) {
            body = readBodyNumber(f, i, bodies);
            continue;
        }
        if (body < 0) continue;
        if (has(l, "Center of Gravity")) out.cg[static_cast<std::size_t>(body)] = readCentreOfGravity(f, i);
        if (has(l, "Normalized mass matrix")) i = readMatrix(f, i, body, out);
    }
    checkEveryBody(f, out, bodies);
    return out;
}

}  // namespace ofreq::import::wamit
