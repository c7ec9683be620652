#pragma once
// The one rule for a name read from the input that becomes part of a path (a body's postProcessing/<q>/<body>.dat,
// a database constant/hydroData/<name>, a sea state's folder, a point's or an absorber's file): such a name can
// never leave its folder, hide, or exceed what a file system takes.
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "core/Errors.hpp"

namespace ofreq {

// The longest such name, in characters (with ".dat" and the folders above it, well inside NAME_MAX = 255).
inline constexpr std::size_t maxPathNameChars = 100;

// Whether `name` is 1 to maxPathNameChars letters, digits, '_', '-' and '.', not starting with '.' (so never
// "", ".", "..", a hidden file, an absolute path or one with a '/').
bool isPathName(std::string_view name);

// An InputError at `where` unless isPathName(name): "found the <what> name '...', expected ...", quoting at most
// 80 characters of the name (escaped), and saying which rule it breaks. `what` names the kind: "body",
// "sea state", "point", ...
void checkPathName(std::string_view name, const SourceLocation& where, std::string_view what);

// checkPathName for a name that an importer also writes as a dictionary keyword (a body of constant/bodies, its
// hydroBody): it must then start with a letter or '_' as well, since 9lives or -1x would read as a number there.
// One message either way: "found the <what> name '...', expected ...".
bool isKeywordPathName(std::string_view name);
void checkKeywordPathName(std::string_view name, const SourceLocation& where, std::string_view what);

// "(a, b, c)" for messages that list what exists ("expected one of the bodies (a, b, c)"): each name quoted,
// and "... and N more" when `total` (the number of names there are) exceeds the names given.
std::string nameList(const std::vector<std::string>& names, std::size_t total);

}  // namespace ofreq
