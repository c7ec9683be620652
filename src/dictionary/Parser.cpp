#include "dictionary/Parser.hpp"

#include <new>

#include "core/RegularFile.hpp"
#include "core/Text.hpp"
#include "dictionary/Lexer.hpp"

namespace ofreq::dict {
namespace fs = std::filesystem;

namespace {

// The displayed name of a file included from `from`: relative to the case where possible.
std::string displayNameOf(const std::string& includerDisplay, const std::string& target) {
    const fs::path base = fs::path(includerDisplay).parent_path();
    return (base / target).lexically_normal().generic_string();
}

class Parser {
public:
    Parser(std::shared_ptr<SourceSet> sources, const fs::path& caseDir) : sources_(std::move(sources)) {
        caseRoot_ = caseRootOf(caseDir);
    }

    // The top-level file: like an #include, it must lie inside the case once symlinks are followed.
    const SourceFile& readCaseFile(const fs::path& caseDir, const std::string& relativePath) {
        const SourceLocation where{relativePath, 0, 0, ""};
        checkInsideCaseFile(caseRoot_, caseDir, relativePath, where);
        return read(caseDir / relativePath, relativePath, where);
    }

    // Reads a file (the top-level one or an include) through readRegularFile (regular files only, bounded size)
    // into the source set, within maxParseBytes for the whole parse.
    const SourceFile& read(const fs::path& path, const std::string& display, const SourceLocation& where) {
        std::error_code ec;
        const std::uintmax_t size = fs::file_size(path, ec);
        if (!ec && size <= maxParseBytes && bytes_ + size > maxParseBytes)
            throw InputError(where,
                             "found the file " + quoteInput(display) + " (" + std::to_string(size) + " bytes) after " +
                                 std::to_string(bytes_) + " bytes of included files, expected at most " +
                                 std::to_string(maxParseBytes >> 20) + " MB read for one file with its #includes");
        std::string content = readRegularFile(path, display, where);
        bytes_ += content.size();
        return sources_->add(display, path.string(), std::move(content));
    }

    void parseFileInto(Dictionary& target, const SourceFile& file, int depth) {
        spendFileTokens(file);
        Frame frame(file, depth);
        parseBody(target, frame, /*closing=*/false, 0, 0);
        checkHeader(target);
    }

private:
    // The tokens of one file, pulled from its Lexer one at a time (the parse keeps only what entries hold).
    struct Frame {
        Lexer lexer;
        const SourceFile& file;
        int depth;
        Token ahead;       // the next token
        int lastLine = 0;  // the line of the token taken last
        Frame(const SourceFile& f, int d) : lexer(f), file(f), depth(d), ahead(lexer.next()) {}
        Token peek() const { return ahead; }
        // How many tokens come before the next ';' (or '{', '}', the end), counted on a copy of the lexer
        // without number conversion: what a long value reserves once instead of growing (a vector that doubles
        // holds its old and new storage at once, 1.5 to 2 times the value's tokens).
        std::size_t tokensToSemicolon() const {
            Lexer probe = lexer.counter();
            std::size_t n = 0;
            for (Token t = ahead; t.kind != Token::Kind::End && t.kind != Token::Kind::Invalid && !t.isPunct(';') &&
                                  !t.isPunct('{') && !t.isPunct('}');
                 t = probe.next())
                ++n;
            return n;
        }
        Token next() {
            const Token t = ahead;
            if (t.kind != Token::Kind::End) {
                lastLine = t.line;
                ahead = lexer.next();
            }
            return t;
        }
    };

    // A value of at least this many tokens reserves what it still needs (Frame::tokensToSemicolon).
    static constexpr std::size_t reserveFrom = 4096;

    // Counts the tokens of `file` against maxParseTokens before parsing it, so that a file over the limit is
    // refused before anything of it is built (a pass without number conversion: fast, and no memory).
    void spendFileTokens(const SourceFile& file) {
        Lexer lexer(file, /*convertNumbers=*/false);
        for (Token t = lexer.next(); t.kind != Token::Kind::End; t = lexer.next())
            if (++tokens_ > maxParseTokens)
                fail(t, "",
                     "found more than " + std::to_string(maxParseTokens) +
                         " tokens in one parse (a file with its #includes), expected at most " +
                         std::to_string(maxParseTokens) + " (docs/case-format.md, Limits)");
    }

    [[noreturn]] static void fail(const Token& t, const std::string& path, const std::string& message) {
        throw InputError({t.file ? t.file->displayName : std::string(), t.line, t.line, path}, message);
    }

    // A FoamFile entry at the top of a file is the header: a sub-dictionary of the OpenFOAM header keywords,
    // format ascii (oFreq reads no binary files). Its class is checked by each reader (checkClass).
    static void checkHeader(const Dictionary& d) {
        const Entry* h = d.find("FoamFile");
        if (!h) return;
        if (!h->isDict())
            throw InputError(h->location(),
                             "found FoamFile as a value, expected the header FoamFile { version 2.0; "
                             "format ascii; class ...; object ...; }");
        const Dictionary& hd = h->dict();
        hd.allowOnly({"version", "format", "arch", "class", "note", "location", "object"});
        auto oneToken = [&](const char* key, bool number) -> const Token* {
            const Entry* e = hd.find(key);
            if (!e) return nullptr;
            const auto& t = e->tokens();
            const bool ok = !e->isDict() && t.size() == 1 &&
                            (number ? t[0].kind == Token::Kind::Number : t[0].kind != Token::Kind::Punct);
            if (!ok)
                throw InputError(e->location(), std::string("found a malformed header entry, expected FoamFile { ") +
                                                    key + (number ? " 2.0; }" : " word; }"));
            return &t[0];
        };
        oneToken("version", true);
        if (const Token* f = oneToken("format", false); f && f->text != "ascii")
            fail(*f, hd.lookup("format").path(), "found format " + quoteInput(f->text) + ", expected format ascii");
        for (const char* key : {"class", "object", "location", "note", "arch"}) oneToken(key, false);
    }

    static std::string childPath(const Dictionary& d, std::string_view keyword) {
        return d.path().empty() ? std::string(keyword) : d.path() + "/" + std::string(keyword);
    }

    // Adds an entry: a later entry may override one that came from #include or $macro; two written ones
    // with the same keyword are an error.
    static void addEntry(Dictionary& d, Entry&& e) {
        if (Entry* old = d.findMutable(e.keyword())) {
            if (!old->inherited()) {
                std::string first =
                    (old->file() ? old->file()->displayName + ":" : std::string()) + std::to_string(old->firstLine());
                throw InputError(e.location(), "found the keyword " + quoteInput(e.keyword()) +
                                                   " a second time (first at " + quotePath(first) +
                                                   "), expected each keyword once per dictionary");
            }
            *old = std::move(e);
            return;
        }
        d.add(std::move(e));
    }

    // Counts `n` tokens that a $macro adds against maxMacroTokens.
    void spendMacroTokens(std::size_t n, const Token& at, const std::string& path) {
        macroTokens_ += n;
        if (macroTokens_ > maxMacroTokens)
            fail(at, path,
                 "found $" + quoteInput(at.text.substr(1)) +
                     ", which makes the macros of this file expand to more than " + std::to_string(maxMacroTokens) +
                     " tokens, expected macros that expand to less");
    }

    // What copying a dictionary costs, in tokens: an entry (its keyword, path and sub-dictionary) weighs about
    // as much memory and time as entryTokens tokens.
    static std::size_t sizeOf(const Dictionary& d) {
        constexpr std::size_t entryTokens = 8;
        std::size_t n = 0;
        for (const Entry& e : d.entries()) n += entryTokens + e.tokens().size() + (e.isDict() ? sizeOf(e.dict()) : 0);
        return n;
    }

    // $name, $outer/inner or $outer.inner: searched in the enclosing dictionaries, innermost first.
    const Entry* resolveMacro(std::string_view name, const Token& at, const std::string& path) const {
        std::vector<std::string_view> parts;
        std::size_t start = 0;
        for (std::size_t i = 0; i <= name.size(); ++i) {
            if (i == name.size() || name[i] == '/' || name[i] == '.') {
                if (i == start) fail(at, path, "found the macro $" + quoteInput(name) + ", expected $keyword");
                parts.push_back(name.substr(start, i - start));
                start = i + 1;
            }
        }
        for (auto it = scopes_.rbegin(); it != scopes_.rend(); ++it) {
            const Entry* e = (*it)->find(parts[0]);
            if (!e) continue;
            for (std::size_t k = 1; k < parts.size(); ++k) {
                if (!e->isDict()) {
                    e = nullptr;
                    break;
                }
                e = e->dict().find(parts[k]);
                if (!e) break;
            }
            if (e) return e;
        }
        fail(at, path,
             "found $" + quoteInput(name) +
                 ", expected a keyword defined before it in this or an "
                 "enclosing dictionary");
    }

    // `nesting`: how many dictionaries enclose d (bounded, so that recursion cannot overflow the stack).
    void parseBody(Dictionary& d, Frame& f, bool closing, int openLine, int nesting) {
        scopes_.push_back(&d);
        for (;;) {
            const Token& t = f.next();
            if (t.kind == Token::Kind::Invalid) fail(t, d.path(), t.invalidMessage());
            if (t.kind == Token::Kind::End) {
                if (closing)
                    fail(t, d.path(),
                         "found the end of the file, expected '}' to close the dictionary opened at line " +
                             std::to_string(openLine));
                d.setLastLine(t.line);
                break;
            }
            if (t.isPunct('}')) {
                if (!closing) fail(t, d.path(), "found '}' with no '{' to close");
                d.setLastLine(t.line);
                break;
            }
            if (t.kind != Token::Kind::Word) fail(t, d.path(), "found " + t.describe() + ", expected a keyword");
            if (t.text.front() == '#') {
                directive(d, f, t, nesting);
                continue;
            }
            if (t.text.front() == '$') {
                mergeMacro(d, f, t);
                continue;
            }
            if (t.text.size() > maxKeywordChars)
                fail(t, d.path(),
                     "found the keyword '" + quoteInput(t.text) + "', expected a keyword of at most " +
                         std::to_string(maxKeywordChars) + " characters");
            const std::string keyword(t.text);
            Entry e(keyword, t.file, t.line, childPath(d, keyword));
            const Token& v = f.peek();
            if (v.isPunct('{')) {
                if (nesting + 1 > maxNestingDepth)
                    fail(v, e.path(),
                         "found a dictionary nested " + std::to_string(nesting + 1) +
                             " levels deep, expected at most " + std::to_string(maxNestingDepth) + " levels");
                f.next();
                auto sub = std::make_unique<Dictionary>(e.path(), t.file, t.line, sources_);
                parseBody(*sub, f, true, v.line, nesting + 1);
                e.setLastLine(f.lastLine);
                e.setDict(std::move(sub));
            } else {
                parseValue(e, f, d);
            }
            addEntry(d, std::move(e));
        }
        scopes_.pop_back();
    }

    // The tokens of a value up to its ';', with '(' ')' balanced and `$macro`s expanded; a value that stops at the
    // end of the file, a '}' or a '{' is a missing ';' or ')', said so at the line where it is missing.
    void parseValue(Entry& e, Frame& f, const Dictionary& d) {
        std::vector<int> openLines;  // lines of the '(' not yet closed
        auto& out = e.tokens();
        for (;;) {
            const Token& t = f.next();
            if (t.kind == Token::Kind::Invalid) fail(t, e.path(), t.invalidMessage());
            if (t.kind == Token::Kind::End) unterminatedValue(e, t, openLines, "the end of the file");
            if (t.isPunct(';')) {
                if (!openLines.empty()) failUnclosed(e, t, openLines, "';'");
                e.setLastLine(t.line);
                return;
            }
            if (t.isPunct('(')) {
                if (openLines.size() >= static_cast<std::size_t>(maxNestingDepth))
                    fail(t, e.path(),
                         "found a list nested " + std::to_string(openLines.size() + 1) +
                             " levels deep, expected at most " + std::to_string(maxNestingDepth) + " levels");
                openLines.push_back(t.line);
            } else if (t.isPunct(')')) {
                if (openLines.empty()) fail(t, e.path(), "found ')' with no '(' to close");
                openLines.pop_back();
            } else if (t.isPunct('}')) {
                unterminatedValue(e, t, openLines, "'}'");
            } else if (t.isPunct('{')) {
                braceInsideValue(e, t);
            } else if (t.kind == Token::Kind::Word && t.text.size() > 1 && t.text.front() == '$') {
                if (expandValueMacro(e, f, d, t)) return;
                continue;
            }
            if (out.size() == out.capacity() && out.size() >= reserveFrom)
                out.reserve(out.size() + 1 + f.tokensToSemicolon());  // t, and what follows it
            out.push_back(t);
        }
    }

    [[noreturn]] static void failUnclosed(const Entry& e, const Token& t, const std::vector<int>& openLines,
                                          const char* found) {
        fail(t, e.path(),
             std::string("found ") + found + ", expected ')' to close the '(' opened at line " +
                 std::to_string(openLines.back()));
    }

    // The value ends at `found` (the end of the file, or a '}') before its ')' or ';'.
    [[noreturn]] static void unterminatedValue(const Entry& e, const Token& t, const std::vector<int>& openLines,
                                               const char* found) {
        if (!openLines.empty()) failUnclosed(e, t, openLines, found);
        const auto& out = e.tokens();
        const bool atEnd = t.kind == Token::Kind::End;
        fail(t, e.path(),
             std::string("found ") + found + ", expected ';' after the value of " + e.keyword() +
                 (atEnd || out.empty()
                      ? std::string()
                      : " (is a ';' missing at the end of line " + std::to_string(out.back().line) + "?)"));
    }

    // `mass 5 <newline> float {`: the last word is the next sub-dictionary's keyword, so the ';' is
    // missing after the token before it.
    [[noreturn]] static void braceInsideValue(const Entry& e, const Token& t) {
        const auto& out = e.tokens();
        if (out.size() < 2) fail(t, e.path(), "found '{' inside the value of " + e.keyword() + ", expected a value");
        const Token& before = out[out.size() - 2];
        throw InputError({before.file ? before.file->displayName : std::string(), before.line, before.line, e.path()},
                         "found '{' on line " + std::to_string(t.line) + " inside the value of " + e.keyword() +
                             ", expected ';' (is a ';' missing at the end of line " + std::to_string(before.line) +
                             "?)");
    }

    // `$name` inside a value: the tokens of the value `name`, or, as the whole value, a copy of the dictionary
    // `name` (true: the entry is complete).
    bool expandValueMacro(Entry& e, Frame& f, const Dictionary& d, const Token& t) {
        auto& out = e.tokens();
        const Entry* m = resolveMacro(t.text.substr(1), t, e.path());
        if (m->isDict()) {
            // `key $dict;` copies the dictionary; anywhere else a dictionary cannot stand.
            if (!out.empty() || !f.peek().isPunct(';'))
                fail(t, e.path(),
                     "found $" + quoteInput(t.text.substr(1)) +
                         ", a dictionary, inside a value; expected a value macro");
            spendMacroTokens(sizeOf(m->dict()), t, e.path());
            f.next();
            auto copy = std::make_unique<Dictionary>(m->dict());
            e.setDict(std::move(copy));
            e.rescope(d.path());
            e.setLastLine(t.line);
            return true;
        }
        spendMacroTokens(m->tokens().size(), t, e.path());
        out.insert(out.end(), m->tokens().begin(), m->tokens().end());
        return false;
    }

    // `$name;` in the place of an entry: merges the entries of dictionary `name` here.
    void mergeMacro(Dictionary& d, Frame& f, const Token& t) {
        const Entry* m = resolveMacro(t.text.substr(1), t, d.path());
        if (!m->isDict())
            fail(
                t, d.path(),
                "found $" + quoteInput(t.text.substr(1)) + " where an entry belongs; expected it to name a dictionary");
        spendMacroTokens(sizeOf(m->dict()), t, d.path());
        const Token& semi = f.next();
        if (semi.kind == Token::Kind::Invalid) fail(semi, d.path(), semi.invalidMessage());
        if (!semi.isPunct(';'))
            fail(semi, d.path(), "found " + semi.describe() + ", expected ';' after $" + quoteInput(t.text.substr(1)));
        const Dictionary copy(m->dict());
        for (const Entry& src : copy.entries()) {
            Entry e(src);
            e.rescope(d.path());
            e.setInherited(true);
            addEntry(d, std::move(e));
        }
    }

    void directive(Dictionary& d, Frame& f, const Token& t, int nesting) {
        if (t.text != "#include" && t.text != "#includeIfPresent")
            fail(t, d.path(), "found the directive " + quoteInput(t.text) + ", expected #include or #includeIfPresent");
        const Token& name = f.next();
        if (name.kind == Token::Kind::Invalid) fail(name, d.path(), name.invalidMessage());
        if (name.kind != Token::Kind::String)
            fail(name, d.path(),
                 "found " + name.describe() + ", expected a quoted file name after " + std::string(t.text));
        if (f.depth >= maxIncludeDepth)
            fail(t, d.path(),
                 "found #include nested deeper than " + std::to_string(maxIncludeDepth) +
                     " files, expected no include cycle");
        if (++includes_ > maxIncludes)
            fail(t, d.path(),
                 "found more than " + std::to_string(maxIncludes) +
                     " #include directives read for one file, expected at most " + std::to_string(maxIncludes) +
                     " (does a file include another twice?)");
        const std::string quoted = "\"" + quoteInput(name.text) + "\"";
        if (fs::path(std::string(name.text)).is_absolute())
            fail(name, d.path(),
                 "found " + std::string(t.text) + " " + quoted +
                     ", an absolute path, expected a file inside the case, relative to the including file");
        const fs::path target = fs::path(f.file.path).parent_path() / std::string(name.text);
        // Inside the case once symlinks are followed: a case must not make oFreq read (and echo in messages)
        // files elsewhere on the machine.
        std::error_code ec;
        const fs::path resolved = fs::weakly_canonical(fs::absolute(target, ec), ec);
        if (ec || !isInside(caseRoot_, resolved))
            fail(name, d.path(),
                 "found " + std::string(t.text) + " " + quoted +
                     ", which leaves the case directory, expected a file inside the case");
        const std::string display = displayNameOf(f.file.displayName, std::string(name.text));
        if (t.text == "#includeIfPresent" && !fs::exists(fs::symlink_status(target, ec))) return;
        const SourceLocation where{f.file.displayName, t.line, t.line, d.path()};
        const SourceFile& file = read(target, display, where);
        Dictionary included(d.path(), &file, 1, sources_);
        // Macros in the included file see what was defined before the #include.
        spendFileTokens(file);
        Frame inner(file, f.depth + 1);
        scopes_.push_back(&d);
        parseBody(included, inner, false, 0, nesting);
        scopes_.pop_back();
        checkHeader(included);
        for (Entry& e : included.entries()) {
            if (e.keyword() == "FoamFile") continue;
            e.setInherited(true);
            addEntry(d, std::move(e));
        }
    }

    std::shared_ptr<SourceSet> sources_;
    std::vector<const Dictionary*> scopes_;
    fs::path caseRoot_;            // absolute, symlinks resolved: every #include stays below it
    std::size_t includes_ = 0;     // #include directives read so far (maxIncludes)
    std::uintmax_t bytes_ = 0;     // bytes of the files read so far (maxParseBytes)
    std::size_t macroTokens_ = 0;  // tokens added by $macros so far (maxMacroTokens)
    std::size_t tokens_ = 0;       // tokens of the files read so far (maxParseTokens)
};

}  // namespace

Dictionary parseFile(const fs::path& caseDir, const std::string& relativePath, const std::string& name) {
    try {
        auto sources = std::make_shared<SourceSet>();
        Parser parser(sources, caseDir);
        const SourceFile& file = parser.readCaseFile(caseDir, relativePath);
        Dictionary d(name, &file, 1, sources);
        parser.parseFileInto(d, file, 0);
        return d;
    } catch (const std::bad_alloc&) {
        // What was built is freed by now, so that the message can be made.
        throw InputError({relativePath, 0, 0, ""},
                         "out of memory while reading " + quoteInput(relativePath) + " (with its #includes)");
    }
}

Dictionary parseString(std::string text, const std::string& displayName, const std::string& name,
                       const fs::path& directory) {
    auto sources = std::make_shared<SourceSet>();
    const SourceFile& file = sources->add(displayName, (directory / displayName).string(), std::move(text));
    Dictionary d(name, &file, 1, sources);
    Parser(sources, directory).parseFileInto(d, file, 0);
    return d;
}

}  // namespace ofreq::dict
