#pragma once
// What the dictionary readers of the spectra (spectra/*.cpp) share: a required keyword with a hint about the
// spectrum type, Hs with its m0 check, the number format of their messages. Each reader takes the sea state's
// dictionary (its keywords already checked against the type's list) and gives the spectrum or an InputError.
#include <string>

#include "core/Log.hpp"
#include "dictionary/Dictionary.hpp"
#include "waves/Spectrum.hpp"

namespace ofreq::waves {

// `log` receives one note for every default taken.
using SpectrumReader = Spectrum (*)(const dict::Dictionary& seaState, Log& log);

namespace reading {

std::string num(double v);  // %.10g, the precision of the reader's messages

// A keyword that the sea state must have, with a hint about its spectrum type.
const dict::Entry& required(const dict::Dictionary& d, const char* keyword, const std::string& hint);

// m0 = Hs^2/16 (m^2) must be a positive normal number: an Hs below ~1e-154 m underflows it to 0 (every statistic
// would be 0/0), one above ~1e154 m overflows it. `found` says what was given, `derived` how it gave this Hs.
void requireFiniteM0(double hs, const dict::Entry& e, const std::string& found, const std::string& derived,
                     const char* expected);

// Hs (m), required, > 0, with a finite m0.
double readHs(const dict::Dictionary& d, const std::string& hint);

}  // namespace reading

}  // namespace ofreq::waves
