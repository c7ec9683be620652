#pragma once
// Text the importers share: how their messages, notes and metadata show a point, and how a text becomes a
// string of the dictionaries they write. One definition each, so that every importer reads and writes alike.
#include <string>

#include "core/NumberFormat.hpp"
#include "core/Types.hpp"

namespace ofreq::import {

// "(x y z)", each coordinate with `digits` significant digits (core/NumberFormat).
inline std::string pointText(const Vector3& p, int digits = 10) {
    return "(" + formatNumber(p.x(), digits) + " " + formatNumber(p.y(), digits) + " " + formatNumber(p.z(), digits) +
           ")";
}

// The text as a dictionary string, "...": the dictionary lexer ends a string at '"' or the end of the line and
// reads \" and \\ as escapes (dictionary/ValueReader), so those two are escaped and a line break becomes a blank.
inline std::string dictionaryString(const std::string& s) {
    std::string out = "\"";
    for (char c : s) {
        if (c == '"' || c == '\\') out += '\\';
        out += (c == '\n' || c == '\r') ? ' ' : c;
    }
    return out + "\"";
}

}  // namespace ofreq::import
