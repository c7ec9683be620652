#pragma once
// The writer of a hydrodynamic database, constant/hydroData/<body> (docs/hydro-data.md), beside its reader
// (HydroDatabase.hpp): every number at 17 significant digits, so that readHydroDatabase reads back exactly what
// was written. The importers write through it; the pieces of its format that their other dictionaries
// (constant/bodies, constant/forces) share are public.
#include <string>
#include <vector>

#include "core/Dofs.hpp"
#include "core/Types.hpp"
#include "hydro/HydroDatabase.hpp"

namespace ofreq {

std::string hydroDataText(const HydroDatabase& db);

void appendExact(std::string& s, double x);                               // 17 significant digits, -0 as 0
void appendMatrix(std::string& s, const MatrixX& m, const char* indent);  // ((a b) (c d)), one row a line
std::string dofListText(const std::vector<Dof>& dofs);                    // (surge heave pitch)
std::string vectorText(const Vector3& v);                                 // (x y z)

}  // namespace ofreq
