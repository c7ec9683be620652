#pragma once
// Tokens of an OpenFOAM-style dictionary file, and the files they point into.
#include <deque>
#include <memory>
#include <string>
#include <string_view>

namespace ofreq::dict {

// One file read by the parser. Tokens are views into content, so a SourceFile never moves.
struct SourceFile {
    std::string displayName;  // relative to the case directory, as shown in messages
    std::string path;         // as opened
    std::string content;
};

// Every file read while parsing one top-level file (its #includes too); dictionaries share it.
class SourceSet {
public:
    const SourceFile& add(std::string displayName, std::string path, std::string content) {
        files_.push_back(
            std::make_unique<SourceFile>(SourceFile{std::move(displayName), std::move(path), std::move(content)}));
        return *files_.back();
    }

private:
    std::deque<std::unique_ptr<SourceFile>> files_;
};

// Text as shown in messages (ofreq::quoteInput): never raw bytes, at most 80 characters of the input.
std::string printable(std::string_view text);

struct Token {
    // Invalid: text the lexer cannot make a token of (an unclosed string or comment, a malformed number, a
    // control character); the parser reports it with the keyword path where it stands.
    enum class Kind : unsigned char { Word, String, Number, Punct, End, Invalid };
    Kind kind = Kind::End;
    bool outOfRange = false;  // a Number whose magnitude does not fit a double
    int line = 0;
    double number = 0.0;    // the value of a Number
    std::string_view text;  // the characters as written (a String without its quotes)
    const SourceFile* file = nullptr;

    bool isPunct(char c) const { return kind == Kind::Punct && text.size() == 1 && text[0] == c; }
    // How the token is shown in "found ..." messages (control characters escaped).
    std::string describe() const;
    // For an Invalid token: what was found and what was expected.
    std::string invalidMessage() const;
};

}  // namespace ofreq::dict
