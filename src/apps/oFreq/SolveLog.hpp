#pragma once
// The frequency sweep as oFreq runs it: solved on threads, each frequency logged.
#include "assembly/GlobalSystem.hpp"
#include "writers/ResponseWriter.hpp"

namespace ofreq {

// Solves eq. 7.3 at every frequency of the case on `threads` threads and prints the size of the global system and,
// per frequency, the reciprocal condition, the componentwise condition and the backward error, with a warning for
// an ill-conditioned or sensitive system. SolveError for a singular one.
RunResults solveAndLog(const CaseModel& model, const GlobalAssembler& assembler, unsigned threads);

}  // namespace ofreq
