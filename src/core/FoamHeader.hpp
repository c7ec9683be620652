#pragma once
// The FoamFile header of every dictionary oFreq writes (docs/output.md): one writer, and the one test that a file
// begins with it, so that the header written and the header recognised (writers/CaseOutput.cpp) cannot differ.
#include <initializer_list>
#include <string>
#include <string_view>

namespace ofreq {

// FoamFile { version 2.0; format ascii; class <cls>; location "<location>"; object <object>; } with a newline.
void appendFoamFileHeader(std::string& out, std::string_view cls, std::string_view location, std::string_view object);
std::string foamFileHeader(std::string_view cls, std::string_view location, std::string_view object);

// Whether `text` begins with that header for one of `classes` and this location (any object).
bool startsWithFoamFileHeader(std::string_view text, std::initializer_list<const char*> classes,
                              std::string_view location);

}  // namespace ofreq
