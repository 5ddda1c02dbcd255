#include "io/frame_reader.hpp"

#include "io/frame_writer.hpp"
#include "io/hdf5_handle.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace mixsph::io {

namespace {
template <class T> T read_attr(hid_t obj, const char* name, hid_t type, const std::string& where) {
    if (H5Aexists(obj, name) <= 0)
        throw std::runtime_error(where + ": no '" + name + "' attribute");
    H5Id a(H5Aopen(obj, name, H5P_DEFAULT), H5Aclose, where + " attribute " + name);
    T v{};
    if (H5Aread(a, type, &v) < 0) throw std::runtime_error(where + ": cannot read " + name);
    return v;
}

/// A scalar number attribute, or NaN when it is absent or not a number.
double optional_number(hid_t obj, const char* name) {
    if (H5Aexists(obj, name) <= 0) return std::numeric_limits<double>::quiet_NaN();
    const hid_t raw = H5Aopen(obj, name, H5P_DEFAULT);
    if (raw < 0) return std::numeric_limits<double>::quiet_NaN();
    H5Id a(raw, H5Aclose, name);
    H5Id type(H5Aget_type(a), H5Tclose, "attribute type");
    H5Id space(H5Aget_space(a), H5Sclose, "attribute space");
    const H5T_class_t c = H5Tget_class(type);
    double v = 0;
    if ((c != H5T_FLOAT && c != H5T_INTEGER) || H5Sget_simple_extent_npoints(space) != 1 ||
        H5Aread(a, H5T_NATIVE_DOUBLE, &v) < 0)
        return std::numeric_limits<double>::quiet_NaN();
    return v;
}

herr_t collect(hid_t, const char* name, const H5L_info_t*, void* out) {
    static_cast<std::vector<std::string>*>(out)->push_back(name);
    return 0;
}

std::vector<std::string> children(hid_t g) {
    std::vector<std::string> names;
    if (H5Literate(g, H5_INDEX_NAME, H5_ITER_INC, nullptr, collect, &names) < 0)
        throw std::runtime_error("cannot list group");
    return names;
}

/// The components of each dataset of the frame schema (docs/outputs.md); a dataset it
/// does not name is read as it is (a later schema's, ignored by readers of this one).
int schema_components(const std::string& name) {
    if (name == "position" || name == "velocity" || name == "normal") return 2;
    if (name == "stress") return 4;
    for (const char* scalar :
         {"pressure", "pressure_excess", "density", "volume_fraction", "plastic_strain", "mass"})
        if (name == scalar) return 1;
    return 0;
}

H5T_class_t type_class(hid_t ds) {
    H5Id type(H5Dget_type(ds), H5Tclose, "dataset type");
    return H5Tget_class(type);
}
} // namespace

FrameData read_frame(const std::string& path) {
    const std::string where = "frame " + path;
    try {
        H5Id file(H5Fopen(path.c_str(), H5F_ACC_RDONLY, file_access_without_locking()), H5Fclose,
                  "cannot open " + path + " (missing, damaged or not HDF5)");
        FrameData f;
        f.time = read_attr<double>(file, "time", H5T_NATIVE_DOUBLE, where);
        f.step = read_attr<std::int64_t>(file, "step", H5T_NATIVE_INT64, where);
        if (H5Aexists(file, "schema_version") > 0) {
            f.schema_version =
                read_attr<std::int64_t>(file, "schema_version", H5T_NATIVE_INT64, where);
            if (f.schema_version < 1 || f.schema_version > kFrameSchemaVersion)
                throw std::runtime_error(
                    where + ": schema_version " + std::to_string(f.schema_version) +
                    " (this mixsph reads 1 to " + std::to_string(kFrameSchemaVersion) + ")");
        }
        if (!std::isfinite(f.time) || f.time < 0)
            throw std::runtime_error(where + ": time " + std::to_string(f.time) +
                                     " is not a finite time >= 0");
        if (f.step < 0)
            throw std::runtime_error(where + ": step " + std::to_string(f.step) + " is negative");
        f.version = string_attribute_or_empty(file, "version");
        f.git_revision = string_attribute_or_empty(file, "git_revision");
        f.config_sha256 = string_attribute_or_empty(file, "config_sha256");
        f.dx = optional_number(file, "dx");
        f.h = optional_number(file, "h");
        for (const std::string phase : {"water", "soil", "platen"}) {
            if (H5Lexists(file, phase.c_str(), H5P_DEFAULT) <= 0) continue;
            H5Id g(H5Gopen2(file, phase.c_str(), H5P_DEFAULT), H5Gclose, where + " /" + phase);
            FramePhase ph;
            {
                H5Id ids(H5Dopen2(g, "id", H5P_DEFAULT), H5Dclose, where + " /" + phase + "/id");
                H5Id space(H5Dget_space(ids), H5Sclose, where + " /" + phase + "/id");
                hsize_t n = 0;
                if (H5Sget_simple_extent_dims(space, &n, nullptr) != 1)
                    throw std::runtime_error(where + " /" + phase + "/id: not one-dimensional");
                ph.count = static_cast<std::size_t>(n);
                const std::string id_where = where + " /" + phase + "/id";
                if (type_class(ids) != H5T_INTEGER)
                    throw std::runtime_error(id_where + ": not integers");
                std::vector<std::int64_t> id(ph.count);
                if (!id.empty() &&
                    H5Dread(ids, H5T_NATIVE_INT64, H5S_ALL, H5S_ALL, H5P_DEFAULT, id.data()) < 0)
                    throw std::runtime_error(id_where + ": cannot read (damaged?)");
                std::sort(id.begin(), id.end());
                const auto twice = std::adjacent_find(id.begin(), id.end());
                if (twice != id.end())
                    throw std::runtime_error(id_where + ": id " + std::to_string(*twice) +
                                             " appears more than once");
            }
            for (const auto& name : children(g)) {
                if (name == "id") continue;
                const std::string ds_where = where + " /" + phase + "/" + name;
                H5Id ds(H5Dopen2(g, name.c_str(), H5P_DEFAULT), H5Dclose, ds_where);
                H5Id space(H5Dget_space(ds), H5Sclose, ds_where);
                hsize_t dims[2] = {0, 1};
                const int rank = H5Sget_simple_extent_dims(space, dims, nullptr);
                if (rank < 1 || rank > 2 || dims[0] != ph.count)
                    throw std::runtime_error(ds_where + ": shape does not match count " +
                                             std::to_string(ph.count));
                const int comps = rank == 2 ? static_cast<int>(dims[1]) : 1;
                if (type_class(ds) != H5T_FLOAT)
                    throw std::runtime_error(ds_where + ": not floating-point");
                if (const int want = schema_components(name); want > 0 && comps != want)
                    throw std::runtime_error(ds_where + ": " + std::to_string(comps) +
                                             " component(s), the schema's is " +
                                             std::to_string(want));
                std::vector<double> data(ph.count * static_cast<std::size_t>(comps));
                if (!data.empty() &&
                    H5Dread(ds, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, data.data()) < 0)
                    throw std::runtime_error(ds_where + ": cannot read (damaged?)");
                ph.fields[name] = std::move(data);
                ph.components[name] = comps;
                ph.units[name] = string_attribute_or_empty(ds, "units");
            }
            if (!ph.has("position"))
                throw std::runtime_error(where + " /" + phase + ": no position dataset");
            f.phases[phase] = std::move(ph);
        }
        return f;
    } catch (const std::runtime_error& e) {
        const std::string m = e.what();
        if (m.rfind(where, 0) == 0) throw;
        throw std::runtime_error(where + ": " + m);
    }
}

} // namespace mixsph::io
