#pragma once
// What every libFuzzer target shares: the input written to a temporary file (the importers' readers take files,
// through ofreq::readRegularFile, as they do in use), and the rule that an InputError is the expected answer to
// bad input while anything else escaping (another exception, a crash, a sanitizer report) is a bug.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <fstream>
#include <string>

#include "core/Errors.hpp"

namespace ofreq::fuzz {

// A file of this process holding the input, named with `extension` (".1", ".nc", ...); rewritten per input.
inline std::string inputFile(const std::uint8_t* data, std::size_t size, const std::string& extension) {
    const std::string path = "/tmp/ofreq-fuzz-" + std::to_string(::getpid()) + extension;
    std::ofstream(path, std::ios::binary | std::ios::trunc)
        .write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
    return path;
}

// Runs `read`; an InputError (a clear message for bad input) is a correct outcome.
template <class Read>
int expectOnlyInputErrors(Read read) {
    try {
        read();
    } catch (const InputError&) {
    }
    return 0;
}

}  // namespace ofreq::fuzz
