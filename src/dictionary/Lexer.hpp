#pragma once
#include <cstddef>

#include "dictionary/Token.hpp"

namespace ofreq::dict {

// Splits a file into tokens, one at a time, so that a parse holds only the tokens it keeps (never the whole
// file's token list as well): words, "strings", numbers (converted once with std::from_chars; not converted when
// convertNumbers is false, for counting) and the punctuation ( ) { } ;. Comments (// and /* */) are dropped. A
// UTF-8 byte-order mark at the start is skipped; lines end at LF, CRLF or a lone CR. An unterminated string or
// comment, or a character that has no place in a dictionary, is an Invalid token followed by End.
class Lexer {
public:
    explicit Lexer(const SourceFile& file, bool convertNumbers = true);
    // The next token; End (again and again) at the end of the file.
    Token next();
    // A copy at the same place that does not convert numbers (to count what comes next, cheaply).
    Lexer counter() const {
        Lexer l = *this;
        l.convert_ = false;
        return l;
    }

private:
    Token make(Token::Kind kind, std::size_t from, std::size_t to, int line) const;
    void skipLineEnd();

    const SourceFile& file_;
    const std::string& s_;
    std::size_t i_ = 0;
    int line_ = 1;
    bool convert_;
    bool ended_ = false;  // after an Invalid token: only End follows
};

}  // namespace ofreq::dict
