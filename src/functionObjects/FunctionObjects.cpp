#include "functionObjects/FunctionObjects.hpp"

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <stdexcept>
#include <unordered_set>

#include "writers/CaseOutput.hpp"
#include "writers/TimeName.hpp"

namespace ofreq {

// The outputs, one line each. A new output is a class derived from FunctionObject in its own file, which defines
// its maker (`extern const FunctionObjectMaker newName = makeFunctionObject<NameFunction>;`), here the declaration
// of that maker and its line in the table; the order of the table is the order of the postProcessing targets
// (append, so that existing cases stay byte-identical). The response quantities (motion, velocity, acceleration,
// derivative<N>) are all one function object, newResponses, which comes first.
extern const FunctionObjectMaker newResponses;
extern const FunctionObjectMaker newPoints;
extern const FunctionObjectMaker newForces;
extern const FunctionObjectMaker newPower;
extern const FunctionObjectMaker newStatistics;
extern const FunctionObjectMaker newNaturalFrequencies;

namespace {

struct FunctionObjectType {
    const char* name;                 // in controlDict's outputs
    const FunctionObjectMaker* make;  // defined in the output's file (a pointer: read when called, not before)
};

const FunctionObjectType functionObjectTypes[] = {
    {"points", &newPoints},
    {"forces", &newForces},
    {"power", &newPower},
    {"statistics", &newStatistics},
    {"naturalFrequencies", &newNaturalFrequencies},
};

[[noreturn]] void unknownOutput(const std::string& name, const SourceLocation& where) {
    std::string expected = "motion, velocity, acceleration, derivative<N> (N = 3 to 99)";
    const std::size_t n = std::size(functionObjectTypes);
    for (std::size_t k = 0; k < n; ++k)
        expected += (k + 1 < n ? ", " : " or ") + std::string(functionObjectTypes[k].name);
    throw InputError(where, "found the unknown output '" + name + "', expected " + expected);
}

// Refused before solving: an output folder that is a link out of the case (deeper ones when writing). Only names
// the case already holds can be links: one scan of the case folder picks them out, so a million frequencies cost
// one hashed look-up each, not a stat each (review finding 13).
void checkOutputFolders(const std::filesystem::path& caseDir, const std::vector<std::string>& names) {
    std::unordered_set<std::string> present;
    std::error_code ec;
    for (const auto& e : std::filesystem::directory_iterator(caseDir, ec)) present.insert(e.path().filename());
    std::vector<std::string> top;
    for (const std::string& n : names)
        if (ec || present.count(n)) top.push_back(n);
    top.push_back("postProcessing");
    checkInsideCase(caseDir, top);
}

}  // namespace

FunctionObjects::FunctionObjects(const CaseModel& model) : model_(model) {
    for (const auto& [name, where] : model.control.outputsWhere) {
        if (Quantity::parse(name)) continue;
        if (std::none_of(std::begin(functionObjectTypes), std::end(functionObjectTypes),
                         [&](const FunctionObjectType& t) { return name == t.name; }))
            unknownOutput(name, where);
    }
    functions_.push_back(newResponses());
    for (const FunctionObjectType& t : functionObjectTypes)
        if (model.control.has(t.name)) functions_.push_back((*t.make)());
    for (const auto& f : functions_) f->read(model, shared_);
    checkOutputFits(model, shared_.points.size());  // a run too big for the disk is refused now, not after hours
    folderNames_ = frequencyFolderNames(model.control.frequencies);
    checkOutputFolders(model.caseDir, folderNames_);
}

void FunctionObjects::execute(const GlobalAssembler& assembler, const RunResults& results) {
    run_.emplace(SolvedRun{model_, assembler, results, folderNames_});
    for (const auto& f : functions_) f->execute(*run_, shared_);
}

std::vector<OutputTarget> FunctionObjects::targets() const {
    if (!run_) throw std::logic_error("FunctionObjects: the outputs are written before they were executed");
    std::vector<OutputTarget> targets;
    for (const std::string& n : folderNames_) targets.push_back({n, {}});
    for (const auto& f : functions_) f->write(*run_, shared_, targets);
    return targets;
}

void FunctionObjects::write(const WriteLog& log) const {
    const std::vector<OutputTarget> all = targets();
    writeOutputs(model_.caseDir, all, log);
    std::cout << "\nwrote " << folderNames_.size() << " frequency folders";
    for (std::size_t k = folderNames_.size(); k < all.size(); ++k) std::cout << ", " << all[k].path;
}

}  // namespace ofreq
