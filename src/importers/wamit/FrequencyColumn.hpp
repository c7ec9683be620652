#pragma once
// The first column of WAMIT's numeric output files (.1, .2, .3, .4): wave period, radian frequency or
// wavenumber, chosen by IPEROUT (WAMIT 7; IPERIO in WAMIT 6, which sets input and output alike). IPERIN only
// says how the run's input was given and does not change the output files.
//
// Rows whose first column is not positive are the zero- and infinite-frequency limits (period -1 and 0 in
// the .1 file); they carry added mass only.
#include <string>

#include "importers/wamit/Nondimensional.hpp"
#include "importers/wamit/RunConfig.hpp"

namespace ofreq::import::wamit {

class FrequencyColumn {
public:
    // 1: period T (s), omega = 2 pi / T; 2: omega (rad/s); 3: infinite-depth wavenumber K L, omega = sqrt(g K).
    explicit FrequencyColumn(int iperout = 1, std::string source = "WAMIT's default");

    int iperout() const { return iperout_; }
    const std::string& source() const { return source_; }  // where the setting came from, for the log
    const char* name() const;                              // "period", "frequency", "wavenumber K L"
    const char* unit() const;                              // "s", "rad/s", ""

    // omega in rad/s for a positive column value.
    double omega(double value, const Scales& s) const;

private:
    int iperout_;
    std::string source_;
};

// IPEROUT if given, else IPERIO, else 1 (periods). IPEROUT 4 (finite-depth wavenumber) needs the water depth,
// which the numeric files do not carry: an InputError naming the setting.
FrequencyColumn frequencyColumn(const RunConfig& config);

}  // namespace ofreq::import::wamit
