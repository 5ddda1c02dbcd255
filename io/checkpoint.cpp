#include "io/checkpoint.hpp"

#include "io/hdf5_handle.hpp"

#include <hdf5.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace mixsph::io {

namespace {

[[noreturn]] void bad(const std::string& path, const std::string& what) {
    throw CheckpointError(path + ": " + what);
}

H5Id open_read_only(const std::string& path) {
    const hid_t f = H5Fopen(path.c_str(), H5F_ACC_RDONLY, file_access_without_locking());
    if (f < 0) bad(path, why_not_readable_hdf5(path));
    return H5Id(f, H5Fclose, "open " + path);
}

H5Id open_attribute(hid_t obj, const std::string& path, const std::string& name, H5T_class_t cls,
                    std::size_t size) {
    if (H5Aexists(obj, name.c_str()) <= 0) bad(path, "attribute '" + name + "' is missing");
    const hid_t a = H5Aopen(obj, name.c_str(), H5P_DEFAULT);
    if (a < 0) bad(path, "attribute '" + name + "' cannot be opened");
    H5Id attr(a, H5Aclose, name);
    H5Id type(H5Aget_type(attr), H5Tclose, "attribute type");
    H5Id space(H5Aget_space(attr), H5Sclose, "attribute space");
    if (H5Tget_class(type) != cls || (size && H5Tget_size(type) != size))
        bad(path, "attribute '" + name + "' has the wrong type");
    if (H5Sget_simple_extent_type(space) != H5S_SCALAR)
        bad(path, "attribute '" + name + "' is not a scalar");
    return attr;
}

double read_double(hid_t obj, const std::string& path, const std::string& name) {
    H5Id a = open_attribute(obj, path, name, H5T_FLOAT, 8);
    double v = 0;
    if (H5Aread(a, H5T_NATIVE_DOUBLE, &v) < 0) bad(path, "attribute '" + name + "' unreadable");
    return v;
}

std::int64_t read_int(hid_t obj, const std::string& path, const std::string& name) {
    H5Id a = open_attribute(obj, path, name, H5T_INTEGER, 8);
    std::int64_t v = 0;
    if (H5Aread(a, H5T_NATIVE_INT64, &v) < 0) bad(path, "attribute '" + name + "' unreadable");
    return v;
}

std::string read_string(hid_t obj, const std::string& path, const std::string& name) {
    H5Id a = open_attribute(obj, path, name, H5T_STRING, 0);
    std::string why;
    std::string value = fixed_string_value(a, 1u << 20, why);
    if (!why.empty()) bad(path, "attribute '" + name + "' " + why);
    return value;
}

H5Id open_dataset(hid_t group, const std::string& path, const std::string& name, H5T_class_t cls,
                  std::size_t rows, int cols) {
    if (H5Lexists(group, name.c_str(), H5P_DEFAULT) <= 0)
        bad(path, "dataset '" + name + "' is missing");
    const hid_t d = H5Dopen2(group, name.c_str(), H5P_DEFAULT);
    if (d < 0) bad(path, "dataset '" + name + "' cannot be opened");
    H5Id ds(d, H5Dclose, name);
    H5Id type(H5Dget_type(ds), H5Tclose, "dataset type");
    if (H5Tget_class(type) != cls || H5Tget_size(type) != 8)
        bad(path, "dataset '" + name + "' has the wrong type");
    H5Id space(H5Dget_space(ds), H5Sclose, "dataset space");
    const int rank = H5Sget_simple_extent_ndims(space);
    const int want_rank = cols > 1 ? 2 : 1;
    if (rank != want_rank) bad(path, "dataset '" + name + "' has rank " + std::to_string(rank));
    hsize_t dims[2] = {0, 0};
    H5Sget_simple_extent_dims(space, dims, nullptr);
    if (dims[0] != rows || (cols > 1 && dims[1] != static_cast<hsize_t>(cols)))
        bad(path, "dataset '" + name + "' has dimensions " + std::to_string(dims[0]) + " x " +
                      std::to_string(cols > 1 ? dims[1] : 1) + ", expected " +
                      std::to_string(rows) + " x " + std::to_string(cols));
    return ds;
}

} // namespace

void write_checkpoint_file(const std::string& path, const CheckpointMeta& m,
                           const std::vector<PhaseRef>& phases) {
    H5Id fcpl(H5Pcreate(H5P_FILE_CREATE), H5Pclose, "file creation list");
    H5Pset_obj_track_times(fcpl, false); // root group too: identical states, identical bytes
    H5Id file(H5Fcreate(path.c_str(), H5F_ACC_TRUNC, fcpl, file_access_without_locking()), H5Fclose,
              "cannot create " + path);
    write_attribute(file, "schema", std::string(kCheckpointSchemaName));
    write_attribute(file, "schema_version", kCheckpointSchemaVersion);
    write_attribute(file, "step", m.step);
    write_attribute(file, "time", m.time);
    write_attribute(file, "dt", m.dt);
    write_attribute(file, "rates_valid", static_cast<std::int64_t>(m.rates_valid));
    write_attribute(file, "next_output_time", m.next_output_time);
    write_attribute(file, "frames_written", m.frames_written);
    write_attribute(file, "next_checkpoint_time", m.next_checkpoint_time);
    write_attribute(file, "series_bytes", m.series_bytes);
    write_attribute(file, "log_bytes", m.log_bytes);
    write_attribute(file, "restarts", m.restarts);
    write_attribute(file, "config_yaml", m.config_yaml);
    write_attribute(file, "config_sha256", m.config_sha256);
    write_attribute(file, "version", m.version);
    write_attribute(file, "git_revision", m.git_revision);
    const DatasetOptions opt{true};
    std::vector<double> buf;
    for (const auto& ph : phases) {
        H5Id gcpl(H5Pcreate(H5P_GROUP_CREATE), H5Pclose, "group property list");
        H5Pset_obj_track_times(gcpl, false);
        H5Id grp(H5Gcreate2(file, ph.name.c_str(), H5P_DEFAULT, gcpl, H5P_DEFAULT), H5Gclose,
                 "create group " + ph.name);
        write_attribute(grp, "count", static_cast<std::int64_t>(ph.count));
        for (const auto& f : ph.registry.index)
            write_dataset(grp, f.name, f.column->data(), ph.count, opt);
        for (const auto& f : ph.registry.real) {
            const int comps = static_cast<int>(f.columns.size());
            buf.resize(ph.count * comps);
            for (std::size_t i = 0; i < ph.count; ++i)
                for (int c = 0; c < comps; ++c)
                    buf[i * comps + c] = (*f.columns[c])[i];
            write_dataset(grp, f.name, buf.data(), ph.count, comps, f.units, opt);
        }
    }
    // the close is checked too (a destructor's would drop its error): what HDF5 still
    // holds reaches the file there, and a full disk shows only then
    if (H5Fflush(file, H5F_SCOPE_GLOBAL) < 0 || H5Fclose(file.release()) < 0)
        throw std::runtime_error("HDF5: cannot flush " + path);
}

CheckpointReader::CheckpointReader(const std::string& path) : path_(path) {
    H5Id f = open_read_only(path);
    if (read_string(f, path, "schema") != kCheckpointSchemaName)
        bad(path, "not a mixsph checkpoint");
    const auto v = read_int(f, path, "schema_version");
    if (v != kCheckpointSchemaVersion)
        bad(path, "checkpoint schema version " + std::to_string(v) + " (this mixsph reads " +
                      std::to_string(kCheckpointSchemaVersion) + ")");
    file_ = f.release();
}

CheckpointReader::~CheckpointReader() {
    if (file_ >= 0) H5Fclose(file_);
}

CheckpointMeta CheckpointReader::meta() const {
    const hid_t f = file_;
    CheckpointMeta m;
    m.step = read_int(f, path_, "step");
    m.time = read_double(f, path_, "time");
    m.dt = read_double(f, path_, "dt");
    m.rates_valid = read_int(f, path_, "rates_valid") != 0;
    m.next_output_time = read_double(f, path_, "next_output_time");
    m.frames_written = read_int(f, path_, "frames_written");
    m.next_checkpoint_time = read_double(f, path_, "next_checkpoint_time");
    m.series_bytes = read_int(f, path_, "series_bytes");
    m.log_bytes = read_int(f, path_, "log_bytes");
    m.restarts = read_int(f, path_, "restarts");
    m.config_yaml = read_string(f, path_, "config_yaml");
    m.config_sha256 = read_string(f, path_, "config_sha256");
    m.version = read_string(f, path_, "version");
    m.git_revision = read_string(f, path_, "git_revision");
    if (m.step < 0 || !(m.dt > 0) || m.frames_written < 0 || m.series_bytes < 0 ||
        m.log_bytes < 0 || m.restarts < 0 || !std::isfinite(m.time))
        bad(path_, "implausible integrator or schedule values");
    return m;
}

bool CheckpointReader::has_phase(const std::string& phase) const {
    return H5Lexists(file_, phase.c_str(), H5P_DEFAULT) > 0;
}

std::size_t CheckpointReader::phase_count(const std::string& phase) const {
    if (H5Lexists(file_, phase.c_str(), H5P_DEFAULT) <= 0)
        bad(path_, "group '" + phase + "' is missing");
    H5Id grp(H5Gopen2(file_, phase.c_str(), H5P_DEFAULT), H5Gclose, "open group " + phase);
    const std::int64_t n = read_int(grp, path_, "count");
    if (n < 0 || n > (std::int64_t{1} << 33))
        bad(path_, "group '" + phase + "' has an implausible count");
    check_storage(grp, phase, static_cast<std::size_t>(n));
    return static_cast<std::size_t>(n);
}

namespace {
herr_t collect_name(hid_t, const char* name, const H5L_info_t*, void* out) {
    static_cast<std::vector<std::string>*>(out)->push_back(name);
    return 0;
}
} // namespace

void CheckpointReader::check_storage(long long grp, const std::string& phase, std::size_t n) const {
    // Before the phase is sized for n particles: a file that claims more than it holds
    // (an 80 KB file with a count of 2e7 and unallocated datasets read 3.4 GB of fill
    // values) is refused here, so that the resume falls back to an older checkpoint
    // instead of running out of memory. Deflate stores at least 1 byte in 1032; every
    // dataset has n rows and stores at least its raw size over that.
    constexpr double kMostDeflate = 1100;
    std::vector<std::string> names;
    if (H5Literate(grp, H5_INDEX_NAME, H5_ITER_INC, nullptr, collect_name, &names) < 0)
        bad(path_, "group '" + phase + "' cannot be listed");
    const std::string where = path_ + " /" + phase;
    double stored_total = 0;
    for (const auto& name : names) {
        H5Id obj(H5Oopen(grp, name.c_str(), H5P_DEFAULT), H5Oclose, where + "/" + name);
        if (H5Iget_type(obj) != H5I_DATASET) continue;
        const hid_t ds = obj;
        H5Id space(H5Dget_space(ds), H5Sclose, where + "/" + name);
        hsize_t dims[2] = {0, 1};
        const int rank = H5Sget_simple_extent_ndims(space);
        if (rank < 1 || rank > 2) bad(where, "dataset '" + name + "' is not a column");
        H5Sget_simple_extent_dims(space, dims, nullptr);
        if (dims[0] != n)
            bad(where, "dataset '" + name + "' has " + std::to_string(dims[0]) +
                           " rows, the group's count is " + std::to_string(n));
        const double raw = static_cast<double>(dims[0]) * static_cast<double>(dims[1]) * 8;
        const double stored = static_cast<double>(H5Dget_storage_size(ds));
        if (raw > stored * kMostDeflate + 4096)
            bad(where, "dataset '" + name + "' claims " + std::to_string(n) +
                           " particles but stores only " +
                           std::to_string(static_cast<long long>(stored)) +
                           " bytes (less than any compression of them)");
        stored_total += stored;
    }
    hsize_t file_size = 0;
    if (H5Fget_filesize(file_, &file_size) >= 0 && stored_total > static_cast<double>(file_size))
        bad(where, "its datasets claim more bytes than the file has");
}

void CheckpointReader::read_phase(const std::string& phase, const FieldRegistry& reg,
                                  std::size_t n) const {
    H5Id grp(H5Gopen2(file_, phase.c_str(), H5P_DEFAULT), H5Gclose, "open group " + phase);
    const std::string where = path_ + " /" + phase;
    for (const auto& f : reg.index) {
        H5Id ds = open_dataset(grp, where, f.name, H5T_INTEGER, n, 1);
        if (n && H5Dread(ds, H5T_NATIVE_INT64, H5S_ALL, H5S_ALL, H5P_DEFAULT, f.column->data()) < 0)
            bad(where, "dataset '" + f.name + "' failed its checksum or cannot be read");
    }
    std::vector<double> buf;
    for (const auto& f : reg.real) {
        const int comps = static_cast<int>(f.columns.size());
        if (f.optional && H5Lexists(grp, f.name.c_str(), H5P_DEFAULT) <= 0) {
            for (auto* c : f.columns)
                std::fill(c->begin(), c->begin() + static_cast<long>(n), std::nan(""));
            continue;
        }
        H5Id ds = open_dataset(grp, where, f.name, H5T_FLOAT, n, comps);
        buf.resize(n * comps);
        if (n && H5Dread(ds, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, buf.data()) < 0)
            bad(where, "dataset '" + f.name + "' failed its checksum or cannot be read");
        for (std::size_t i = 0; i < n; ++i)
            for (int c = 0; c < comps; ++c)
                (*f.columns[c])[i] = buf[i * comps + c];
    }
}

CheckpointMeta read_checkpoint_meta(const std::string& path) {
    return CheckpointReader(path).meta();
}

} // namespace mixsph::io
