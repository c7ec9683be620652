#include "dictionary/ValueReader.hpp"

#include <cmath>

namespace ofreq::dict {

ValueReader::ValueReader(const Entry& entry) : entry_(entry), tokens_(entry.tokens()) {
    if (entry.isDict()) throw InputError(entry.location(), "found a sub-dictionary { ... }, expected a value");
    end_.kind = Token::Kind::End;
    end_.file = entry.file();
    end_.line = entry.lastLine();
}

std::string ValueReader::pathOf(const Token& at) const {
    // The position of `at` in the value, as [i][j] list indices from 0, found by counting the items before it:
    // a message about a list names the list, one about a number names that number.
    std::size_t k = tokens_.size();
    if (!tokens_.empty() && &at >= tokens_.data() && &at < tokens_.data() + tokens_.size())
        k = static_cast<std::size_t>(&at - tokens_.data());
    std::vector<std::size_t> stack;
    for (std::size_t i = 0; i < k; ++i) {
        if (tokens_[i].isPunct('(')) {
            stack.push_back(0);
        } else if (tokens_[i].isPunct(')')) {
            if (!stack.empty()) stack.pop_back();
            if (!stack.empty()) ++stack.back();
        } else if (!stack.empty()) {
            ++stack.back();
        }
    }
    std::string p = entry_.path();
    for (std::size_t i : stack) p += "[" + std::to_string(i) + "]";
    return p;
}

void ValueReader::fail(const Token& at, const std::string& message) const {
    const int line = at.line > 0 ? at.line : entry_.firstLine();
    throw InputError(
        {at.file ? at.file->displayName : (entry_.file() ? entry_.file()->displayName : ""), line, line, pathOf(at)},
        message);
}

void ValueReader::failFound(const Token& at, std::string_view expected) const {
    fail(at, "found " + at.describe() + ", expected " + std::string(expected));
}

const Token& ValueReader::take() {
    if (pos_ >= tokens_.size()) return end_;
    const Token& t = tokens_[pos_++];
    return t;
}

double ValueReader::number(std::string_view expected) {
    const Token& t = atEnd() ? end_ : tokens_[pos_];
    if (t.kind != Token::Kind::Number) {
        if (t.kind == Token::Kind::Word) {
            std::string w(t.text);
            for (char& c : w) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
            if (w == "nan" || w == "-nan" || w == "+nan" || w == "inf" || w == "-inf" || w == "+inf" ||
                w == "infinity" || w == "-infinity")
                fail(t, "found " + std::string(t.text) + ", expected " + std::string(expected) + " (finite)");
        }
        failFound(t, expected);
    }
    if (t.outOfRange)
        fail(t, "found " + std::string(t.text) + ", which is out of the range of a double; expected " +
                    std::string(expected));
    take();
    return t.number;
}

std::string_view ValueReader::word(std::string_view expected) {
    const Token& t = atEnd() ? end_ : tokens_[pos_];
    if (t.kind != Token::Kind::Word) failFound(t, expected);
    take();
    return t.text;
}

std::string ValueReader::text(std::string_view expected) {
    const Token& t = atEnd() ? end_ : tokens_[pos_];
    if (t.kind != Token::Kind::Word && t.kind != Token::Kind::String) failFound(t, expected);
    take();
    if (t.kind == Token::Kind::Word) return std::string(t.text);
    std::string out;  // a string: \" and \\ stand for " and \ (the lexer kept them as written)
    out.reserve(t.text.size());
    for (std::size_t i = 0; i < t.text.size(); ++i) {
        if (t.text[i] == '\\' && i + 1 < t.text.size() && (t.text[i + 1] == '"' || t.text[i + 1] == '\\')) ++i;
        out += t.text[i];
    }
    return out;
}

void ValueReader::open(std::string_view what) {
    const Token& t = atEnd() ? end_ : tokens_[pos_];
    if (!t.isPunct('(')) failFound(t, "'(' to start " + std::string(what));
    take();
}

bool ValueReader::closeIfNext() {
    if (atEnd() || !tokens_[pos_].isPunct(')')) return false;
    take();
    return true;
}

std::size_t ValueReader::countItems() const {
    std::size_t count = 0;
    int depth = 0;
    for (std::size_t i = pos_; i < tokens_.size(); ++i) {
        const Token& t = tokens_[i];
        if (t.isPunct('(')) {
            if (depth == 0) ++count;
            ++depth;
        } else if (t.isPunct(')')) {
            if (depth == 0) break;
            --depth;
        } else if (depth == 0) {
            ++count;
        }
    }
    return count;
}

Complex ValueReader::complex() {
    open("a complex number (re im)");
    const double re = number("the real part of a complex number (re im)");
    const double im = number("the imaginary part of a complex number (re im)");
    if (!closeIfNext()) failFound(peek(), "')' to close the complex number (re im)");
    return {re, im};
}

void ValueReader::finish() {
    if (atEnd()) return;
    const Token& t = tokens_[pos_];
    if (pos_ > 0 && t.line > tokens_[pos_ - 1].line && t.file == tokens_[pos_ - 1].file) {
        // The value ended on an earlier line: the ';' is missing there, which is where the fix goes.
        const Token& last = tokens_[pos_ - 1];
        throw InputError({last.file ? last.file->displayName : std::string(), last.line, last.line, entry_.path()},
                         "found " + t.describe() + " on line " + std::to_string(t.line) +
                             " after the value, expected ';' at the end of line " + std::to_string(last.line));
    }
    failFound(t, "the end of the value (';')");
}

// ---------------------------------------------------------------- whole-entry readers

double readNumber(const Entry& e) {
    ValueReader r(e);
    const double v = r.number();
    r.finish();
    return v;
}

namespace {

// The whole value a number that `admits` accepts; else "found X, expected <kind> <what>" (e.g. a positive mass).
template <class Admits>
double readNumberThat(const Entry& e, const char* kind, std::string_view what, Admits admits) {
    ValueReader r(e);
    const Token& t = r.peek();
    const std::string expected = std::string(kind) + std::string(what);
    const double v = r.number(expected);
    if (!admits(v)) r.fail(t, "found " + std::string(t.text) + ", expected " + expected);
    r.finish();
    return v;
}

}  // namespace

double readPositive(const Entry& e, std::string_view what) {
    return readNumberThat(e, "a positive ", what, [](double v) { return v > 0; });
}

double readNonNegative(const Entry& e, std::string_view what) {
    return readNumberThat(e, "a non-negative ", what, [](double v) { return !(v < 0); });
}

std::string readWord(const Entry& e) {
    ValueReader r(e);
    std::string w(r.word());
    r.finish();
    return w;
}

namespace {

// `( item item ... )`, the whole value, each item read by `item(r)`: the one shape of every list reader below.
template <class T, class ReadItem>
std::vector<T> readList(const Entry& e, const char* what, ReadItem item) {
    ValueReader r(e);
    r.open(what);
    std::vector<T> v;
    v.reserve(r.countItems());
    while (!r.closeIfNext()) v.emplace_back(item(r));
    r.finish();
    return v;
}

}  // namespace

std::vector<double> readNumberList(const Entry& e) {
    return readList<double>(e, "a list of numbers", [](ValueReader& r) { return r.number("a number or ')'"); });
}

std::vector<std::string> readWordList(const Entry& e) {
    return readList<std::string>(e, "a list of names", [](ValueReader& r) { return r.word("a name or ')'"); });
}

void readNumbersInto(ValueReader& r, double* out, std::size_t n, std::string_view what) {
    const Token& start = r.peek();
    r.open(what);
    const std::size_t found = r.countItems();
    if (found != n)
        r.fail(start, "found a list of " + std::to_string(found) + " items, expected " + std::to_string(n) +
                          " numbers for " + std::string(what));
    for (std::size_t i = 0; i < n; ++i) out[i] = r.number();
    if (!r.closeIfNext()) r.failFound(r.peek(), "')'");
}

Vector3 readVector3(const Entry& e) {
    ValueReader r(e);
    Vector3 v;
    readNumbersInto(r, v.data(), 3, "a vector (x y z)");
    r.finish();
    return v;
}

Complex readComplex(const Entry& e) {
    ValueReader r(e);
    const Complex c = r.complex();
    r.finish();
    return c;
}

std::vector<Complex> readComplexList(const Entry& e) {
    return readList<Complex>(e, "a list of complex numbers ((re im) ...)", [](ValueReader& r) { return r.complex(); });
}

void readMatrixInto(ValueReader& r, Eigen::Ref<MatrixX> m, std::string_view what) {
    const Token& start = r.peek();
    r.open(what);
    const std::size_t rows = r.countItems();
    if (rows != static_cast<std::size_t>(m.rows()))
        r.fail(start, "found " + std::to_string(rows) + " rows, expected " + std::to_string(m.rows()) + " rows of " +
                          std::to_string(m.cols()) + " numbers for " + std::string(what));
    double row[64];
    std::vector<double> big;
    double* buf = row;
    if (m.cols() > 64) {
        big.resize(static_cast<std::size_t>(m.cols()));
        buf = big.data();
    }
    for (Eigen::Index i = 0; i < m.rows(); ++i) {
        readNumbersInto(r, buf, static_cast<std::size_t>(m.cols()), "a matrix row");
        for (Eigen::Index j = 0; j < m.cols(); ++j) m(i, j) = buf[j];
    }
    if (!r.closeIfNext()) r.failFound(r.peek(), "')'");
}

MatrixX readMatrix(const Entry& e, Eigen::Index rows, Eigen::Index cols) {
    ValueReader r(e);
    MatrixX m(rows, cols);
    readMatrixInto(r, m, "a " + std::to_string(rows) + "x" + std::to_string(cols) + " matrix");
    r.finish();
    return m;
}

}  // namespace ofreq::dict
