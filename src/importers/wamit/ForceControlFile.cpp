#include "importers/wamit/ForceControlFile.hpp"

#include <cmath>
#include <optional>

#include "core/Text.hpp"

namespace ofreq::import::wamit {

namespace {

// Fortran list-directed records over a TextFile: values in order, a record continuing on the next lines
// when it needs more values, the rest of a record's last line ignored.
class Records {
public:
    explicit Records(const import::TextFile& f) : f_(f) { advance(1); }

    double number(const std::string& what) {
        if (field_ >= fields_.size()) advance(line_ + 1);
        if (line_ >= f_.lines())
            f_.fail(f_.lines() ? f_.lines() - 1 : 0,
                    "found the end of the file, expected " + what + " (a truncated file?)");
        const std::string_view t = fields_[field_];
        double v = 0;
        if (!import::parseNumber(t, v) || !std::isfinite(v))
            f_.fail(line_, "found '" + quoteInput(t) + "', expected " + what + " (a finite number)");
        ++field_;
        lastValueLine_ = line_;
        return v;
    }
    int flag(const std::string& what) {
        const std::size_t at = peekLine();
        const double v = number(what);
        if (v != 0 && v != 1) f_.fail(at, "found " + quoteInput(f_.fields(at)[0]) + ", expected " + what + " (0 or 1)");
        return static_cast<int>(v);
    }
    void endRecord() { field_ = fields_.size(); }
    std::size_t lastValueLine() const { return lastValueLine_; }
    // Fields of the next record's first line without consuming it (empty at the end of the file).
    std::vector<std::string_view> peekRecord() const {
        if (field_ < fields_.size()) return {fields_.begin() + static_cast<long>(field_), fields_.end()};
        const std::size_t l = nextDataLine(line_ + 1);
        return l < f_.lines() ? f_.fields(l) : std::vector<std::string_view>{};
    }
    std::size_t peekLine() const { return field_ < fields_.size() ? line_ : nextDataLine(line_ + 1); }

private:
    std::size_t nextDataLine(std::size_t from) const {
        while (from < f_.lines() && f_.fields(from).empty()) ++from;
        return from;
    }
    void advance(std::size_t from) {
        line_ = nextDataLine(from);
        fields_ = line_ < f_.lines() ? f_.fields(line_) : std::vector<std::string_view>{};
        field_ = 0;
    }
    const import::TextFile& f_;
    std::size_t line_ = 0, field_ = 0, lastValueLine_ = 0;
    std::vector<std::string_view> fields_;
};

ForceControl::Matrix readMatrix(Records& in, int n, const std::string& flagName, const std::string& name) {
    ForceControl::Matrix m;
    m.flagLine = in.peekLine();
    if (in.flag(flagName) == 0) {
        in.endRecord();
        return m;
    }
    in.endRecord();
    m.value = MatrixX::Zero(n, n);
    for (int i = 0; i < n; ++i) {
        for (int j = 0; j < n; ++j) {
            m.value(i, j) = in.number(name + "(" + std::to_string(i + 1) + "," + std::to_string(j + 1) + ") of the " +
                                      std::to_string(n) + "x" + std::to_string(n) + " matrix");
            if (j == 0) m.rowLines.push_back(in.lastValueLine());
        }
        in.endRecord();
    }
    m.firstLine = m.rowLines.front();
    m.lastLine = in.lastValueLine();
    return m;
}

}  // namespace

ForceControl readForceControlFile(const import::TextFile& f, int bodies, const RunConfig& config) {
    ForceControl out;
    Records in(f);
    // IOPTN: the output options of the run, not needed here.
    in.number("IOPTN(1)");
    in.endRecord();

    const std::optional<int> ialtfrc = config.integer("IALTFRC");
    if (ialtfrc) {
        out.form = *ialtfrc;
        out.formSource = config.describe("IALTFRC");
    } else {
        // Form 2: RHO, then the XCG record(s), then IMASS (one number). Form 1: VCG, then 3 records of 3.
        Records probe = in;
        probe.number("RHO or VCG");
        probe.endRecord();
        for (int k = 0; k < 3 * bodies; ++k) probe.number("XCG YCG ZCG");
        probe.endRecord();
        out.form = probe.peekRecord().size() == 1 ? 2 : 1;
        out.formSource = std::string("IALTFRC not set in a configuration file; the layout of ") + f.name() +
                         " is alternative form " + std::to_string(out.form);
    }
    if (out.form == 1) {
        out.rhoLine = in.peekLine();  // the first VCG
        for (int b = 0; b < bodies; ++b) {
            out.vcg.push_back(in.number("VCG of body " + std::to_string(b + 1)));
            in.endRecord();
            Matrix3 r;
            for (int i = 0; i < 3; ++i) {
                for (int j = 0; j < 3; ++j)
                    r(i, j) = in.number("XPRDCT(" + std::to_string(i + 1) + "," + std::to_string(j + 1) + ") of body " +
                                        std::to_string(b + 1));
                in.endRecord();
            }
            out.radii.push_back(r);
        }
        return out;
    }
    if (out.form != 2)
        f.fail(in.peekLine(), "found IALTFRC=" + std::to_string(out.form) + " (" + out.formSource +
                                  "), expected alternative form 2 (IALTFRC=2)");

    out.rhoLine = in.peekLine();
    out.rho = in.number("RHO");
    if (!(out.rho > 0)) f.fail(out.rhoLine, "found RHO " + quoteInput(f.fields(out.rhoLine)[0]) + ", expected RHO > 0");
    in.endRecord();
    out.cgLine = in.peekLine();
    for (int b = 0; b < bodies; ++b) {
        Vector3 c;
        for (int k = 0; k < 3; ++k)
            c(k) = in.number(std::string(k == 0   ? "XCG"
                                         : k == 1 ? "YCG"
                                                  : "ZCG") +
                             " of body " + std::to_string(b + 1) + " (one triple per body, " + std::to_string(bodies) +
                             " bodies)");
        out.cg.push_back(c);
    }
    in.endRecord();
    const int n = 6 * bodies;
    out.mass = readMatrix(in, n, "IMASS", "EXMASS");
    out.damping = readMatrix(in, n, "IDAMP", "EXDAMP");
    out.stiffness = readMatrix(in, n, "ISTIF", "EXSTIF");
    return out;
}

}  // namespace ofreq::import::wamit
