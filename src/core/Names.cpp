#include "core/Names.hpp"

#include <string>

#include "core/Text.hpp"

namespace ofreq {

namespace {

bool isNameChar(char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' || c == '-' ||
           c == '.';
}

}  // namespace

bool isPathName(std::string_view name) {
    if (name.empty() || name.size() > maxPathNameChars || name[0] == '.') return false;
    for (char c : name)
        if (!isNameChar(c)) return false;
    return true;
}

void checkPathName(std::string_view name, const SourceLocation& where, std::string_view what) {
    if (isPathName(name)) return;
    std::string why;
    if (name.empty()) {
        why = "it is empty";
    } else if (name.size() > maxPathNameChars) {
        why = "it has " + std::to_string(name.size()) + " characters";
    } else if (name[0] == '.') {
        why = "it starts with '.'";
    } else {
        std::size_t i = 0;
        while (isNameChar(name[i])) ++i;
        why = "it holds '" + quoteInput(name.substr(i, 1)) + "'";
    }
    throw InputError(where, "found the " + std::string(what) + " name '" + quoteInput(name) +
                                "', expected letters, digits, '_', '-' and '.' (not first), at most " +
                                std::to_string(maxPathNameChars) + " characters, since it names a file or folder; " +
                                why);
}

namespace {

bool startsKeyword(char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_';
}

}  // namespace

bool isKeywordPathName(std::string_view name) {
    return isPathName(name) && startsKeyword(name[0]);
}

void checkKeywordPathName(std::string_view name, const SourceLocation& where, std::string_view what) {
    checkPathName(name, where, what);
    if (!startsKeyword(name[0]))
        throw InputError(where, "found the " + std::string(what) + " name '" + quoteInput(name) +
                                    "', expected a name that starts with a letter or '_': it is also a keyword of "
                                    "constant/bodies, where a name that starts with '" +
                                    quoteInput(name.substr(0, 1)) + "' can read as a number");
}

std::string nameList(const std::vector<std::string>& names, std::size_t total) {
    std::string s = "(";
    for (std::size_t i = 0; i < names.size(); ++i) s += (i ? ", " : "") + quoteInput(names[i]);
    if (total > names.size()) s += " ... and " + std::to_string(total - names.size()) + " more";
    return s + ")";
}

}  // namespace ofreq
