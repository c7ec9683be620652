#pragma once
// constant/waves: the sea states of a run, each a wave spectrum with a main heading and optional cos^2s
// directional spreading over the case's directions (docs/waves.md).
#include <string>
#include <vector>

#include "core/Errors.hpp"
#include "core/Log.hpp"
#include "dictionary/Dictionary.hpp"
#include "waves/Spectrum.hpp"

namespace ofreq::waves {

struct SeaState {
    std::string name;  // the sub-dictionary's keyword; a file name (postProcessing/statistics/<name>)
    Spectrum spectrum;
    double heading = 0;             // degrees, main direction (the waves' travel direction, as oFreq's directions)
    double spreading = 0;           // s of cos^2s spreading; 0: long-crested
    double duration = 0;            // s, for the most probable maximum; 0 when not given
    SourceLocation where{};         // the sea state's dictionary, for messages
    SourceLocation headingWhere{};  // its heading entry (the dictionary when the heading was not given)
};

// Reads constant/waves: one sub-dictionary per sea state, in the order written; at least one. Every failure is
// an InputError naming the file, line, keyword path, what was found and what was expected. `log` receives one
// note for every default taken.
std::vector<SeaState> readSeaStates(const dict::Dictionary& waves, Log& log);
std::vector<SeaState> readSeaStates(const dict::Dictionary& waves);

// Weights of the case's directions (degrees) for a sea state, summing to 1, one per direction in the order given.
// Long-crested (spreading 0): weight 1 on the direction equal to the heading within 1e-9 degrees (modulo 360).
// Short-crested: w_k proportional to cos^2s(beta_k - heading) for |beta_k - heading| < 90 degrees (modulo 360),
// zero elsewhere, normalised over the discrete directions. InputError at the heading when no direction matches
// (long-crested) or none lies within 90 degrees (short-crested), and when two contributing directions are the
// same direction modulo 360.
// The fraction of the spectrum's m0 (Hs^2/16) that `m0` (its trapezoidal m0 over the case's frequencies, rad/s)
// holds. InputError at the sea state when that m0 is 0, below the smallest normal double (every statistic would be
// 0 or 0/0) or not finite: the case's frequencies miss the spectrum.
double frequencyCoverage(const SeaState& s, double m0, const std::vector<double>& frequencies);

std::vector<double> directionWeights(const SeaState& s, const std::vector<double>& directions);

}  // namespace ofreq::waves
