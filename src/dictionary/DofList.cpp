#include "dictionary/DofList.hpp"

#include "dictionary/ValueReader.hpp"

namespace ofreq {

std::vector<Dof> readDofList(const dict::Entry& e) {
    dict::ValueReader r(e);
    r.open("a list of DOF names");
    std::vector<Dof> dofs;
    while (!r.closeIfNext()) {
        const dict::Token& t = r.peek();
        const std::string_view w = r.word("a DOF name");
        const auto dof = parseDof(w);
        if (!dof)
            r.fail(t,
                   "found the unknown DOF '" + std::string(w) + "', expected surge, sway, heave, roll, pitch or yaw");
        if (findDof(dofs, *dof) >= 0) r.fail(t, "found the DOF " + std::string(w) + " twice, expected each once");
        dofs.push_back(*dof);
    }
    r.finish();
    if (dofs.empty()) throw InputError(e.location(), "found an empty list, expected at least one DOF");
    return dofs;
}

}  // namespace ofreq
