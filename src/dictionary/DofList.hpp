#pragma once
// Reading a list of degrees of freedom from a dictionary entry (the DOFs themselves are core/Dofs.hpp).
#include <vector>

#include "core/Dofs.hpp"
#include "dictionary/Dictionary.hpp"

namespace ofreq {

// A non-empty list of distinct DOF names, e.g. (surge heave pitch); an InputError otherwise.
std::vector<Dof> readDofList(const dict::Entry& e);

}  // namespace ofreq
