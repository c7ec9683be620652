#include "model/Control.hpp"

#include <algorithm>
#include <cmath>

#include "dictionary/Lookup.hpp"
#include "dictionary/ValueReader.hpp"

namespace ofreq {

namespace {

// `frequencies database;`: the single word database (the grid is taken from the hydroData, see readCase).
bool isDatabaseWord(const dict::Entry& e) {
    return !e.isDict() && e.tokens().size() == 1 && e.tokens()[0].kind == dict::Token::Kind::Word &&
           e.tokens()[0].text == "database";
}

// An error at the second of two equal values (sorting keeps this O(n log n) for long frequency lists).
void rejectDuplicates(const dict::ValueReader& r, const std::vector<double>& v,
                      const std::vector<const dict::Token*>& at, const char* what) {
    std::vector<std::size_t> order(v.size());
    for (std::size_t i = 0; i < v.size(); ++i) order[i] = i;
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return v[a] < v[b]; });
    for (std::size_t k = 1; k < order.size(); ++k)
        if (v[order[k]] == v[order[k - 1]]) {
            const std::size_t second = std::max(order[k], order[k - 1]);
            r.fail(*at[second], "found the " + std::string(what) + " " + std::string(at[second]->text) +
                                    " twice, expected each " + what + " once");
        }
}

std::vector<double> readFrequencies(const dict::Entry& e) {
    std::vector<double> f;
    if (e.isDict()) {
        const dict::Dictionary& r = e.dict();
        r.allowOnly({"start", "end", "number"});
        const double start = dict::readNonNegative(r.lookup("start"), "frequency (rad/s)");
        const double end = dict::readNonNegative(r.lookup("end"), "frequency (rad/s)");
        const dict::Entry& ne = r.lookup("number");
        const double n = dict::readPositive(ne, "whole number of frequencies");
        if (n != std::floor(n) || n > 1e7)
            throw InputError(ne.location(), "found " + std::string(ne.tokens()[0].text) +
                                                ", expected a whole number of frequencies (1 to 1e7)");
        const auto count = static_cast<std::size_t>(n);
        if (count == 1 && end != start)
            throw InputError(ne.location(), "found number 1 with end != start, expected number >= 2 or end == start");
        if (count > 1 && !(end > start))
            throw InputError(r.lookup("end").location(), "found end <= start, expected end > start");
        f.resize(count);
        // start + (end - start) i / (n - 1): end is hit exactly.
        for (std::size_t i = 0; i < count; ++i)
            f[i] = count == 1 ? start : start + (end - start) * static_cast<double>(i) / static_cast<double>(count - 1);
        if (count > 1) f.back() = end;
        return f;
    }
    dict::ValueReader r(e);
    r.open("the list of frequencies (rad/s)");
    std::vector<const dict::Token*> at;
    while (!r.closeIfNext()) {
        const dict::Token& t = r.peek();
        const double w = r.number("a frequency in rad/s");
        if (w < 0) r.fail(t, "found " + std::string(t.text) + ", expected a frequency >= 0 rad/s");
        f.push_back(w);
        at.push_back(&t);
    }
    r.finish();
    if (f.empty()) throw InputError(e.location(), "found an empty list, expected at least one frequency");
    rejectDuplicates(r, f, at, "frequency");
    return f;
}

std::vector<double> readDirections(const dict::Entry& e, Log& log) {
    std::vector<double> v;
    dict::ValueReader r(e);
    r.open("the list of wave directions (degrees)");
    std::vector<const dict::Token*> at;
    while (!r.closeIfNext()) {
        const dict::Token& t = r.peek();
        v.push_back(r.number("a wave direction in degrees"));
        at.push_back(&t);
    }
    r.finish();
    rejectDuplicates(r, v, at, "direction");
    if (v.empty()) throw InputError(e.location(), "found an empty list, expected at least one direction");
    // Directions are degrees; a list inside [0, 2 pi] that is not all whole numbers is most likely radians.
    const double twoPi = 2 * std::acos(-1.0);
    const bool inRadianRange = std::all_of(v.begin(), v.end(), [&](double b) { return b >= 0 && b <= twoPi; });
    const bool whole = std::all_of(v.begin(), v.end(), [](double b) { return b == std::floor(b); });
    if (inRadianRange && !whole)
        log.warning(InputError::format(e.location(),
                                       "the directions all lie in [0, 2 pi] and are not all "
                                       "whole numbers: degrees expected; these look like radians"));
    return v;
}

// outputs (...): the response quantities, in order; every name is recorded in c.outputsWhere with where it was
// read, and a name that is not a quantity is left to the table of function objects (functionObjects/), which
// knows the other outputs.
std::vector<Quantity> readOutputs(const dict::Entry& e, Control& c, Log& log) {
    std::vector<Quantity> quantities;
    dict::ValueReader r(e);
    r.open("the list of outputs");
    while (!r.closeIfNext()) {
        const dict::Token& t = r.peek();
        const std::string w(r.word("an output name"));
        if (c.has(w)) r.fail(t, "found the output " + w + " twice, expected each once");
        c.outputsWhere.emplace_back(w, SourceLocation{e.location().file, t.line, t.line, r.pathOf(t)});
        if (const std::optional<Quantity> q = Quantity::parse(w)) quantities.push_back(*q);
    }
    r.finish();
    if (c.outputsWhere.empty()) throw InputError(e.location(), "found an empty list, expected at least one output");
    if (quantities.empty()) {
        quantities = {Quantity::motion};
        log.note("controlDict: outputs names no response quantity, writing motion as well");
    }
    return quantities;
}

}  // namespace

bool Control::has(std::string_view name) const {
    for (const auto& entry : outputsWhere)
        if (entry.first == name) return true;
    return false;
}

SourceLocation Control::outputLocation(std::string_view name) const {
    for (const auto& [output, where] : outputsWhere)
        if (output == name) return where;
    return outputsWhere.empty() ? SourceLocation{"system/controlDict", 0, 0, "outputs"} : outputsWhere.front().second;
}

Control readControl(const dict::Dictionary& d, Log& log) {
    d.checkClass("dictionary");
    d.allowOnly({"application", "frequencies", "directions", "outputs", "writePrecision"});
    Control c;
    if (const dict::Entry* a = d.find("application")) {
        const std::string app = dict::readWord(*a);
        if (app != "oFreq") throw InputError(a->location(), "found application " + app + ", expected oFreq");
    }
    const dict::Entry& fe = d.lookup("frequencies");
    c.frequenciesAt = fe.location();
    if (isDatabaseWord(fe))
        c.frequenciesFromDatabase = true;
    else
        c.frequencies = readFrequencies(fe);

    c.directions = dict::lookupOrDefault(d, "directions", std::vector<double>{0.0}, log, [&](const dict::Entry& e) {
        c.directionsAt = e.location();
        c.directionsFromDatabase = isDatabaseWord(e);
        return c.directionsFromDatabase ? std::vector<double>{} : readDirections(e, log);
    });

    c.outputs = dict::lookupOrDefault(d, "outputs", std::vector<Quantity>{Quantity::motion}, log,
                                      [&](const dict::Entry& e) { return readOutputs(e, c, log); });

    c.writePrecision = dict::lookupOrDefault(d, "writePrecision", c.writePrecision, log, [](const dict::Entry& e) {
        const double p = dict::readNumber(e);
        if (p != std::floor(p) || p < 1 || p > 17)
            throw InputError(e.location(), "found " + std::string(e.tokens()[0].text) +
                                               ", expected a whole number of significant digits from 1 to 17");
        return static_cast<int>(p);
    });
    return c;
}

}  // namespace ofreq
