#pragma once
// Degrees of freedom of a rigid body, in the global order surge sway heave roll pitch yaw (0..5).
#include <array>
#include <optional>
#include <string_view>
#include <vector>

namespace ofreq {

enum class Dof : int { surge = 0, sway, heave, roll, pitch, yaw };

constexpr std::array<std::string_view, 6> dofNames{"surge", "sway", "heave", "roll", "pitch", "yaw"};

inline std::string_view dofName(Dof d) {
    return dofNames[static_cast<std::size_t>(d)];
}
inline int dofIndex(Dof d) {
    return static_cast<int>(d);
}
std::optional<Dof> parseDof(std::string_view name);
inline bool isRotation(Dof d) {
    return static_cast<int>(d) >= 3;
}

// Position of `d` in `dofs`, or -1.
int findDof(const std::vector<Dof>& dofs, Dof d);

}  // namespace ofreq
