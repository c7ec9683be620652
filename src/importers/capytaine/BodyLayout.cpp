#include "importers/capytaine/BodyLayout.hpp"

#include <cctype>

#include "core/Text.hpp"

namespace ofreq::import::capytaine {

std::optional<Dof> rigidBodyDof(std::string_view name) {
    std::string lower(name);
    for (char& c : lower) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return parseDof(lower);
}

namespace {

// Capytaine names a multi-body dataset's DOFs body__Dof (FloatingBody.join_bodies) and a single body's Dof.
bool multiBodyNames(const std::vector<std::string>& names, const SourceLocation& where) {
    std::size_t prefixed = 0;
    for (const std::string& n : names)
        if (n.rfind("__") != std::string::npos) ++prefixed;
    if (prefixed != 0 && prefixed != names.size())
        throw InputError(where,
                         "found DOF names with and without a body prefix, expected either all of the form "
                         "body__Dof (a multi-body dataset) or none (a single body)");
    return prefixed != 0;
}

// The body of that name, added on its first DOF so that bodies keep the dataset's order.
BodyDofs& bodyNamed(BodyLayout& layout, const std::string& body) {
    for (BodyDofs& x : layout.bodies)
        if (x.name == body) return x;
    layout.bodies.push_back({body, {}, {}});
    return layout.bodies.back();
}

// One DOF name at index k of the dataset into its body; false for a name that is not a rigid-body DOF.
bool addDofName(BodyLayout& layout, const std::string& n, std::size_t k, const SourceLocation& where) {
    const std::size_t cut = layout.multiBody ? n.rfind("__") : std::string::npos;
    const std::string body = cut == std::string::npos ? "" : n.substr(0, cut);
    const std::string dofText = cut == std::string::npos ? n : n.substr(cut + 2);
    if (layout.multiBody && body.empty())
        throw InputError(where, "found the DOF name '" + quoteInput(n) + "', expected body__Dof with a body name");
    const std::optional<Dof> dof = rigidBodyDof(dofText);
    if (!dof) return false;
    BodyDofs& b = bodyNamed(layout, body);
    if (findDof(b.dofs, *dof) >= 0)
        throw InputError(where, "found the DOF " + std::string(dofName(*dof)) +
                                    (body.empty() ? "" : " of body " + quoteInput(body)) +
                                    " twice, expected each DOF once");
    b.dofs.push_back(*dof);
    b.index.push_back(k);
    return true;
}

}  // namespace

BodyLayout splitDofNames(const std::vector<std::string>& names, const SourceLocation& where) {
    BodyLayout layout;
    layout.multiBody = multiBodyNames(names, where);
    std::vector<std::string> unknown;  // all of them in one message, after the checks of the known ones
    for (std::size_t k = 0; k < names.size(); ++k)
        if (!addDofName(layout, names[k], k, where)) unknown.push_back(names[k]);
    if (!unknown.empty()) {
        std::string list;
        for (const std::string& u : unknown) list += (list.empty() ? "" : ", ") + quoteInput(u);
        throw InputError(where, "found the DOF" + std::string(unknown.size() > 1 ? "s " : " ") + list +
                                    ", expected rigid-body DOFs Surge, Sway, Heave, Roll, Pitch, Yaw (oFreq has no "
                                    "generalised or flexible modes)");
    }
    return layout;
}

MatrixX block(const MatrixX& full, const BodyDofs& rows, const BodyDofs& cols) {
    MatrixX out(static_cast<Eigen::Index>(rows.index.size()), static_cast<Eigen::Index>(cols.index.size()));
    for (std::size_t i = 0; i < rows.index.size(); ++i)
        for (std::size_t j = 0; j < cols.index.size(); ++j)
            out(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) =
                full(static_cast<Eigen::Index>(rows.index[i]), static_cast<Eigen::Index>(cols.index[j]));
    return out;
}

}  // namespace ofreq::import::capytaine
