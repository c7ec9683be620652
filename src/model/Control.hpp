#pragma once
// system/controlDict: the wave frequencies and directions of the run, and what it writes.
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "core/Log.hpp"
#include "dictionary/Dictionary.hpp"
#include "model/Quantity.hpp"

namespace ofreq {

struct Control {
    std::vector<double> frequencies;  // rad/s, each >= 0, distinct, in the order given
    SourceLocation frequenciesAt;     // the frequencies entry, for messages
    std::vector<double> directions;   // degrees, wave travel direction from +x towards +y
    SourceLocation directionsAt;      // the directions entry, for messages (empty when defaulted)
    // `frequencies database;` / `directions database;`: the grid is the hydroData's own, filled in by readCase
    // once the databases are read (the vectors stay empty until then).
    bool frequenciesFromDatabase = false;
    bool directionsFromDatabase = false;
    std::vector<Quantity> outputs;  // response quantities, in the order given
    int writePrecision = 10;        // significant digits
    // Where each name of `outputs` was read (file, line, outputs[i]), for messages about what it needs.
    std::vector<std::pair<std::string, SourceLocation>> outputsWhere;

    // Where output `name` was read; the outputs entry (or the file) when it was not listed.
    SourceLocation outputLocation(std::string_view name) const;
    // Whether `outputs` lists `name`. The names that are not response quantities are the function objects'
    // (functionObjects/FunctionObjects.cpp checks them against its table).
    bool has(std::string_view name) const;
};

// Reads system/controlDict. `log` receives one note for every default taken and a warning for what looks wrong
// but is allowed (directions that look like radians). A `database` grid is left to resolveDatabaseGrid.
Control readControl(const dict::Dictionary& d, Log& log);

}  // namespace ofreq
