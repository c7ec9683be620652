#pragma once
// The text of the output files: per-frequency response dictionaries and postProcessing tables.
#include <string>
#include <string_view>
#include <vector>

#include "assembly/GlobalSystem.hpp"
#include "core/Types.hpp"
#include "model/CaseModel.hpp"

namespace ofreq {

// Solutions of one run: for each frequency, the global motion X (nGlobal x nDirections), and the global system's
// layout (where each body's rows start).
struct RunResults {
    std::vector<MatrixXc> motion;  // [frequency]
    GlobalLayout layout;
};

// `\nfrequency ...;\ndirections (...);\n` of every per-frequency output file, at 17 digits.
void appendFrequencyAndDirections(std::string& s, const CaseModel& model, double omega);

// One line of a postProcessing table: omega direction label amplitude phase[deg] real imag.
void appendTableRow(std::string& s, double omega, double direction, std::string_view label, Complex z, int precision);

// `( ((re im) ...) ... )`: one row per column of values (a direction), one (re im) per row of values.
void appendValueRows(std::string& s, const Eigen::Ref<const MatrixXc>& values, int precision, const char* indent);

// <timeName>/<quantity>: class bodyResponse, one sub-dictionary per body.
std::string responseFile(const CaseModel& model, const RunResults& results, std::size_t frequency, Quantity q,
                         const std::string& timeName);

// postProcessing/<quantity>/<body>.dat: one line per frequency, direction and DOF.
std::string responseTable(const CaseModel& model, const RunResults& results, std::size_t body, Quantity q);

}  // namespace ofreq
