#pragma once
// What a run or an import tells its user besides its outputs, in the order it was said: notes (what was read,
// each default taken, what was converted) and warnings (input that is accepted but probably not what was meant).
// One type for what the code called notes, warnings and log; only an application's main prints it.
#include <ostream>
#include <string>
#include <vector>

namespace ofreq {

class Log {
public:
    struct Entry {
        bool warning = false;
        std::string text;
    };

    void note(std::string text) { entries_.push_back({false, std::move(text)}); }
    void warning(std::string text) { entries_.push_back({true, std::move(text)}); }
    void append(const Log& other) { entries_.insert(entries_.end(), other.entries_.begin(), other.entries_.end()); }

    const std::vector<Entry>& entries() const { return entries_; }
    std::vector<std::string> notes() const { return texts(false); }
    std::vector<std::string> warnings() const { return texts(true); }
    bool empty() const { return entries_.empty(); }

    // One line per entry, in order; a warning starts with "warning: ".
    void print(std::ostream& out) const;

private:
    std::vector<std::string> texts(bool warnings) const;
    std::vector<Entry> entries_;
};

}  // namespace ofreq
