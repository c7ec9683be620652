#pragma once
// A list of lists as the case dictionaries write a matrix or a table of complex rows:
//   (
//   <indent>    (a b c)
//   <indent>    (d e f)
//   <indent>)
// `entry(s, outer, inner)` appends one value. The caller writes what precedes the opening parenthesis.
#include <cstddef>
#include <string>

namespace ofreq {

template <class Index, class Entry>
void appendListOfLists(std::string& s, Index outer, Index inner, const char* indent, Entry&& entry) {
    s += "(\n";
    for (Index a = 0; a < outer; ++a) {
        s += indent;
        s += "    (";
        for (Index b = 0; b < inner; ++b) {
            if (b) s += ' ';
            entry(s, a, b);
        }
        s += ")\n";
    }
    s += indent;
    s += ")";
}

}  // namespace ofreq
