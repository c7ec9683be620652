#pragma once
// The common shape of WAMIT's numeric output files (.1, .3, .hst, .4): an optional header line (written when
// NUMHDR=1: a first line whose first field is not a number), then one row of numbers per line. Blank lines
// are skipped. Every row must have one of the allowed field counts and only finite numbers; an integer index
// field must be an integer >= 1.
#include <cstddef>
#include <string>
#include <vector>

#include "importers/TextFile.hpp"

namespace ofreq::import::wamit {

struct NumericRow {
    std::size_t line = 0;  // 0-based line index in the file (messages count from 1)
    std::vector<double> v;
};

struct NumericFile {
    const import::TextFile* text = nullptr;
    int headerLines = 0;
    std::vector<NumericRow> rows;

    const std::string& name() const { return text->name(); }
    [[noreturn]] void fail(const NumericRow& r, const std::string& message) const { text->fail(r.line, message); }
    // An index field (mode, I, J) of a row: an integer from 1 to max; the error names the line and the field.
    int index(const NumericRow& r, std::size_t field, const char* what, int max = 1000000) const;
};

// layout names the columns for messages, e.g. "PER I J Abar Bbar". Throws InputError (file and line) on a row
// that does not fit, and when the file has no data rows.
NumericFile readNumericFile(const import::TextFile& f, const std::vector<std::size_t>& fieldCounts,
                            const std::string& layout);

}  // namespace ofreq::import::wamit
