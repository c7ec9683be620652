#include "importers/capytaine/NetcdfFile.hpp"

#include <netcdf.h>
#include <netcdf_mem.h>

#include <cstddef>
#include <system_error>
#include <utility>

#include "core/RegularFile.hpp"
#include "core/Text.hpp"
#include "importers/capytaine/NetcdfHeader.hpp"

namespace ofreq::import::capytaine {

namespace {

// The name a netCDF code stands for in messages, from a table of (code, name) pairs; `otherwise` for a code the
// table does not hold.
template <std::size_t N>
const char* nameOf(const std::pair<int, const char*> (&table)[N], int code, const char* otherwise) {
    for (const auto& [c, name] : table)
        if (c == code) return name;
    return otherwise;
}

const std::pair<int, const char*> typeNames[] = {
    {NC_BYTE, "byte"},   {NC_CHAR, "char"},     {NC_SHORT, "short"},   {NC_INT, "int"},
    {NC_FLOAT, "float"}, {NC_DOUBLE, "double"}, {NC_UBYTE, "ubyte"},   {NC_USHORT, "ushort"},
    {NC_UINT, "uint"},   {NC_INT64, "int64"},   {NC_UINT64, "uint64"}, {NC_STRING, "string"},
};

const std::pair<int, const char*> formatNames[] = {
    {NC_FORMAT_CLASSIC, "netCDF-3 classic"},
    {NC_FORMAT_64BIT_OFFSET, "netCDF-3 64-bit offset"},
    {NC_FORMAT_64BIT_DATA, "netCDF-3 64-bit data (CDF5)"},
    {NC_FORMAT_NETCDF4, "netCDF-4"},
    {NC_FORMAT_NETCDF4_CLASSIC, "netCDF-4 classic model"},
};

const char* typeName(nc_type t) {
    return nameOf(typeNames, t, "user-defined");
}

NcVariable::Kind kindOf(nc_type t) {
    switch (t) {
        case NC_FLOAT:
        case NC_DOUBLE:
        case NC_BYTE:
        case NC_SHORT:
        case NC_INT:
        case NC_UBYTE:
        case NC_USHORT:
        case NC_UINT:
        case NC_INT64:
        case NC_UINT64:
            return NcVariable::Kind::number;
        case NC_CHAR:
            return NcVariable::Kind::text;
        case NC_STRING:
            return NcVariable::Kind::string;
        default:
            return NcVariable::Kind::other;
    }
}

std::string trimNul(const char* p, std::size_t n) {
    std::size_t len = 0;
    while (len < n && p[len] != '\0') ++len;
    return std::string(p, len);
}

}  // namespace

std::size_t NcVariable::size() const {
    std::size_t n = 1;
    for (const NcDimension& d : dims) n *= d.length;
    return n;
}

std::string NcVariable::dimsText() const {
    std::string s = "(";
    for (std::size_t k = 0; k < dims.size(); ++k) s += (k ? ", " : "") + quoteInput(dims[k].name);
    return s + ")";
}

NetcdfFile::NetcdfFile(const std::filesystem::path& path, std::string displayName)
    : NetcdfFile(readRegularFile(path, displayName, {displayName, 0, 0, ""}), displayName) {}

NetcdfFile::NetcdfFile(std::string bytes, std::string displayName)
    : name_(std::move(displayName)), bytes_(std::move(bytes)) {
    checkNetcdfBytes(bytes_, name_);
    const int status = nc_open_mem(name_.c_str(), NC_NOWRITE, bytes_.size(), bytes_.data(), &ncid_);
    if (status == NC_ENOTNC)
        throw InputError({name_, 0, 0, ""}, "found a file that is not NetCDF, expected a Capytaine NetCDF dataset");
    if (status != NC_NOERR) {
        ncid_ = -1;
        throw InputError({name_, 0, 0, ""}, std::string("found a file the netCDF library cannot read (") +
                                                nc_strerror(status) + "), expected a Capytaine NetCDF dataset");
    }
    try {
        int nvars = 0;
        check(nc_inq_nvars(ncid_, &nvars), "", "counting the variables");
        variables_.reserve(static_cast<std::size_t>(nvars));
        for (int id = 0; id < nvars; ++id) {
            char name[NC_MAX_NAME + 1] = {};
            nc_type type = 0;
            int ndims = 0;
            check(nc_inq_var(ncid_, id, name, &type, &ndims, nullptr, nullptr), "", "reading a variable's header");
            std::vector<int> dimIds(static_cast<std::size_t>(ndims));
            check(nc_inq_vardimid(ncid_, id, dimIds.data()), name, "reading the dimensions");
            NcVariable v;
            v.name = name;
            v.id = id;
            v.kind = kindOf(type);
            v.typeName = typeName(type);
            for (int dimId : dimIds) {
                char dimName[NC_MAX_NAME + 1] = {};
                std::size_t length = 0;
                check(nc_inq_dim(ncid_, dimId, dimName, &length), name, "reading a dimension");
                v.dims.push_back({dimName, length});
            }
            variables_.push_back(std::move(v));
        }
    } catch (...) {
        nc_close(ncid_);
        ncid_ = -1;
        throw;
    }
}

NetcdfFile::~NetcdfFile() {
    if (ncid_ >= 0) nc_close(ncid_);
}

std::string NetcdfFile::formatName() const {
    int format = 0;
    if (nc_inq_format(ncid_, &format) != NC_NOERR) return "unknown";
    return nameOf(formatNames, format, "unknown");
}

void NetcdfFile::check(int status, const std::string& variable, const char* doing) const {
    if (status != NC_NOERR)
        fail(variable, std::string("found a read error while ") + doing + " (" + nc_strerror(status) +
                           "), expected a readable NetCDF file");
}

void NetcdfFile::fail(const std::string& variable, const std::string& message) const {
    throw InputError({name_, 0, 0, quoteInput(variable)}, message);  // a variable's name is the file's text
}

const NcVariable* NetcdfFile::find(const std::string& variable) const {
    for (const NcVariable& v : variables_)
        if (v.name == variable) return &v;
    return nullptr;
}

const NcVariable& NetcdfFile::require(const std::string& variable, const std::string& why) const {
    if (const NcVariable* v = find(variable)) return *v;
    fail(variable, "found no variable " + variable + ", expected " + why);
}

std::vector<double> NetcdfFile::doubles(const NcVariable& v) const {
    if (v.kind != NcVariable::Kind::number)
        fail(v.name, "found a variable of type " + v.typeName + ", expected numbers");
    std::vector<double> out(v.size());
    if (!out.empty()) check(nc_get_var_double(ncid_, v.id, out.data()), v.name, "reading the values");
    return out;
}

std::vector<std::string> NetcdfFile::strings(const NcVariable& v) const {
    std::vector<std::string> out;
    if (v.kind == NcVariable::Kind::string && v.dims.size() <= 1) {
        std::vector<char*> p(v.size(), nullptr);
        if (!p.empty()) check(nc_get_var_string(ncid_, v.id, p.data()), v.name, "reading the strings");
        for (char* s : p) out.emplace_back(s ? s : "");
        if (!p.empty()) nc_free_string(p.size(), p.data());
        return out;
    }
    if (v.kind == NcVariable::Kind::text && (v.dims.size() == 1 || v.dims.size() == 2)) {
        std::vector<char> text(v.size());
        if (!text.empty()) check(nc_get_var_text(ncid_, v.id, text.data()), v.name, "reading the text");
        const std::size_t width = v.dims.back().length;
        const std::size_t count = v.dims.size() == 2 ? v.dims[0].length : 1;
        for (std::size_t k = 0; k < count; ++k) out.push_back(trimNul(text.data() + k * width, width));
        return out;
    }
    fail(v.name, "found a variable of type " + v.typeName + " with dimensions " + v.dimsText() +
                     ", expected a list of strings");
}

std::optional<std::string> NetcdfFile::globalText(const std::string& attribute) const {
    nc_type type = 0;
    std::size_t length = 0;
    if (nc_inq_att(ncid_, NC_GLOBAL, attribute.c_str(), &type, &length) != NC_NOERR) return std::nullopt;
    if (type == NC_CHAR) {
        std::string s(length, '\0');
        if (length > 0 && nc_get_att_text(ncid_, NC_GLOBAL, attribute.c_str(), s.data()) != NC_NOERR)
            return std::nullopt;
        return trimNul(s.data(), s.size());
    }
    if (type == NC_STRING && length >= 1) {
        std::vector<char*> p(length, nullptr);
        if (nc_get_att_string(ncid_, NC_GLOBAL, attribute.c_str(), p.data()) != NC_NOERR) return std::nullopt;
        std::string s = p[0] ? p[0] : "";
        nc_free_string(length, p.data());
        return s;
    }
    return std::nullopt;
}

}  // namespace ofreq::import::capytaine
