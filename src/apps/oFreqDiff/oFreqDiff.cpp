// oFreqDiff: compares the response files of two cases' frequency folders numerically.
// Exit status: 0 when all agree, 1 when they differ, 2 when an input cannot be read.
#include <cmath>
#include <iostream>
#include <string>

#include "apps/oFreqDiff/ResponseSet.hpp"
#include "core/Errors.hpp"
#include "core/NumberFormat.hpp"

namespace {

using namespace ofreq::diff;

const char* usage =
    "Usage: oFreqDiff CASE_A CASE_B [-rtol R] [-atol A] [-help]\n"
    "\n"
    "Compares every response file (class bodyResponse) in the frequency folders of CASE_A and CASE_B.\n"
    "Two complex entries a and b agree when |a - b| <= atol * scale + rtol * max(|a|, |b|), where scale is\n"
    "the largest |value| of that quantity, body and DOF over all frequencies and directions of both cases\n"
    "(so round-off on an entry that is near zero next to its DOF's peak is not reported).\n"
    "Frequencies and directions must match to rtol; the folders, files, bodies and DOFs must be the same.\n"
    "Defaults: -rtol 1e-6 -atol 1e-9. Reports the worst entry.\n"
    "Exit status: 0 agree, 1 differ, 2 unreadable input.\n";

struct Worst {
    double ratio = -1;
    std::string where;
    std::complex<double> a, b;
};

std::string num(double x) {
    return ofreq::formatG(x, 12);
}  // oFreqDiff's reports: 12 significant digits

std::string cnum(std::complex<double> z) {
    return "(" + num(z.real()) + " " + num(z.imag()) + ")";
}

// The comparison of two response sets: differences of structure (folders, files, bodies, DOFs, grids) listed,
// values compared entry by entry against the tolerance, the worst entry kept.
class Comparison {
public:
    Comparison(const ResponseSet& A, const ResponseSet& B, double rtol, double atol)
        : A_(A), B_(B), rtol_(rtol), atol_(atol) {}

    int run() {
        for (const auto& [folder, files] : A_)
            if (!B_.count(folder)) structural_.push_back("frequency folder " + folder + " is only in CASE_A");
        for (const auto& [folder, files] : B_)
            if (!A_.count(folder)) structural_.push_back("frequency folder " + folder + " is only in CASE_B");
        quantityScales();
        for (const auto& [folder, filesA] : A_) {
            const auto itB = B_.find(folder);
            if (itB != B_.end()) compareFolder(folder, filesA, itB->second);
        }
        return report();
    }

private:
    using Files = std::map<std::string, ResponseFile>;  // one frequency folder: quantity -> file

    // The scale of atol: the largest |value| per quantity/body/dof over both cases.
    void quantityScales() {
        for (const ResponseSet* S : {&A_, &B_})
            for (const auto& [folder, files] : *S)
                for (const auto& [q, f] : files)
                    for (const auto& [body, r] : f.bodies)
                        for (const auto& row : r.value)
                            for (std::size_t k = 0; k < row.size() && k < r.dofs.size(); ++k) {
                                double& s = scale_[q + "/" + body + "/" + r.dofs[k]];
                                if (std::isfinite(std::abs(row[k]))) s = std::max(s, std::abs(row[k]));
                            }
    }

    void compareFolder(const std::string& folder, const Files& filesA, const Files& filesB) {
        for (const auto& [q, fb] : filesB)
            if (!filesA.count(q)) structural_.push_back(folder + "/" + q + " is only in CASE_B");
        for (const auto& [q, fa] : filesA) {
            const auto jt = filesB.find(q);
            if (jt == filesB.end()) {
                structural_.push_back(folder + "/" + q + " is only in CASE_A");
                continue;
            }
            compareFile(folder, q, fa, jt->second);
        }
    }

    void compareFile(const std::string& folder, const std::string& q, const ResponseFile& fa, const ResponseFile& fb) {
        const std::string at = folder + "/" + q;
        ++filesCompared_;
        if (!(std::abs(fa.frequency - fb.frequency) <=
              rtol_ * std::max(std::abs(fa.frequency), std::abs(fb.frequency))))
            structural_.push_back(at + ": frequency " + num(fa.frequency) + " in CASE_A, " + num(fb.frequency) +
                                  " in CASE_B");
        if (fa.directions.size() != fb.directions.size()) {
            structural_.push_back(at + ": " + std::to_string(fa.directions.size()) + " directions in CASE_A, " +
                                  std::to_string(fb.directions.size()) + " in CASE_B");
            return;
        }
        for (std::size_t j = 0; j < fa.directions.size(); ++j)
            if (!(std::abs(fa.directions[j] - fb.directions[j]) <= 1e-9 + rtol_ * std::abs(fa.directions[j])))
                structural_.push_back(at + ": direction " + num(fa.directions[j]) + " in CASE_A, " +
                                      num(fb.directions[j]) + " in CASE_B");
        for (const auto& [body, rb] : fb.bodies)
            if (!fa.bodies.count(body)) structural_.push_back(at + ": body " + body + " is only in CASE_B");
        for (const auto& [body, ra] : fa.bodies) {
            const auto kt = fb.bodies.find(body);
            if (kt == fb.bodies.end()) {
                structural_.push_back(at + ": body " + body + " is only in CASE_A");
                continue;
            }
            const BodyResponse& rb = kt->second;
            if (ra.dofs != rb.dofs) {
                structural_.push_back(at + ": body " + body + " has different dofs");
                continue;
            }
            compareValues(folder, q, fa, body, ra, rb);
        }
    }

    // |a - b| against atol * scale + rtol * max(|a|, |b|) for every direction and DOF of one body.
    void compareValues(const std::string& folder, const std::string& q, const ResponseFile& fa, const std::string& body,
                       const BodyResponse& ra, const BodyResponse& rb) {
        for (std::size_t j = 0; j < ra.value.size() && j < rb.value.size(); ++j)
            for (std::size_t k = 0; k < ra.dofs.size(); ++k) {
                const auto a = ra.value[j][k], b = rb.value[j][k];
                const double s = scale_[q + "/" + body + "/" + ra.dofs[k]];
                const double tol = atol_ * s + rtol_ * std::max(std::abs(a), std::abs(b));
                const double err = std::abs(a - b);
                double ratio = tol > 0 ? err / tol : (err > 0 ? INFINITY : 0.0);
                if (!std::isfinite(std::abs(a)) || !std::isfinite(std::abs(b))) ratio = INFINITY;
                ++entries_;
                if (ratio > worst_.ratio || (std::isnan(worst_.ratio))) {
                    worst_.ratio = ratio;
                    worst_.a = a;
                    worst_.b = b;
                    worst_.where = "frequency " + folder + " rad/s, direction " + num(fa.directions[j]) +
                                   " deg, body " + body + ", dof " + ra.dofs[k] + ", " + q;
                }
            }
    }

    int report() const {
        for (const std::string& s : structural_) std::cout << "differs: " << s << '\n';
        if (worst_.ratio >= 0)
            std::cout << "worst entry: " << worst_.where << ": CASE_A " << cnum(worst_.a) << ", CASE_B "
                      << cnum(worst_.b) << ", |A-B| = " << num(std::abs(worst_.a - worst_.b)) << " ("
                      << num(worst_.ratio) << " x tolerance)\n";
        std::cout << "compared " << entries_ << " entries in " << filesCompared_ << " files\n";
        const bool differ = !structural_.empty() || worst_.ratio > 1 || std::isnan(worst_.ratio);
        std::cout << (differ ? "the cases differ\n" : "the cases agree\n");
        return differ ? 1 : 0;
    }

    const ResponseSet& A_;
    const ResponseSet& B_;
    const double rtol_, atol_;
    std::map<std::string, double> scale_;
    std::vector<std::string> structural_;
    Worst worst_;
    std::size_t entries_ = 0, filesCompared_ = 0;
};

int compare(const ResponseSet& A, const ResponseSet& B, double rtol, double atol) {
    return Comparison(A, B, rtol, atol).run();
}

bool parseTolerance(const char* s, double& out) {
    char* end = nullptr;
    out = std::strtod(s, &end);
    return end && *end == '\0' && std::isfinite(out) && out >= 0;
}

}  // namespace

int main(int argc, char** argv) {
    std::vector<std::string> cases;
    double rtol = 1e-6, atol = 1e-9;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        if (a == "-help" || a == "--help" || a == "-h") {
            std::cout << usage;
            return 0;
        }
        if ((a == "-rtol" || a == "-atol") && i + 1 < argc) {
            if (!parseTolerance(argv[++i], a == "-rtol" ? rtol : atol)) {
                std::cerr << "oFreqDiff: error: " << a << " needs a number >= 0, found " << argv[i] << '\n';
                return 2;
            }
            continue;
        }
        if (!a.empty() && a[0] == '-') {
            std::cerr << "oFreqDiff: error: unknown option " << a << " (oFreqDiff -help lists the options)\n";
            return 2;
        }
        cases.push_back(a);
    }
    if (cases.size() != 2) {
        std::cerr << "oFreqDiff: error: expected two case directories (oFreqDiff -help)\n";
        return 2;
    }
    try {
        const ResponseSet A = readResponseSet(cases[0]);
        const ResponseSet B = readResponseSet(cases[1]);
        if (A.empty()) {
            std::cerr << "oFreqDiff: error: " << cases[0] << " has no frequency folders\n";
            return 2;
        }
        if (B.empty()) {
            std::cerr << "oFreqDiff: error: " << cases[1] << " has no frequency folders\n";
            return 2;
        }
        return compare(A, B, rtol, atol);
    } catch (const std::exception& e) {
        std::cerr << "oFreqDiff: error: " << e.what() << '\n';
        return 2;
    }
}
