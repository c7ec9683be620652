#pragma once
// The bodies of a Capytaine dataset, from its DOF names: `Heave` in a single-body dataset, `body__Heave` in a
// multi-body one (Capytaine's Multibody joins the body name and the DOF name with "__"). Each body's rows and
// columns of the dataset's N x N matrices, and the blocks that go into its hydroData and its crossBody entries.
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/Dofs.hpp"
#include "core/Errors.hpp"
#include "core/Types.hpp"

namespace ofreq::import::capytaine {

struct BodyDofs {
    std::string name;                // the dataset's body name (empty in a single-body dataset)
    std::vector<Dof> dofs;           // in the dataset's order
    std::vector<std::size_t> index;  // their positions among the dataset's DOFs
};

struct BodyLayout {
    bool multiBody = false;
    std::vector<BodyDofs> bodies;  // in the order their first DOF appears in the dataset
};

// Capytaine's rigid-body DOF names Surge, Sway, Heave, Roll, Pitch, Yaw, in any case; nullopt for others.
std::optional<Dof> rigidBodyDof(std::string_view name);

// Splits the dataset's DOF names at their last "__". Either every name has a body prefix or none has. Errors
// (InputError at `where`): DOF kinds other than the six rigid-body ones (all of them named), a DOF twice in
// one body, a mix of prefixed and plain names, an empty body name.
BodyLayout splitDofNames(const std::vector<std::string>& names, const SourceLocation& where);

// The rows of `rows` and columns of `cols` of a dataset matrix (N x N, the dataset's DOF order).
MatrixX block(const MatrixX& full, const BodyDofs& rows, const BodyDofs& cols);

}  // namespace ofreq::import::capytaine
