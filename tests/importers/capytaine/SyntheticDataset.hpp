#pragma once
// Small Capytaine-shaped NetCDF files with hand-chosen numbers, written with the netCDF C library, for the unit
// and bad-input tests of capytaineToOFreq. The numbers follow formulas (below) so that a test can say what any
// entry must become after the import without reading the file back.
#include <netcdf.h>

#include <cmath>
#include <complex>
#include <filesystem>
#include <map>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

namespace capytaineTest {

constexpr double pi = 3.141592653589793238462643383279502884;

// A NetCDF file built in memory and written at once (definitions first, as netCDF-3 requires).
class NcBuilder {
public:
    void dim(const std::string& name, std::size_t length) { dims_.push_back({name, length}); }
    void doubles(const std::string& name, std::vector<std::string> dims, std::vector<double> values) {
        vars_.push_back({name, std::move(dims), std::move(values), {}, false});
    }
    // A list of strings along dimension `dim` (NC_STRING in netCDF-4, char (dim, stringN) in netCDF-3); an empty
    // `dim` writes one scalar string.
    void strings(const std::string& name, const std::string& dim, std::vector<std::string> values) {
        vars_.push_back({name,
                         dim.empty() ? std::vector<std::string>{} : std::vector<std::string>{dim},
                         {},
                         std::move(values),
                         true});
    }
    void attribute(const std::string& name, const std::string& text) { attrs_[name] = text; }

    void write(const std::filesystem::path& path, bool netcdf4) const {
        int nc = 0;
        check(nc_create(path.c_str(), NC_CLOBBER | (netcdf4 ? NC_NETCDF4 : NC_64BIT_OFFSET), &nc));
        std::map<std::string, int> dimId;
        for (const auto& [name, length] : dims_) check(nc_def_dim(nc, name.c_str(), length, &dimId[name]));
        std::vector<int> varId;
        for (const Var& v : vars_) {
            std::vector<int> ids;
            for (const std::string& d : v.dims) ids.push_back(dimId.at(d));
            int id = 0;
            if (v.isString && !netcdf4) {
                std::size_t width = 1;
                for (const std::string& s : v.text) width = std::max(width, s.size());
                const std::string w = "string" + std::to_string(width) + "_" + v.name;
                check(nc_def_dim(nc, w.c_str(), width, &dimId[w]));
                ids.push_back(dimId[w]);
                check(nc_def_var(nc, v.name.c_str(), NC_CHAR, static_cast<int>(ids.size()), ids.data(), &id));
            } else {
                check(nc_def_var(nc, v.name.c_str(), v.isString ? NC_STRING : NC_DOUBLE, static_cast<int>(ids.size()),
                                 ids.data(), &id));
            }
            varId.push_back(id);
        }
        for (const auto& [name, text] : attrs_)
            check(nc_put_att_text(nc, NC_GLOBAL, name.c_str(), text.size(), text.data()));
        check(nc_enddef(nc));
        for (std::size_t k = 0; k < vars_.size(); ++k) {
            const Var& v = vars_[k];
            if (!v.isString) {
                if (!v.values.empty()) check(nc_put_var_double(nc, varId[k], v.values.data()));
            } else if (netcdf4) {
                std::vector<const char*> p;
                for (const std::string& s : v.text) p.push_back(s.c_str());
                check(nc_put_var_string(nc, varId[k], p.data()));
            } else {
                std::size_t width = 1;
                for (const std::string& s : v.text) width = std::max(width, s.size());
                std::string buf(width * v.text.size(), '\0');
                for (std::size_t i = 0; i < v.text.size(); ++i) buf.replace(i * width, v.text[i].size(), v.text[i]);
                check(nc_put_var_text(nc, varId[k], buf.data()));
            }
        }
        check(nc_close(nc));
    }

private:
    struct Var {
        std::string name;
        std::vector<std::string> dims;
        std::vector<double> values;
        std::vector<std::string> text;
        bool isString;
    };
    static void check(int status) {
        if (status != NC_NOERR) throw std::runtime_error(std::string("netCDF: ") + nc_strerror(status));
    }
    std::vector<std::pair<std::string, std::size_t>> dims_;
    std::vector<Var> vars_;
    std::map<std::string, std::string> attrs_;
};

// The values of a synthetic dataset, by the positions i, j of DOFs in `dofs` (the influenced_dof order), the
// frequency's position f in `omega` and the direction's d in `direction`, as listed in the file:
//   added_mass(f, i, j)        = 1000 + 100 f + 10 i + j          (rows influenced, columns radiating)
//   radiation_damping(f, i, j) = 2000 + 100 f + 10 i + j
//   excitation(d, f, i)        = (10 d + f + 0.125 i) - i (1 + d + f + i)      (exp(-i omega t), as in the file)
//   hydrostatic_stiffness(i,j) = 5000 + i on the diagonal, 7 i + j off it
inline double addedMass(std::size_t f, std::size_t i, std::size_t j) {
    return 1000.0 + 100.0 * f + 10.0 * i + j;
}
inline double damping(std::size_t f, std::size_t i, std::size_t j) {
    return 2000.0 + 100.0 * f + 10.0 * i + j;
}
inline std::complex<double> excitation(std::size_t d, std::size_t f, std::size_t i) {
    return {10.0 * d + f + 0.125 * i, -(1.0 + d + f + i)};
}
inline double stiffness(std::size_t i, std::size_t j) {
    return i == j ? 5000.0 + i : 7.0 * i + j;
}

struct Synthetic {
    bool netcdf4 = true;
    bool influencedFirst = true;  // Capytaine 3.x (omega, influenced_dof, radiating_dof); false: 2.x order
    bool complexFirst = true;     // Capytaine's (complex, ...); false: complex as the last dimension
    bool labelsImRe = false;      // the complex labels written as (im, re), the data swapped to match
    std::vector<std::string> dofs{"Surge", "Heave", "Pitch"};
    std::vector<std::string> radiating;  // radiating_dof order (empty: the same as dofs)
    std::vector<double> omega{0.5, 1.0};
    std::string frequencyDim = "omega";  // "period": the dimension is period, with period = 2 pi / omega and no omega
    std::vector<double> direction{0.0, pi / 2};
    bool excitationForce = true;  // false: diffraction_force and Froude_Krylov_force (halves of the formula)
    bool parts = false;           // also write diffraction_force and Froude_Krylov_force
    std::optional<std::vector<double>> inertia;  // N x N row-major (influenced, radiating = dofs order)
    // rotation_center: one point (single body) or one per body name (written with a body dimension).
    std::vector<std::pair<std::string, std::vector<double>>> rotationCentres{{"", {0, 0, -0.5}}};
    std::set<std::string> omit;  // variables to leave out
    std::string nanIn;           // a variable to put one NaN into (its second value)
    std::optional<double> forwardSpeed;
    double rho = 1025.0, g = 9.80665;
    std::string version = "3.0.0";
    std::vector<std::string> addedMassDims;  // override added_mass's dimensions (wrong-dimension tests)
};

inline void writeSynthetic(const Synthetic& s, const std::filesystem::path& path) {
    const std::size_t n = s.dofs.size(), nf = s.omega.size(), nd = s.direction.size();
    const std::vector<std::string> rad = s.radiating.empty() ? s.dofs : s.radiating;
    auto col = [&](std::size_t r) {  // position in dofs of the r-th radiating name
        for (std::size_t j = 0; j < n; ++j)
            if (s.dofs[j] == rad[r]) return j;
        return r;  // a radiating name that is not influenced: keep its index (a bad-input test)
    };
    NcBuilder b;
    const std::string& fd = s.frequencyDim;
    b.dim(fd, nf);
    b.dim("wave_direction", nd);
    b.dim("influenced_dof", n);
    b.dim("radiating_dof", rad.size());
    b.dim("complex", 2);
    b.dim("space_coordinate", 3);
    b.attribute("capytaine_version", s.version);
    auto want = [&](const std::string& v) { return !s.omit.count(v); };
    auto nanned = [&](const std::string& v, std::vector<double> x) {
        if (s.nanIn == v && x.size() > 1) x[1] = NAN;
        return x;
    };
    if (fd == "period") {
        std::vector<double> t;
        for (double w : s.omega) t.push_back(2 * pi / w);
        b.doubles("period", {"period"}, t);
    } else if (want("omega")) {
        b.doubles("omega", {"omega"}, nanned("omega", s.omega));
    }
    if (want("wave_direction")) b.doubles("wave_direction", {"wave_direction"}, nanned("wave_direction", s.direction));
    if (want("influenced_dof")) b.strings("influenced_dof", "influenced_dof", s.dofs);
    if (want("radiating_dof")) b.strings("radiating_dof", "radiating_dof", rad);
    if (want("complex"))
        b.strings("complex", "complex",
                  s.labelsImRe ? std::vector<std::string>{"im", "re"} : std::vector<std::string>{"re", "im"});
    auto radiation = [&](const std::string& name, double (*value)(std::size_t, std::size_t, std::size_t)) {
        std::vector<double> x;
        for (std::size_t f = 0; f < nf; ++f)
            for (std::size_t a = 0; a < (s.influencedFirst ? n : rad.size()); ++a)
                for (std::size_t c = 0; c < (s.influencedFirst ? rad.size() : n); ++c)
                    x.push_back(s.influencedFirst ? value(f, a, col(c)) : value(f, c, col(a)));
        std::vector<std::string> dims = s.influencedFirst
                                            ? std::vector<std::string>{fd, "influenced_dof", "radiating_dof"}
                                            : std::vector<std::string>{fd, "radiating_dof", "influenced_dof"};
        if (name == "added_mass" && !s.addedMassDims.empty()) {
            dims = s.addedMassDims;
            std::size_t size = 1;
            for (const std::string& d : dims)
                size *= d == "omega"            ? nf
                        : d == "wave_direction" ? nd
                        : d == "complex"        ? 2
                        : d == "radiating_dof"  ? rad.size()
                                                : n;
            x.resize(size, 1.0);
        }
        b.doubles(name, dims, nanned(name, x));
    };
    if (want("added_mass")) radiation("added_mass", addedMass);
    if (want("radiation_damping")) radiation("radiation_damping", damping);
    // Complex: (complex, omega, wave_direction, influenced_dof) or (omega, wave_direction, influenced_dof, complex).
    auto complexVar = [&](const std::string& name, double factor) {
        std::vector<double> x;
        const int re = s.labelsImRe ? 1 : 0;
        if (s.complexFirst) {
            for (int part = 0; part < 2; ++part)
                for (std::size_t f = 0; f < nf; ++f)
                    for (std::size_t d = 0; d < nd; ++d)
                        for (std::size_t i = 0; i < n; ++i) {
                            const std::complex<double> e = factor * excitation(d, f, i);
                            x.push_back(part == re ? e.real() : e.imag());
                        }
            b.doubles(name, {"complex", fd, "wave_direction", "influenced_dof"}, nanned(name, x));
        } else {
            for (std::size_t f = 0; f < nf; ++f)
                for (std::size_t d = 0; d < nd; ++d)
                    for (std::size_t i = 0; i < n; ++i)
                        for (int part = 0; part < 2; ++part) {
                            const std::complex<double> e = factor * excitation(d, f, i);
                            x.push_back(part == re ? e.real() : e.imag());
                        }
            b.doubles(name, {fd, "wave_direction", "influenced_dof", "complex"}, nanned(name, x));
        }
    };
    if (s.excitationForce && want("excitation_force")) complexVar("excitation_force", 1.0);
    if (!s.excitationForce || s.parts) {
        if (want("diffraction_force")) complexVar("diffraction_force", 0.25);
        if (want("Froude_Krylov_force")) complexVar("Froude_Krylov_force", 0.75);
    }
    if (want("hydrostatic_stiffness")) {
        std::vector<double> x;
        for (std::size_t i = 0; i < n; ++i)
            for (std::size_t r = 0; r < rad.size(); ++r) x.push_back(stiffness(i, col(r)));
        b.doubles("hydrostatic_stiffness", {"influenced_dof", "radiating_dof"}, nanned("hydrostatic_stiffness", x));
    }
    if (s.inertia && want("inertia_matrix")) {
        std::vector<double> x;
        for (std::size_t i = 0; i < n; ++i)
            for (std::size_t r = 0; r < rad.size(); ++r) x.push_back((*s.inertia)[i * n + col(r)]);
        b.doubles("inertia_matrix", {"influenced_dof", "radiating_dof"}, nanned("inertia_matrix", x));
    }
    if (!s.rotationCentres.empty() && want("rotation_center")) {
        std::vector<double> x;
        for (const auto& rc : s.rotationCentres) x.insert(x.end(), rc.second.begin(), rc.second.end());
        b.strings("space_coordinate", "space_coordinate", {"x", "y", "z"});
        if (s.rotationCentres.size() == 1 && s.rotationCentres[0].first.empty()) {
            b.doubles("rotation_center", {"space_coordinate"}, x);
        } else {
            b.dim("body", s.rotationCentres.size());
            std::vector<std::string> names;
            for (const auto& rc : s.rotationCentres) names.push_back(rc.first);
            b.strings("body", "body", names);
            b.doubles("rotation_center", {"body", "space_coordinate"}, x);
        }
    }
    if (want("rho")) b.doubles("rho", {}, {s.rho});
    if (want("g")) b.doubles("g", {}, {s.g});
    if (want("water_depth")) b.doubles("water_depth", {}, {INFINITY});
    if (s.forwardSpeed) b.doubles("forward_speed", {}, {*s.forwardSpeed});
    b.write(path, s.netcdf4);
}

}  // namespace capytaineTest
