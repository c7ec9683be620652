#pragma once
// Typed reading of a primitive entry's tokens: numbers, words, strings, (re im) complex numbers and nested
// lists. Every failure is an InputError naming the file, the line, the keyword path, what was found and what
// was expected.
#include <complex>
#include <string>
#include <string_view>
#include <vector>

#include "core/Types.hpp"
#include "dictionary/Dictionary.hpp"

namespace ofreq::dict {

class ValueReader {
public:
    explicit ValueReader(const Entry& entry);

    const Entry& entry() const { return entry_; }
    const Token& peek() const { return atEnd() ? end_ : tokens_[pos_]; }
    bool atEnd() const { return pos_ >= tokens_.size(); }

    // A finite number (nan, inf and values beyond the range of a double are errors).
    double number(std::string_view expected = "a number");
    std::string_view word(std::string_view expected = "a word");
    std::string text(std::string_view expected = "a word or a quoted string");  // word or string
    Complex complex();                                                          // (re im)
    void open(std::string_view what);                                           // '('
    bool closeIfNext();                                                         // consumes ')' when it is next
    // Number of items (numbers, words or whole sub-lists) from here to the ')' that closes the current list.
    std::size_t countItems() const;
    // An error unless every token was read; hints at a missing ';' when the extra tokens start a new line.
    void finish();

    [[noreturn]] void fail(const Token& at, const std::string& message) const;
    [[noreturn]] void failFound(const Token& at, std::string_view expected) const;
    std::string pathOf(const Token& at) const;  // the entry's keyword path with the [i][j] list position of `at`

private:
    const Token& take();
    const Entry& entry_;
    const std::vector<Token>& tokens_;
    Token end_;
    std::size_t pos_ = 0;
};

// Whole-entry readers. Each reads the entire value and calls finish().
double readNumber(const Entry& e);
double readPositive(const Entry& e, std::string_view what);     // > 0
double readNonNegative(const Entry& e, std::string_view what);  // >= 0
std::string readWord(const Entry& e);
std::vector<double> readNumberList(const Entry& e);
std::vector<std::string> readWordList(const Entry& e);
Vector3 readVector3(const Entry& e);
Complex readComplex(const Entry& e);
std::vector<Complex> readComplexList(const Entry& e);
MatrixX readMatrix(const Entry& e, Eigen::Index rows, Eigen::Index cols);

// Pieces for nested arrays, read from an open reader.
void readMatrixInto(ValueReader& r, Eigen::Ref<MatrixX> m, std::string_view what);
void readNumbersInto(ValueReader& r, double* out, std::size_t n, std::string_view what);

}  // namespace ofreq::dict
