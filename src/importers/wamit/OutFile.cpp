#include "importers/wamit/OutFile.hpp"

#include <cmath>
#include <string>
#include <string_view>

#include "core/Text.hpp"

namespace ofreq::import::wamit {

namespace {

using Fields = std::vector<std::string_view>;

// The field after `label` on the line (k: its index), as a positive number; an error naming both otherwise.
double valueAfter(const import::TextFile& f, std::size_t i, const Fields& w, std::string_view label,
                  const std::string& what, bool positive) {
    for (std::size_t k = 0; k < w.size(); ++k) {
        if (w[k] != label) continue;
        if (k + 1 >= w.size()) f.fail(i, "found nothing after '" + std::string(label) + "', expected " + what);
        double v = 0;
        if (!import::parseNumber(w[k + 1], v) || !std::isfinite(v) || (positive && !(v > 0)))
            f.fail(i, "found '" + quoteInput(w[k + 1]) + "' after '" + std::string(label) + "', expected " + what);
        return v;
    }
    f.fail(i, "found no '" + std::string(label) + "' on the line '" + quoteInput(f.line(i)) + "', expected " + what);
}

// The last three fields of the line: "Volumes (VOLX,VOLY,VOLZ):  a b c".
Vector3 lastThree(const import::TextFile& f, std::size_t i, const Fields& w, const std::string& what) {
    Vector3 v;
    bool ok = w.size() >= 4;
    for (int c = 0; ok && c < 3; ++c)
        ok = import::parseNumber(w[w.size() - 3 + static_cast<std::size_t>(c)], v(c)) && std::isfinite(v(c));
    if (!ok) f.fail(i, "found '" + quoteInput(f.line(i)) + "', expected three numbers (" + what + ")");
    return v;
}

// "Gravity: g  Length scale: ULEN".
void readGravity(const import::TextFile& f, std::size_t i, const Fields& w, OutFileData& out) {
    out.g = valueAfter(f, i, w, "Gravity:", "g in m/s^2 (a positive number)", true);
    out.ulen = valueAfter(f, i, w, "scale:", "the length scale ULEN in m (a positive number)", true);
    out.gLine = i;
}

// "Water depth: d|infinite  [Water density: rho]" (the density only in later versions).
void readWaterDepth(const import::TextFile& f, std::size_t i, const Fields& w, OutFileData& out) {
    out.haveDepth = true;
    out.depthLine = i;
    if (w[2] != "infinite")
        out.depth = valueAfter(f, i, w, "depth:", "the water depth in m (a positive number or infinite)", true);
    for (const std::string_view x : w)
        if (x == "density:") {
            out.rho = valueAfter(f, i, w, "density:", "the water density in kg/m^3 (a positive number)", true);
            out.rhoLine = i;
        }
}

// "XBODY = x YBODY = y ZBODY = z PHIBODY = phi": each value follows its name and '='; a new body.
void readBodyOrigin(const import::TextFile& f, std::size_t i, const Fields& w, OutFileData& out) {
    OutBody b;
    b.line = i;
    b.xbody = Vector3(valueAfter(f, i, w, "=", "XBODY in m", false), 0, 0);
    const char* names[] = {"YBODY", "ZBODY", "PHIBODY"};
    double v[3] = {0, 0, 0};
    for (int c = 0; c < 3; ++c) {
        std::size_t k = 0;
        while (k < w.size() && w[k] != names[c]) ++k;
        if (k + 2 >= w.size() || w[k + 1] != "=")
            f.fail(i, "found '" + quoteInput(f.line(i)) + "', expected 'XBODY = x YBODY = y ZBODY = z PHIBODY = phi'");
        if (!import::parseNumber(w[k + 2], v[c]) || !std::isfinite(v[c]))
            f.fail(i, "found '" + quoteInput(w[k + 2]) + "' after '" + names[c] + " =', expected a number");
    }
    b.xbody.y() = v[0];
    b.xbody.z() = v[1];
    b.phibody = v[2];
    out.bodies.push_back(b);
}

// "Volumes (VOLX,VOLY,VOLZ): a b c" and "Center of Buoyancy (Xb,Yb,Zb): x y z", of the last body.
void readVolumes(const import::TextFile& f, std::size_t i, const Fields& w, OutFileData& out) {
    out.bodies.back().volumes = lastThree(f, i, w, "VOLX VOLY VOLZ");
    out.bodies.back().volumesLine = i;
}
void readBuoyancy(const import::TextFile& f, std::size_t i, const Fields& w, OutFileData& out) {
    out.bodies.back().buoyancy = lastThree(f, i, w, "Xb Yb Zb");
}

// The header lines oFreq reads, by their leading words; the first that matches reads the line. The volumes and
// the centre of buoyancy belong to the body whose XBODY line came before them.
struct HeaderLine {
    std::vector<std::string_view> words;
    bool ofABody;
    void (*read)(const import::TextFile&, std::size_t, const Fields&, OutFileData&);
};
const HeaderLine headerLines[] = {{{"Gravity:"}, false, readGravity},
                                  {{"Water", "depth:", ""}, false, readWaterDepth},
                                  {{"XBODY"}, false, readBodyOrigin},
                                  {{"Volumes"}, true, readVolumes},
                                  {{"Center", "of", "Buoyancy"}, true, readBuoyancy}};

// Whether the line starts with the words ("" matches any word: the line must have that many).
bool startsWith(const Fields& w, const std::vector<std::string_view>& words) {
    if (w.size() < words.size()) return false;
    for (std::size_t k = 0; k < words.size(); ++k)
        if (!words[k].empty() && w[k] != words[k]) return false;
    return true;
}

}  // namespace

OutFileData readOutFile(const import::TextFile& f) {
    OutFileData out;
    bool haveG = false;
    for (std::size_t i = 0; i < f.lines(); ++i) {
        if (f.line(i).find("Output from") != std::string_view::npos) break;  // the header ends; results follow
        const Fields w = f.fields(i);
        if (w.empty()) continue;
        for (const HeaderLine& h : headerLines) {
            if (!startsWith(w, h.words) || (h.ofABody && out.bodies.empty())) continue;
            h.read(f, i, w, out);
            haveG = haveG || h.read == readGravity;
            break;
        }
    }
    if (!haveG)
        throw InputError({f.name(), 0, 0, ""},
                         "found no 'Gravity:' line in the header, expected WAMIT's run log "
                         "with 'Gravity: g  Length scale: ULEN' (or leave out -out)");
    return out;
}

}  // namespace ofreq::import::wamit
