#include "importers/ImporterMain.hpp"

#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <iostream>
#include <new>

#include "core/CaseLock.hpp"
#include "core/CaseTransaction.hpp"
#include "core/Errors.hpp"
#include "core/Names.hpp"
#include "core/Text.hpp"
#include "importers/TextFile.hpp"

namespace ofreq::import {
namespace fs = std::filesystem;

namespace {

[[noreturn]] void optionError(const std::string& option, const std::string& message) {
    throw InputError({"", 0, 0, option}, message);
}

// The words of a list option: '(' ')' ',' and blanks separate them.
// An option value's tokens: '(' and ')' each on their own, and the words between blanks and parentheses.
std::vector<std::string> listTokens(const std::string& text) {
    std::vector<std::string> out;
    std::string cur;
    for (char c : text) {
        if (c == '(' || c == ')' || std::isspace(static_cast<unsigned char>(c))) {
            if (!cur.empty()) out.push_back(cur);
            cur.clear();
            if (c == '(' || c == ')') out.emplace_back(1, c);
        } else {
            cur += c;
        }
    }
    if (!cur.empty()) out.push_back(cur);
    return out;
}

// Whether a token is meant as a number (a body name starts with a letter or '_', core/Names): what starts like
// one, and nan and inf, which are then refused as not finite rather than taken for a body's name.
bool looksNumeric(const std::string& t) {
    if (t.empty()) return false;
    if (std::isdigit(static_cast<unsigned char>(t[0])) || t[0] == '+' || t[0] == '-' || t[0] == '.') return true;
    std::string lower;
    for (char c : t) lower += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return lower == "nan" || lower == "inf" || lower == "infinity";
}

// 'NAME (x y z)': a -referencePoint value that starts with a body's name (given once per body).
bool namedPoint(const std::vector<std::string>& tokens) {
    return !tokens.empty() && tokens.front() != "(" && !looksNumeric(tokens.front());
}

bool finiteNumber(const std::string& s, double& v) {
    return parseNumber(s, v) && std::isfinite(v);
}

// Plausibility bounds on the physical constants and points an importer is given (docs/importers/README.md): a
// value outside them is a typo or a unit slip (-rho 1.025 in t/m^3, -g 9810 in mm/s^2), and far outside them it
// overflows or underflows the SI conversion (rho 1e-320 is subnormal, a coordinate of 1e308 squares to inf).
struct OptionBounds {
    double min, max;
    const char* expected;  // "a water density from 1 to 1e5 kg/m^3"
};
constexpr OptionBounds rhoBounds{1, 1e5, "a water density from 1 to 1e5 kg/m^3"};
constexpr OptionBounds gBounds{0.1, 100, "a gravity from 0.1 to 100 m/s^2"};
constexpr double maxCoordinate = 1e6;  // m: a reference point within 1000 km of the origin

double parseBoundedOption(const std::string& option, const std::string& text, const OptionBounds& b) {
    const double v = parsePositiveOption(option, text);
    if (v < b.min || v > b.max) optionError(option, "found '" + quoteInput(text) + "', expected " + b.expected);
    return v;
}

bool takes(const ImporterSpec& spec, const std::string& option) {
    return std::find(spec.shared.begin(), spec.shared.end(), option) != spec.shared.end();
}

std::string optionList(const ImporterSpec& spec) {
    std::string s = "-case";
    for (const std::string& o : spec.shared) s += " " + o;
    for (const ImporterOption& o : spec.options) s += " " + o.name;
    return s + " -symmetry -help -version";
}

// The shared option `a` (one isShared accepts) with its value.
void setShared(ImporterCommandLine& cl, const std::string& a, const std::string& value) {
    ImportRequest& r = cl.request;
    if (a == "-case") {
        r.caseDir = value;
    } else if (a == "-symmetry") {
        r.symmetry = parseSymmetryOption(value);
    } else if (a == "-bodies" || a == "-body") {
        if (!r.bodiesOption.empty()) optionError(a, "found " + r.bodiesOption + " and " + a + ", expected one of them");
        r.bodies = a == "-body" ? std::vector<std::string>{value} : parseNameList(value, a);
        if (a == "-body") checkKeywordPathName(value, {"", 0, 0, a}, "body");
        r.bodiesOption = a;
    } else if (a == "-referencePoint" || a == "-referencePoints") {
        if (a == "-referencePoints")
            cl.notes.note(
                "note: -referencePoints is spelt -referencePoint now (one spelling in every importer); the "
                "old spelling still works");
        std::vector<ReferencePoint> points = parsePointList(value, "-referencePoint");
        const bool named = !points.front().body.empty();
        if (!r.referencePoints.empty() && (!named || r.referencePoints.front().body.empty()))
            optionError("-referencePoint", "found '" + quoteInput(value) + "' after another -referencePoint, " +
                                               "expected one list '((x y z) ...)' or 'NAME (x y z)' once per body");
        r.referencePoints.insert(r.referencePoints.end(), points.begin(), points.end());
    } else if (a == "-rho") {
        r.rho = parseBoundedOption(a, value, rhoBounds);
    } else if (a == "-g") {
        r.g = parseBoundedOption(a, value, gBounds);
    }
}

const ImporterOption* ownOption(const ImporterSpec& spec, const std::string& a) {
    for (const ImporterOption& o : spec.options)
        if (o.name == a) return &o;
    return nullptr;
}

// What the value of option `a` is, as -help names it.
std::string optionValueName(const ImporterSpec& spec, const std::string& a) {
    if (const ImporterOption* own = ownOption(spec, a)) return own->argument;
    static const std::pair<const char*, const char*> shared[] = {
        {"-case", "DIR"},
        {"-symmetry", "xz"},
        {"-bodies", "'(a b ...)'"},
        {"-body", "NAME"},
        {"-rho", "R (kg/m^3)"},
        {"-g", "G (m/s^2)"},
        {"-referencePoint", "'((x y z) ...)' or 'NAME (x y z)'"},
        {"-referencePoints", "'((x y z) ...)' or 'NAME (x y z)'"}};
    for (const auto& [name, value] : shared)
        if (a == name) return value;
    return "its value";
}

// Whether `a` is a shared option this importer takes.
bool isShared(const ImporterSpec& spec, const std::string& a) {
    return a == "-case" || a == "-symmetry" || takes(spec, a == "-referencePoints" ? "-referencePoint" : a);
}

// Creates the missing folders of the case (mkdir -p, one level at a time) and, unless kept, removes exactly the
// folders this process made: a failed or interrupted import leaves no folder behind. A folder another process made
// in the meantime (mkdir found it there) is never this process's to remove; the case folder goes only while this
// process holds its lock and it holds nothing but the lock file, so that a concurrent writer's work is never
// removed (it holds the lock, or its files are there).
class CreatedCase {
public:
    explicit CreatedCase(const fs::path& caseDir) {
        fs::path p, last;
        for (const fs::path& part : caseDir) {
            p /= part;
            if (part.empty() || part == "." || part == ".." || part == "/") continue;
            last = p;
            if (::mkdir(p.c_str(), 0777) == 0) {
                created_.push_back(p);
                continue;
            }
            const int err = errno;
            std::error_code ec;
            if (err == EEXIST && fs::is_directory(p, ec)) continue;
            const std::string why = err == EEXIST ? "it is not a folder" : std::strerror(err);
            removeCreated();
            throw std::runtime_error("cannot create the case folder " + quoteInput(p.string()) + ": " + why);
        }
        caseCreated_ = !created_.empty() && created_.back() == last;
        setSignalCleanup(&CreatedCase::cleanup, this);
    }
    CreatedCase(const CreatedCase&) = delete;
    CreatedCase& operator=(const CreatedCase&) = delete;
    ~CreatedCase() {
        setSignalCleanup(nullptr, nullptr);
        if (!kept_) removeCreated();
    }
    bool created() const { return !created_.empty(); }
    void keep() { kept_ = true; }

private:
    static void cleanup(void* self) { static_cast<CreatedCase*>(self)->removeCreated(); }
    static bool onlyLockFile(const fs::path& dir) {
        std::error_code ec;
        bool lock = false;
        for (const fs::directory_entry& e : fs::directory_iterator(dir, ec)) {
            if (e.path().filename() != caseLockName) return false;
            lock = true;
        }
        return lock && !ec;
    }
    void removeCreated() noexcept {
        if (created_.empty()) return;
        try {
            // An empty case folder goes by rmdir alone (which fails if anything appears in it meanwhile); one that
            // holds the lock file only goes while this process holds that lock.
            const fs::path& caseDir = created_.back();
            if (caseCreated_ && onlyLockFile(caseDir)) {
                const CaseLock lock(caseDir);  // throws when another process writes the case: it is theirs now
                if (!onlyLockFile(caseDir)) return;
                ::unlink((caseDir / caseLockName).c_str());
            }
        } catch (...) {
            return;
        }
        for (auto p = created_.rbegin(); p != created_.rend(); ++p)
            if (::rmdir(p->c_str()) != 0) break;  // not empty: someone else's now
        created_.clear();
    }
    std::vector<fs::path> created_;  // the folders this process made, outermost first
    bool caseCreated_ = false;       // the case folder itself among them
    bool kept_ = false;
};

// A -case that is a file, or whose path passes a link to a missing destination (which mkdir reports as "File
// exists"), is refused before anything is read.
void checkCasePath(const fs::path& caseDir) {
    std::error_code ec;
    fs::path p;
    for (const fs::path& part : caseDir) {
        p /= part;
        if (part.empty() || part == "." || part == ".." || part == "/") continue;
        if (fs::symlink_status(p, ec).type() == fs::file_type::symlink && !fs::exists(p, ec))
            optionError("-case", "found " + quoteInput(p.string()) + ", a link to the missing " +
                                     quoteInput(fs::read_symlink(p, ec).string()) + ", expected a case directory");
    }
    if (fs::exists(caseDir, ec) && !fs::is_directory(caseDir, ec))
        optionError("-case", "found the file " + quoteInput(caseDir.string()) + ", expected a case directory");
}

// The targets of the write that are there already: what the log says the write replaced.
std::vector<std::string> replacedTargets(const fs::path& caseDir, const ImportedCase& c) {
    std::vector<std::string> targets;
    for (const HydroDatabase& db : c.databases) targets.push_back("constant/hydroData/" + db.name);
    if (!c.bodies.empty()) targets.push_back("constant/bodies");
    if (!c.forces.empty()) targets.push_back("constant/forces");
    std::vector<std::string> out;
    std::error_code ec;
    for (const std::string& t : targets) {
        const fs::file_status st = fs::symlink_status(caseDir / t, ec);
        if (st.type() == fs::file_type::not_found || ec) continue;
        out.push_back(st.type() == fs::file_type::directory ? t + " (a folder, with all it held)" : t);
    }
    return out;
}

void writeCase(const ImportRequest& r, const ImportedCase& c, const Log& log) {
    std::cout << '\n';
    checkFiniteImport(c);  // before any folder is made
    const std::vector<std::string> replaced = replacedTargets(r.caseDir, c);
    CreatedCase folder(r.caseDir);
    const std::vector<std::string> written = writeImportedCase(r.caseDir, c, c.header);
    folder.keep();
    // Said once the write has committed: a write that fails leaves the case as it was and created nothing.
    if (folder.created()) std::cout << "created the case directory " << r.caseDir.string() << '\n';
    for (const std::string& t : replaced) std::cout << "replaced " << t << '\n';
    for (const std::string& w : written) std::cout << "wrote " << w << '\n';
    const std::size_t warnings = log.warnings().size();
    if (warnings) std::cout << warnings << (warnings == 1 ? " warning" : " warnings") << '\n';
    std::cout << controlDictLogLine(written) << '\n';
}

int run(int argc, char** argv, const ImporterSpec& spec, const ImportFunction& import) {
    const ImporterCommandLine cl = parseImporterCommandLine(std::vector<std::string>(argv + 1, argv + argc), spec);
    if (cl.help) {
        std::cout << spec.usage;
        return 0;
    }
    if (cl.version) {
        std::cout << spec.app << " " << OFREQ_VERSION << '\n';
        return 0;
    }
    const ImportRequest& r = cl.request;
    std::cout << spec.app << " " << OFREQ_VERSION << ": " << spec.title << "\ncase: " << r.caseDir.string() << '\n'
              << spec.inputLabel << ": " << r.input << "\n\n";
    checkCasePath(r.caseDir);
    Log log = cl.notes;
    ImportedCase c;
    try {
        c = import(r, log);
        noteLines(log, declareSymmetry(c, r.symmetry));
    } catch (...) {
        log.print(std::cout);  // what was read before the error
        throw;
    }
    log.print(std::cout);
    writeCase(r, c, log);
    std::cout << "End\n";
    return 0;
}

}  // namespace

double parsePositiveOption(const std::string& option, const std::string& text) {
    double v = 0;
    if (!finiteNumber(text, v) || !(v > 0))
        optionError(option, "found '" + quoteInput(text) + "', expected a positive number");
    return v;
}

std::vector<std::string> parseNameList(const std::string& text, const std::string& option) {
    std::vector<std::string> names = listTokens(text);
    if (!names.empty() && names.front() == "(" && names.back() == ")")
        names = std::vector<std::string>(names.begin() + 1, names.end() - 1);
    for (const std::string& n : names)
        if (n == "(" || n == ")")
            optionError(option, "found '" + quoteInput(text) + "', expected a list of names '(a b ...)'");
    if (names.empty()) optionError(option, "found an empty list, expected at least one name '(a b ...)'");
    for (std::size_t i = 0; i < names.size(); ++i) {
        // The one name rule of every importer (core/Names): a body name becomes constant/hydroData/<name> and a
        // keyword of constant/bodies.
        checkKeywordPathName(names[i], {"", 0, 0, option}, "body");
        for (std::size_t j = 0; j < i; ++j)
            if (names[j] == names[i])
                optionError(option, "found the body name '" + names[i] + "' twice, expected distinct names");
    }
    return names;
}

namespace {

// The tokens of a -referencePoint value, read left to right into points of three numbers each.
class PointTokens {
public:
    PointTokens(const std::string& text, const std::string& option)
        : text_(text), option_(option), t_(listTokens(text)) {}

    [[noreturn]] void bad() const {
        std::size_t numbers = 0;
        for (const std::string& w : t_) numbers += w != "(" && w != ")" && looksNumeric(w);
        optionError(option_, "found " + std::to_string(numbers) + " numbers in '" + quoteInput(text_) +
                                 "', expected x y z per body: '((x y z) ...)', '(x y z)' or 'NAME (x y z)' (m)");
    }

    const std::vector<std::string>& tokens() const { return t_; }
    bool at(const char* token) const { return k_ < t_.size() && t_[k_] == token; }
    bool atEnd() const { return k_ == t_.size(); }
    void seek(std::size_t k) { k_ = k; }
    std::size_t position() const { return k_; }
    const std::string& take() { return t_[k_++]; }

    Vector3 point(bool parenthesised) {
        if (parenthesised) expect("(");
        Vector3 p;
        for (int c = 0; c < 3; ++c) p[c] = number();
        if (parenthesised) expect(")");
        return p;
    }

private:
    void expect(const char* token) {
        if (!at(token)) bad();
        ++k_;
    }

    double number() {
        double v = 0;
        if (k_ >= t_.size() || t_[k_] == "(" || t_[k_] == ")") bad();
        if (!finiteNumber(t_[k_], v))
            optionError(option_, "found '" + quoteInput(t_[k_]) + "', expected a finite number (m)");
        if (std::abs(v) > maxCoordinate)
            optionError(option_, "found '" + quoteInput(t_[k_]) + "', expected a coordinate from -1e6 to 1e6 m");
        ++k_;
        return v;
    }

    const std::string& text_;
    const std::string& option_;
    std::vector<std::string> t_;
    std::size_t k_ = 0;
};

// '((x y z) ...)': one point per body, in the order of the bodies.
std::vector<ReferencePoint> pointPerBody(PointTokens& p) {
    const std::vector<std::string>& t = p.tokens();
    if (t.size() < 2 || t.front() != "(" || t.back() != ")") p.bad();
    std::vector<ReferencePoint> out;
    for (p.seek(1); p.position() + 1 < t.size();) out.push_back({"", p.point(true)});
    if (out.empty() || p.position() + 1 != t.size()) p.bad();  // the outer ')' is the last token, after whole points
    p.seek(t.size());
    return out;
}

}  // namespace

// '((x y z) ...)' (the bodies in order), '(x y z)' or 'x y z' (one point), or 'NAME (x y z)' / 'NAME x y z'.
std::vector<ReferencePoint> parsePointList(const std::string& text, const std::string& option) {
    PointTokens p(text, option);
    const std::vector<std::string>& t = p.tokens();
    std::vector<ReferencePoint> out;
    const std::string name = namedPoint(t) ? p.take() : std::string();
    if (!name.empty() || t.size() == 3 || (t.size() == 5 && t[0] == "("))  // one point
        out.push_back({name, p.point(p.at("("))});
    else
        out = pointPerBody(p);
    if (!p.atEnd()) p.bad();
    return out;
}

namespace {

// The importer's one argument (PREFIX, FILE.nc, ...), or an error for an unknown option or a second argument.
void setInput(ImporterCommandLine& cl, const ImporterSpec& spec, const std::string& a) {
    if (a.empty())  // '' (an unset shell variable): taken for no argument, a later one would silently win
        optionError("", "found an empty argument, expected the " + spec.inputName + " (" + spec.app + " -help)");
    if (a.size() > 1 && a[0] == '-')
        optionError("", "found the unknown option " + quoteInput(a) + ", expected one of " + optionList(spec) + " (" +
                            spec.app + " -help lists them)");
    if (!cl.request.input.empty())
        optionError("", "found a second " + spec.inputName + " '" + quoteInput(a) + "' after '" +
                            quoteInput(cl.request.input) + "', expected one");
    // The path is written into the case files (the header comment, the hydroData metadata strings): a control
    // character or a quote in it would break them (review of issue 8).
    for (char c : a)
        if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f || c == '"' || c == '\\')
            optionError("", "found the " + spec.inputName + " '" + quoteInput(a) +
                                "' with a control character, a quote or a backslash, expected a path without them "
                                "(it is written into the case files)");
    cl.request.input = a;
}

// 'NAME (x y z)' is given once per body; every other option once (a repeat was silently last-wins).
void seenOnce(OptionsGivenOnce& once, const std::string& a, const std::string& value) {
    if (a != "-referencePoint" && a != "-referencePoints") return once.seen(a, value);
    if (!namedPoint(listTokens(value))) once.seen("-referencePoint", value, a);
}

}  // namespace

ImporterCommandLine parseImporterCommandLine(const std::vector<std::string>& args, const ImporterSpec& spec) {
    ImporterCommandLine cl;
    OptionsGivenOnce once;
    for (std::size_t i = 0; i < args.size(); ++i) {
        const std::string& a = args[i];
        cl.help = a == "-help" || a == "--help" || a == "-h";
        cl.version = a == "-version" || a == "--version";
        if (cl.help || cl.version) return cl;
        const ImporterOption* own = ownOption(spec, a);
        if (!own && !isShared(spec, a)) {
            setInput(cl, spec, a);
            continue;
        }
        const bool flag = own && own->argument.empty();
        if (!flag && i + 1 >= args.size()) optionError(a, "found nothing after it, expected its value");
        const std::string value = flag ? "" : args[++i];
        // '' (an unset shell variable) would be the current directory for -case and no file for -frc or -out.
        if (!flag && value.empty())
            optionError(a, "found an empty value, expected " + optionValueName(spec, a) + " (" + spec.app + " -help)");
        seenOnce(once, a, value);
        if (own)
            own->set(value);
        else
            setShared(cl, a, value);
    }
    if (cl.request.input.empty()) optionError("", spec.missingInput + " (" + spec.app + " -help)");
    return cl;
}

int importerMain(int argc, char** argv, const ImporterSpec& spec, const ImportFunction& import) {
    try {
        return run(argc, argv, spec, import);
    } catch (const std::bad_alloc&) {
        std::cerr << spec.app << ": error: out of memory\n";
    } catch (const std::exception& e) {
        std::cerr << spec.app << ": error: " << e.what() << '\n';
    }
    return 1;
}

std::vector<Vector3> referencePointsByBody(const std::vector<ReferencePoint>& points,
                                           const std::vector<std::string>& names) {
    std::vector<Vector3> out;
    if (points.empty() || points.front().body.empty()) {
        for (const ReferencePoint& p : points) out.push_back(p.point);
        return out;
    }
    std::string known;
    for (const std::string& n : names) known += (known.empty() ? "" : " ") + n;
    std::vector<const ReferencePoint*> byBody(names.size(), nullptr);
    for (const ReferencePoint& p : points) {
        const auto it = std::find(names.begin(), names.end(), p.body);
        if (it == names.end())
            optionError("-referencePoint",
                        "found the body " + quoteInput(p.body) + ", expected one of (" + known + ")");
        const std::size_t b = static_cast<std::size_t>(it - names.begin());
        if (byBody[b]) optionError("-referencePoint", "found two points for body " + p.body + ", expected one");
        byBody[b] = &p;
    }
    for (std::size_t b = 0; b < names.size(); ++b) {
        if (!byBody[b])
            optionError("-referencePoint", "found no point for body " + names[b] +
                                               ", expected 'NAME (x y z)' for "
                                               "each of (" +
                                               known + ")");
        out.push_back(byBody[b]->point);
    }
    return out;
}

}  // namespace ofreq::import
