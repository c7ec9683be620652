#include "postprocessing/Points.hpp"

#include <Eigen/Geometry>

#include "core/Names.hpp"
#include "core/Text.hpp"
#include "dictionary/Parser.hpp"
#include "dictionary/ValueReader.hpp"

namespace ofreq {

std::vector<BodyPoint> readPoints(const std::filesystem::path& caseDir, const CaseModel& model) {
    const dict::Dictionary d = parseOutputInput(caseDir, model.control, "constant/points", "points", "points");
    d.checkClass("dictionary");
    std::vector<BodyPoint> points;
    for (const dict::Entry& e : d.entries()) {
        if (e.keyword() == "FoamFile") continue;
        checkPathName(e.keyword(), e.location(), "point");
        const dict::Dictionary& p = e.dict();
        p.allowOnly({"body", "position"});
        BodyPoint bp;
        bp.name = e.keyword();
        const dict::Entry& be = p.lookup("body");
        const std::string body = dict::readWord(be);
        bp.body = model.findBody(body);
        if (bp.body == std::string::npos)
            throw InputError(be.location(), "found the unknown body " + quoteInput(body) +
                                                ", expected one of the bodies in constant/bodies " + model.bodyList());
        bp.position = dict::readVector3(p.lookup("position"));
        points.push_back(bp);
    }
    if (points.empty())
        throw InputError(d.location(), "found no points, expected at least one `name { body ...; position (x y z); }`");
    return points;
}

MatrixXc pointResponse(const BodyPoint& point, const Body& body, const Eigen::Ref<const MatrixXc>& bodyMotion) {
    const Vector3 d = point.position - body.referencePoint;
    MatrixXc out = MatrixXc::Zero(3, bodyMotion.cols());
    for (std::size_t i = 0; i < body.dofs.size(); ++i) {
        const int k = dofIndex(body.dofs[i]);
        const auto row = bodyMotion.row(static_cast<Eigen::Index>(i));
        if (k < 3) {
            out.row(k) += row;
        } else {
            // theta_k e_k x d: the k-th column of -S(d), i.e. e_k x d.
            Vector3 axis = Vector3::Zero();
            axis(k - 3) = 1.0;
            const Vector3 c = axis.cross(d);
            for (int j = 0; j < 3; ++j) out.row(j) += c(j) * row;
        }
    }
    return out;
}

}  // namespace ofreq
