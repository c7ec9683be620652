#include "dictionary/Lexer.hpp"

#include <charconv>
#include <system_error>

#include "core/Errors.hpp"
#include "core/Text.hpp"

namespace ofreq::dict {

std::string printable(std::string_view text) {
    return quoteInput(text);
}

std::string Token::describe() const {
    switch (kind) {
        case Kind::End:
            return "the end of the value";
        case Kind::String:
            return "the string \"" + printable(text) + "\"";
        case Kind::Punct:
            return "'" + std::string(text) + "'";
        case Kind::Number:
            return printable(text);
        case Kind::Word:
            return "'" + printable(text) + "'";
        case Kind::Invalid:
            return "'" + printable(text) + "'";
    }
    return printable(text);
}

std::string Token::invalidMessage() const {
    if (text.size() >= 2 && text.compare(0, 2, "/*") == 0)
        return "found a /* comment that is never closed, expected */";
    if (!text.empty() && text[0] == '"') return "found a string that is not closed on its line, expected '\"'";
    if (text.size() == 1 && (static_cast<unsigned char>(text[0]) < 0x20 || text[0] == 0x7f))
        return "found the control character " + printable(text) + ", expected text";
    return "found '" + printable(text) + "', expected a number";
}

namespace {

bool isSpace(char c) {
    return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\f' || c == '\v';
}
bool isPunctChar(char c) {
    return c == '(' || c == ')' || c == '{' || c == '}' || c == ';';
}
bool isDigit(char c) {
    return c >= '0' && c <= '9';
}

bool isControl(char c) {
    const auto u = static_cast<unsigned char>(c);
    return (u < 0x20 && !isSpace(c)) || u == 0x7f;
}

}  // namespace

Lexer::Lexer(const SourceFile& file, bool convertNumbers) : file_(file), s_(file.content), convert_(convertNumbers) {
    // A UTF-8 byte-order mark (what some Windows editors write first) is not text.
    if (s_.compare(0, 3, "\xEF\xBB\xBF") == 0) i_ = 3;
}

Token Lexer::make(Token::Kind kind, std::size_t from, std::size_t to, int line) const {
    Token t;
    t.kind = kind;
    t.text = std::string_view(s_.data() + from, to - from);
    t.line = line;
    t.file = &file_;
    return t;
}

// A line ends at LF, CRLF or a lone CR (old Mac files): one line each.
void Lexer::skipLineEnd() {
    ++line_;
    i_ += (s_[i_] == '\r' && i_ + 1 < s_.size() && s_[i_ + 1] == '\n') ? 2 : 1;
}

// The one function over the size and complexity limits (tests/quality/check_code_shape.py, issue 8): one
// switch over the character classes (space, comment, punctuation, string, word) reads best as one table, and
// splitting it would scatter the shared cursor i_ and line_ over helpers that each need all of it.
Token Lexer::next() {
    const std::string& s = s_;
    const std::size_t n = s.size();
    std::size_t& i = i_;
    auto lineEnd = [&](std::size_t k) { return s[k] == '\n' || s[k] == '\r'; };
    // Ends the token stream with an Invalid token (then End): the parser reports it where it stands.
    auto invalid = [&](std::size_t from, std::size_t to, int at) {
        ended_ = true;
        return make(Token::Kind::Invalid, from, to, at);
    };
    if (ended_) return make(Token::Kind::End, n, n, line_);
    while (i < n) {
        const char c = s[i];
        if (lineEnd(i)) {
            skipLineEnd();
            continue;
        }
        if (isSpace(c)) {
            ++i;
            continue;
        }
        if (c == '/' && i + 1 < n && s[i + 1] == '/') {
            while (i < n && !lineEnd(i)) ++i;
            continue;
        }
        if (c == '/' && i + 1 < n && s[i + 1] == '*') {
            const int start = line_;
            const std::size_t from = i;
            i += 2;
            bool closed = false;
            while (i < n) {
                if (s[i] == '*' && i + 1 < n && s[i + 1] == '/') {
                    i += 2;
                    closed = true;
                    break;
                }
                if (lineEnd(i))
                    skipLineEnd();
                else
                    ++i;
            }
            if (!closed) return invalid(from, from + 2, start);
            continue;
        }
        if (isControl(c)) return invalid(i, i + 1, line_);
        if (isPunctChar(c)) {
            ++i;
            return make(Token::Kind::Punct, i - 1, i, line_);
        }
        if (c == '"') {
            const std::size_t start = ++i;
            while (i < n && s[i] != '"' && !lineEnd(i)) {
                if (s[i] == '\\' && i + 1 < n && !lineEnd(i + 1)) ++i;
                ++i;
            }
            if (i >= n || s[i] != '"') return invalid(start - 1, i, line_);
            ++i;
            return make(Token::Kind::String, start, i - 1, line_);
        }
        const std::size_t start = i;
        while (i < n && !isSpace(s[i]) && !isPunctChar(s[i]) && s[i] != '"' && !isControl(s[i]) &&
               !(s[i] == '/' && i + 1 < n && (s[i + 1] == '/' || s[i + 1] == '*')))
            ++i;
        Token t = make(Token::Kind::Word, start, i, line_);
        const bool numeric =
            isDigit(c) || ((c == '-' || c == '+' || c == '.') && t.text.size() > 1 &&
                           (isDigit(t.text[1]) || (t.text[1] == '.' && t.text.size() > 2 && isDigit(t.text[2]))));
        if (numeric) {
            t.kind = Token::Kind::Number;
            if (!convert_) return t;
            const char* first = t.text.data();
            const char* last = first + t.text.size();
            if (*first == '+') ++first;
            double value = 0.0;
            const auto [ptr, ec] = std::from_chars(first, last, value);
            if (ptr != last || (ec != std::errc() && ec != std::errc::result_out_of_range))
                return invalid(start, i, line_);
            t.number = value;
            t.outOfRange = ec == std::errc::result_out_of_range;
        }
        return t;
    }
    return make(Token::Kind::End, n, n, line_);
}

}  // namespace ofreq::dict
