#include "core/FoamHeader.hpp"

namespace ofreq {

namespace {

// The header's text around its three values.
constexpr std::string_view beforeClass = "FoamFile\n{\n    version     2.0;\n    format      ascii;\n    class       ";
constexpr std::string_view beforeLocation = ";\n    location    \"";
constexpr std::string_view beforeObject = "\";\n    object      ";
constexpr std::string_view afterObject = ";\n}\n";

}  // namespace

void appendFoamFileHeader(std::string& out, std::string_view cls, std::string_view location, std::string_view object) {
    for (std::string_view part : {beforeClass, cls, beforeLocation, location, beforeObject, object, afterObject})
        out.append(part);
}

std::string foamFileHeader(std::string_view cls, std::string_view location, std::string_view object) {
    std::string s;
    appendFoamFileHeader(s, cls, location, object);
    return s;
}

bool startsWithFoamFileHeader(std::string_view text, std::initializer_list<const char*> classes,
                              std::string_view location) {
    if (text.substr(0, beforeClass.size()) != beforeClass) return false;
    text.remove_prefix(beforeClass.size());
    for (std::string_view cls : classes) {
        std::string rest(cls);
        for (std::string_view part : {beforeLocation, location, beforeObject}) rest.append(part);
        if (text.substr(0, rest.size()) == rest) return true;
    }
    return false;
}

}  // namespace ofreq
