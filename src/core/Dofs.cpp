#include "core/Dofs.hpp"

namespace ofreq {

std::optional<Dof> parseDof(std::string_view name) {
    for (std::size_t i = 0; i < dofNames.size(); ++i)
        if (dofNames[i] == name) return static_cast<Dof>(i);
    return std::nullopt;
}

int findDof(const std::vector<Dof>& dofs, Dof d) {
    for (std::size_t i = 0; i < dofs.size(); ++i)
        if (dofs[i] == d) return static_cast<int>(i);
    return -1;
}

}  // namespace ofreq
