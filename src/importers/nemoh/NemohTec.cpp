#include "importers/nemoh/NemohTec.hpp"

#include <cctype>
#include <cmath>

#include "core/Text.hpp"

namespace ofreq::import::nemoh {
namespace {

std::string lower(std::string_view s) {
    std::string out(s);
    for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return out;
}

std::string_view trimmed(std::string_view s) {
    while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
    while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) s.remove_suffix(1);
    return s;
}

bool isZoneLine(std::string_view l) {
    return lower(trimmed(l)).rfind("zone", 0) == 0;
}

std::string shortened(std::string_view s) {
    return quoteInput(trimmed(s));
}

}  // namespace

bool parseFortranNumber(std::string_view field, double& value) {
    if (parseNumber(field, value)) return true;
    // "0.1234567-100": a sign after a digit, followed by digits only, is the exponent.
    for (std::size_t k = 1; k + 1 < field.size(); ++k) {
        if ((field[k] != '-' && field[k] != '+') || !std::isdigit(static_cast<unsigned char>(field[k - 1]))) continue;
        std::string s(field.substr(0, k));
        s += 'e';
        s += field.substr(k);
        return parseNumber(s, value);
    }
    return false;
}

std::vector<int> integersIn(std::string_view text) {
    std::vector<int> out;
    std::size_t k = 0;
    while (k < text.size()) {
        if (!std::isdigit(static_cast<unsigned char>(text[k]))) {
            ++k;
            continue;
        }
        long v = 0;
        while (k < text.size() && std::isdigit(static_cast<unsigned char>(text[k])) && v < 100000000)
            v = 10 * v + (text[k++] - '0');
        out.push_back(static_cast<int>(v));
    }
    return out;
}

namespace {

// NEMOH's postprocessor writes the frequency column as "w (rad/s)", "f (Hz)" or "T (s)" (Nemoh.cal's frequency
// type): the variable's first letter and its unit pick it.
struct VariableName {
    const char* letter;
    const char* unit;
    FrequencyVariable variable;
};
constexpr VariableName variableNames[] = {{"w", "rad/s", FrequencyVariable::omega},
                                          {"f", "hz", FrequencyVariable::hertz},
                                          {"t", "(s)", FrequencyVariable::period}};

// Line 1: VARIABLES="w (rad/s)" ... : the frequency variable.
void readVariables(const TextFile& f, TecFile& t) {
    if (f.lines() == 0) throw InputError({f.name(), 0, 0, ""}, "found an empty file, expected NEMOH's VARIABLES= line");
    const std::string head = lower(trimmed(f.line(0)));
    if (head.rfind("variables", 0) != 0)
        f.fail(0, "found '" + shortened(f.line(0)) + "', expected VARIABLES=\"w (rad/s)\", \"f (Hz)\" or \"T (s)\"");
    const auto q1 = f.line(0).find('"'), q2 = f.line(0).find('"', q1 + 1);
    t.variableText = q1 != std::string_view::npos && q2 != std::string_view::npos
                         ? std::string(f.line(0).substr(q1 + 1, q2 - q1 - 1))
                         : std::string();
    const std::string v = lower(t.variableText);
    for (const VariableName& n : variableNames)
        if (v.rfind(n.letter, 0) == 0 && v.find(n.unit) != std::string::npos) {
            t.variable = n.variable;
            return;
        }
    f.fail(0, "found the frequency variable \"" + quoteInput(t.variableText) +
                  "\", expected \"w (rad/s)\", \"f (Hz)\" or \"T (s)\"");
}

// The label lines up to the first Zone: "A   b   k" "B   b   k" per generalised force k of body b. Returns the
// index of the line after them.
std::size_t readLabels(const TextFile& f, TecFile& t) {
    std::size_t i = 1;
    for (; i < f.lines() && !isZoneLine(f.line(i)); ++i) {
        const std::string_view l = trimmed(f.line(i));
        if (l.empty()) continue;
        if (l.front() != '"')
            f.fail(i, "found '" + shortened(l) +
                          "', expected a quoted label such as \"A   1   1\" \"B   1   1\" or a Zone line");
        const std::vector<int> ints = integersIn(l);
        if (ints.size() != 4 || ints[0] != ints[2] || ints[1] != ints[3])
            f.fail(i, "found the label line '" + shortened(l) +
                          "', expected two labels with the same body and force "
                          "numbers, such as \"A   1   3\" \"B   1   3\"");
        t.labels.emplace_back(ints[0], ints[1]);
        t.labelLines.push_back(i);
    }
    if (t.labels.empty())
        f.fail(i < f.lines() ? i : f.lines() - 1, "found no label lines, expected one per generalised force");
    return i;
}

// Zone t="...",I=N,F=POINT at line i: the title and N.
std::size_t readZoneLine(const TextFile& f, std::size_t i, TecZone& z) {
    const std::string_view l = trimmed(f.line(i));
    if (!isZoneLine(l))
        f.fail(i, "found '" + shortened(l) + "', expected a Zone line (the previous zone has all its I rows)");
    z.titleLine = i;
    const auto q1 = l.find('"'), q2 = l.find('"', q1 + 1);
    if (q1 == std::string_view::npos || q2 == std::string_view::npos)
        f.fail(i, "found '" + shortened(l) + "', expected Zone t=\"...\",I=N,F=POINT");
    z.title = std::string(l.substr(q1 + 1, q2 - q1 - 1));
    const std::string rest = lower(l.substr(q2 + 1));
    const auto at = rest.find("i=");
    const std::vector<int> n = at == std::string::npos ? std::vector<int>{} : integersIn(rest.substr(at + 2));
    if (n.empty() || n[0] < 1) f.fail(i, "found '" + shortened(l) + "', expected I=N (N rows) in the Zone line");
    return static_cast<std::size_t>(n[0]);
}

// Where a row of a zone is read: the messages name the row, the zone and the row's expected length.
struct RowPlace {
    const TextFile& f;
    const TecZone& z;
    std::size_t rows, perRow, labels;
    std::string ofRow(std::size_t r) const {
        return "row " + std::to_string(r + 1) + " of zone '" + quoteInput(z.title) + "'";
    }
    std::string expectedLength() const {
        return "expected " + std::to_string(perRow) +
               " (the frequency and 2 per generalised force: " + std::to_string(labels) + " labels)";
    }
};

// One line of row r at line i, appended to the row.
void readRowLine(const RowPlace& p, std::size_t i, std::size_t r, std::vector<double>& row) {
    const TextFile& f = p.f;
    if (isZoneLine(f.line(i)))
        f.fail(i, "found a Zone line after " + std::to_string(r) + " rows of zone '" + quoteInput(p.z.title) +
                      "' (line " + std::to_string(p.z.titleLine + 1) + "), expected I=" + std::to_string(p.rows) +
                      " rows");
    const auto fs = f.fields(i);
    if (row.size() + fs.size() > p.perRow)
        f.fail(i, "found " + std::to_string(row.size() + fs.size()) + " numbers in " + p.ofRow(r) + ", " +
                      p.expectedLength());
    for (std::size_t k = 0; k < fs.size(); ++k) {
        double x = 0;
        if (!parseFortranNumber(fs[k], x) || !std::isfinite(x))
            f.fail(i, "found '" + quoteInput(fs[k]) + "' in field " + std::to_string(k + 1) +
                          ", expected a finite number (" + p.ofRow(r) + ")");
        row.push_back(x);
    }
    // A short line ends the row early only if it is the row's last: rows are never split mid-way
    // other than at 80 numbers, so a line with fewer numbers than that ends the row.
    if (row.size() < p.perRow && fs.size() < 80 && !fs.empty())
        f.fail(i, "found " + std::to_string(row.size()) + " numbers in " + p.ofRow(r) + ", " + p.expectedLength());
}

// Row r of a zone from line i on: the frequency and (A, B) per generalised force, over one or more lines.
// Returns the index of the line after it.
std::size_t readRow(const RowPlace& p, std::size_t i, std::size_t r, std::vector<double>& row) {
    row.reserve(p.perRow);
    while (row.size() < p.perRow) {
        if (i >= p.f.lines())
            p.f.fail(p.f.lines() - 1, "found the end of the file in " + p.ofRow(r) + ", expected " +
                                          std::to_string(p.rows) + " rows of " + std::to_string(p.perRow) + " numbers");
        readRowLine(p, i++, r, row);
    }
    return i;
}

// A zone from its Zone line at i; returns the index of the line after its last row.
std::size_t readZone(const TextFile& f, std::size_t i, std::size_t labels, TecZone& z) {
    const std::size_t rows = readZoneLine(f, i, z);
    const RowPlace place{f, z, rows, 1 + 2 * labels, labels};
    ++i;
    for (std::size_t r = 0; r < rows; ++r) {
        std::vector<double> row;
        const std::size_t first = i;
        i = readRow(place, i, r, row);
        z.rows.push_back(std::move(row));
        z.rowLines.push_back(first);
    }
    return i;
}

}  // namespace

TecFile readNemohTec(const TextFile& f) {
    TecFile t;
    readVariables(f, t);
    std::size_t i = readLabels(f, t);
    while (i < f.lines()) {
        if (trimmed(f.line(i)).empty()) {
            ++i;
            continue;
        }
        TecZone z;
        i = readZone(f, i, t.labels.size(), z);
        t.zones.push_back(std::move(z));
    }
    if (t.zones.empty()) f.fail(f.lines() - 1, "found the end of the file, expected at least one Zone");
    return t;
}

}  // namespace ofreq::import::nemoh
