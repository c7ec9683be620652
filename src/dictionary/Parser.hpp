#pragma once
// The dictionary parser: `keyword value;`, `name { }`,
// nested ( ) lists, quoted strings, `#include "file"` (relative to the including file) and `$name` macros.
// Every file is a trust boundary: what one parse may read and build is bounded (the limits below), so that no
// input can crash the parser, make it hang or exhaust memory; each limit is an InputError naming the file, the
// line and the keyword path.
#include <cstddef>
#include <filesystem>
#include <memory>
#include <string>

#include "dictionary/Dictionary.hpp"

namespace ofreq::dict {

// Dictionaries `{ }` nested in each other, and lists `( )` nested in each other.
inline constexpr int maxNestingDepth = 256;
// Files included inside each other (a longer chain is taken for a cycle).
inline constexpr int maxIncludeDepth = 32;
// #include directives read while parsing one file with everything it includes (a file may include another
// twice, so that depth alone does not bound the work: 30 files each including the next twice are 2^30 reads).
inline constexpr std::size_t maxIncludes = 1024;
// Bytes of all the files read for one parse (the file and its includes), as for one input file.
inline constexpr std::size_t maxParseBytes = std::size_t{512} << 20;
// Tokens of all the files read for one parse (the file and its includes), counted before each file is parsed.
// 64 Mi tokens: a database of 300 modes (50 bodies, coupled) has 2 x 300 x 300 numbers per frequency, so that
// 350 frequencies fit (about 63 million tokens, a file of some 700 MB: over the 512 MB file limit first); at
// about 40 bytes a token kept, the tokens of the largest parse take under 3 GB.
inline constexpr std::size_t maxParseTokens = std::size_t{64} << 20;
// Tokens that $macro substitution and dictionary copies add in one parse (`l1 ($l0 $l0); l2 ($l1 $l1); ...`
// doubles at every line).
inline constexpr std::size_t maxMacroTokens = 1000000;
// Characters of one keyword (every keyword path below it repeats it).
inline constexpr std::size_t maxKeywordChars = 1024;

// Parses caseDir/relativePath. Messages name the file as relativePath (relative to the case).
// The top-level dictionary's scoped name is `name` (bodies, controlDict ...). An #include must resolve, with
// symlinks followed, to a regular file inside caseDir.
// Throws InputError on a missing or unreadable file, on every syntax error and at every limit above.
Dictionary parseFile(const std::filesystem::path& caseDir, const std::string& relativePath, const std::string& name);

// Parses text held in memory; `displayName` stands for the file in messages, and #include is relative to
// `directory`/displayName and must stay inside `directory`.
Dictionary parseString(std::string text, const std::string& displayName, const std::string& name,
                       const std::filesystem::path& directory = ".");

}  // namespace ofreq::dict
