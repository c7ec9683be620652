#pragma once
// A text file of numbers, as BEM codes write them (WAMIT .1/.3/.hst, NEMOH .tec/.dat, AQWA listings):
// read whole, split into lines (splitLines: byte-order mark skipped, LF, CRLF or CR) and whitespace-separated fields,
// numbers parsed with std::from_chars (Fortran's 1.0D+03 exponents too). Errors name the file (relative to where the
// user pointed) and the line.
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "core/Errors.hpp"

namespace ofreq::import {

class TextFile {
public:
    // Throws InputError when the file cannot be read: ofreq::readRegularFile's "cannot find the file", "is not a
    // regular file", "is larger than the N MB limit", and "out of memory while reading X". Messages that show a
    // field or a line quote it with ofreq::quoteInput (escaped, at most 80 characters).
    TextFile(const std::filesystem::path& path, std::string displayName);

    const std::string& name() const { return name_; }
    std::size_t lines() const { return lines_.size(); }
    std::string_view line(std::size_t i) const { return lines_[i]; }  // i from 0; messages count from 1

    // The whitespace-separated fields of line i.
    std::vector<std::string_view> fields(std::size_t i) const;
    // All fields of line i as numbers; false (out untouched beyond what was parsed) when one is not a number.
    bool numbers(std::size_t i, std::vector<double>& out) const;
    // Like numbers(), but a field that is not a finite number is an error naming the line and the field.
    std::vector<double> requireNumbers(std::size_t i, std::size_t expected, const std::string& what) const;

    // Field k (from 0) of line i as a finite number, or an error naming the line, the field and `what`.
    double finiteField(std::size_t i, std::string_view field, std::size_t k, const std::string& what) const;

    [[noreturn]] void fail(std::size_t i, const std::string& message) const;

private:
    std::string name_;
    std::string text_;
    std::vector<std::string_view> lines_;
};

// The lines of a text file as BEM codes and editors write them: a UTF-8 byte-order mark at the start is skipped,
// a line ends at LF, CRLF or a lone CR (old Mac files), so that line numbers are the editor's; a last line with no
// line end counts, the line end after the last line does not start another.
std::vector<std::string_view> splitLines(std::string_view text);

// The whitespace- (or comma-) separated fields of a piece of text.
std::vector<std::string_view> splitFields(std::string_view text);

// A number in Fortran or C notation ("1.5", "-2E+03", "1.0D-02", "+3"); false when the field is not one.
bool parseNumber(std::string_view field, double& value);

}  // namespace ofreq::import
