#include "io/frame_writer.hpp"

#include <cmath>

#include "io/atomic_file.hpp"
#include "io/hdf5_handle.hpp"

#include <cstdio>
#include <sstream>

namespace mixsph::io {

std::string frame_name(std::int64_t index) {
    char b[32];
    std::snprintf(b, sizeof b, "frame_%06lld.h5", static_cast<long long>(index));
    return b;
}

namespace {

/// Writes `fill`'s content to path + ".tmp", checks its close, syncs and renames it.
template <class Fill> void write_hdf5_atomically(const std::string& path, Fill&& fill) {
    const std::string tmp = path + ".tmp";
    try {
        H5Id fcpl(H5Pcreate(H5P_FILE_CREATE), H5Pclose, "file creation list");
        H5Pset_obj_track_times(fcpl, false);
        H5Id file(H5Fcreate(tmp.c_str(), H5F_ACC_TRUNC, fcpl, file_access_without_locking()),
                  H5Fclose, "cannot create " + tmp);
        fill(file);
        // HDF5 writes much of a file at flush and close; a full disk (or a file-size
        // limit) shows only there, and an unchecked close left a truncated frame that
        // was then renamed into place as if whole
        if (H5Fflush(file, H5F_SCOPE_GLOBAL) < 0 || H5Fclose(file.release()) < 0)
            throw std::runtime_error("HDF5: cannot write " + tmp + " (disk full?)");
    } catch (...) {
        std::remove(tmp.c_str()); // a full disk: leave no half-written frame behind
        throw;
    }
    fsync_path(tmp);
    commit_file(tmp, path);
}

void write_provenance(hid_t file, const FrameProvenance& about) {
    write_attribute(file, "schema_version", kFrameSchemaVersion);
    write_attribute(file, "time_units", std::string("s"));
    write_attribute(file, "length_units", std::string("m"));
    write_attribute(file, "dimension", about.dimension);
    write_attribute(file, "dx", about.dx);
    write_attribute(file, "h", about.h);
    write_attribute(file, "version", about.version);
    write_attribute(file, "git_revision", about.git_revision);
    write_attribute(file, "config_sha256", about.config_sha256);
    write_attribute(file, "config_yaml", about.config_yaml);
}

void write_group(hid_t file, const OutputGroup& g) {
    H5Id grp(H5Gcreate2(file, g.name.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose,
             "create group " + g.name);
    for (const auto& a : g.attributes)
        write_attribute(grp, a.name, a.value);
    write_dataset(grp, "id", g.ids.data(), g.count);
    for (const auto& f : g.fields)
        write_dataset(grp, f.name, f.data.data(), g.count, f.components, f.units);
}

} // namespace

void write_frame(const std::string& path, double time, std::int64_t step,
                 const std::vector<OutputGroup>& groups, const FrameProvenance& about) {
    write_hdf5_atomically(path, [&](hid_t file) {
        write_attribute(file, "time", time);
        write_attribute(file, "step", step);
        write_provenance(file, about);
        for (const auto& g : groups)
            write_group(file, g);
    });
}

void write_walls(const std::string& path, const OutputGroup& walls, const FrameProvenance& about) {
    write_hdf5_atomically(path, [&](hid_t file) {
        write_provenance(file, about);
        write_group(file, walls);
    });
}

double read_frame_time(const std::string& path) {
    H5Id file(H5Fopen(path.c_str(), H5F_ACC_RDONLY, file_access_without_locking()), H5Fclose,
              "cannot open frame " + path);
    if (H5Aexists(file, "time") <= 0)
        throw std::runtime_error("frame " + path + " has no time attribute");
    H5Id a(H5Aopen(file, "time", H5P_DEFAULT), H5Aclose, "time attribute of " + path);
    double t = 0;
    if (H5Aread(a, H5T_NATIVE_DOUBLE, &t) < 0)
        throw std::runtime_error("cannot read the time of " + path);
    if (!std::isfinite(t) || t < 0) // frames are data from outside (read_frame says the same)
        throw std::runtime_error("frame " + path + ": time " + std::to_string(t) +
                                 " is not a finite time >= 0");
    return t;
}

namespace {

/// One group of one HDF5 file as an XDMF grid of points with every dataset as an
/// attribute.
void xdmf_grid(std::ostringstream& o, const std::string& file, const OutputGroup& g) {
    const std::size_t n = g.count;
    auto item = [&](const std::string& field, int comps, const char* type, int prec) {
        std::ostringstream d;
        d << "<DataItem Dimensions=\"" << n << (comps > 1 ? " " + std::to_string(comps) : "")
          << "\" NumberType=\"" << type << "\" Precision=\"" << prec << "\" Format=\"HDF\">" << file
          << ":/" << g.name << "/" << field << "</DataItem>";
        return d.str();
    };
    o << "    <Grid Name=\"" << g.name << "\" GridType=\"Uniform\">\n"
      << "     <Topology TopologyType=\"Polyvertex\" NumberOfElements=\"" << n
      << "\" NodesPerElement=\"1\"/>\n"
      << "     <Geometry GeometryType=\"XY\">" << item("position", 2, "Float", 8) << "</Geometry>\n"
      << "     <Attribute Name=\"id\" AttributeType=\"Scalar\" Center=\"Node\">"
      << item("id", 1, "Int", 8) << "</Attribute>\n";
    for (const auto& f : g.fields) {
        if (f.name == "position") continue;
        o << "     <Attribute Name=\"" << f.name << "\" AttributeType=\""
          << (f.components == 1 ? "Scalar" : (f.components == 2 ? "Vector" : "Matrix"))
          << "\" Center=\"Node\">" << item(f.name, f.components, "Float", 8) << "</Attribute>\n";
    }
    o << "    </Grid>\n";
}

} // namespace

void write_xdmf(const std::string& path, const std::vector<FrameRecord>& frames,
                const OutputGroup& walls) {
    std::ostringstream o;
    o.precision(17);
    o << "<?xml version=\"1.0\" ?>\n<!DOCTYPE Xdmf SYSTEM \"Xdmf.dtd\" []>\n"
         "<Xdmf Version=\"3.0\">\n <Domain>\n"
         "  <Grid Name=\"frames\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
    for (const auto& fr : frames) {
        o << "   <Grid Name=\"" << fr.file
          << "\" GridType=\"Collection\" CollectionType=\"Spatial\">\n"
          << "    <Time Value=\"" << fr.time << "\"/>\n";
        for (const auto& g : fr.layout)
            xdmf_grid(o, fr.file, g);
        if (walls.count > 0) xdmf_grid(o, kWallsFile, walls);
        o << "   </Grid>\n";
    }
    o << "  </Grid>\n </Domain>\n</Xdmf>\n";
    write_file_atomically(path, o.str());
}

} // namespace mixsph::io
