#pragma once
// Reading an input file at the trust boundary: regular files only (never a FIFO, a device or a directory, which
// would block, never end or make no sense), of bounded size, opened once and checked on the open descriptor so
// that what is checked is what is read.
#include <cstdint>
#include <filesystem>
#include <string>

#include "core/Errors.hpp"

namespace ofreq {

// The largest input file oFreq reads (a native hydroData of 10,000 frequencies and 20 bodies is ~40 MB).
inline constexpr std::uintmax_t maxInputFileBytes = std::uintmax_t{512} << 20;

// The whole content of `path`. Throws InputError at `where` (the file is named as `displayName`, relative to the
// case or to what the user gave) with "cannot find the file", "found a directory, expected the file", "is not a
// regular file (a FIFO, a device, ...)", "is larger than the N MB limit" or "cannot read" and the system's reason.
std::string readRegularFile(const std::filesystem::path& path, const std::string& displayName,
                            const SourceLocation& where, std::uintmax_t maxBytes = maxInputFileBytes);

// Whether `p` (absolute, normalised) is `root` or lies below it.
bool isInside(const std::filesystem::path& root, const std::filesystem::path& p);

// Where the link `p` leads, through chains of links, dangling ones included (weakly_canonical alone stops at a
// dangling link); `p` itself when it is not a link (canonical). `ec` is set after 40 hops (a loop).
std::filesystem::path linkDestination(std::filesystem::path p, std::error_code& ec);

// The case folder as absolute path with its symlinks resolved (the case folder itself may be a link): what
// every case input must resolve below.
std::filesystem::path caseRootOf(const std::filesystem::path& caseDir);

// A case's input files follow the rule of #include: caseDir/relativePath must, with symlinks followed, lie
// inside caseRoot (caseRootOf(caseDir)), so that a case cannot make oFreq read (and quote in its messages) a
// file elsewhere on the machine. Throws InputError at `where` naming the first symbolic link on the way that
// leads out of the case and its target (quoted, never anything of the file's content).
void checkInsideCaseFile(const std::filesystem::path& caseRoot, const std::filesystem::path& caseDir,
                         const std::string& relativePath, const SourceLocation& where);

}  // namespace ofreq
