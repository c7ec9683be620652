#pragma once
// Named points on the bodies (constant/points) and their motions: x_p = xi + theta x (p - referencePoint).
#include <filesystem>
#include <string>
#include <vector>

#include "model/CaseModel.hpp"

namespace ofreq {

struct BodyPoint {
    std::string name;
    std::size_t body = 0;  // index into CaseModel::bodies
    Vector3 position;      // global coordinates at rest, m
};

// constant/points: `name { body B; position (x y z); }` per point. InputError on an unknown body, a missing
// keyword, a duplicate or an unusable name.
std::vector<BodyPoint> readPoints(const std::filesystem::path& caseDir, const CaseModel& model);

// The translation (x y z) of the point for each direction (3 x nDirections), from the body's motion
// bodyMotion (nDof x nDirections, the body's DOF order). A DOF the body does not have contributes nothing.
// Linear in the motion, so it gives the point's velocity or acceleration from the body's.
MatrixXc pointResponse(const BodyPoint& point, const Body& body, const Eigen::Ref<const MatrixXc>& bodyMotion);

}  // namespace ofreq
