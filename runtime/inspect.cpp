#include "runtime/inspect.hpp"

#include "core/simulation_state.hpp"
#include "io/campaign_layout.hpp"
#include "io/checkpoint.hpp"
#include "io/frame_reader.hpp"
#include "io/hdf5_handle.hpp"
#include "io/links_out.hpp"
#include "io/sha256.hpp"
#include "runtime/checkpoint_store.hpp"
#include "runtime/exit_code.hpp"
#include "runtime/run_directory.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <limits>
#include <sstream>

namespace mixsph::runtime {

namespace {
/// Text read from a file may be anything (a damaged or hostile file): printed with
/// every byte outside printable ASCII escaped as \xNN, never raw.
std::string printable(const std::string& text) {
    std::string out;
    for (const unsigned char c : text) {
        if (c >= 0x20 && c < 0x7f) {
            out += static_cast<char>(c);
        } else {
            char buf[8];
            std::snprintf(buf, sizeof buf, "\\x%02x", c);
            out += buf;
        }
    }
    return out;
}

int inspect_checkpoint(const std::string& path) {
    // one without its checksum file is read and shown (what it holds may be what the user
    // wants to know), and then refused as not usable: a resume skips it
    const CheckpointStore store(std::filesystem::path(path).parent_path().string(), 1000);
    const std::string why = store.check_sum(path);
    const bool sum_missing = !std::filesystem::exists(path + ".sha256");
    if (!why.empty() && !sum_missing) {
        std::cerr << "mixsph inspect: " << path << ": " << printable(why) << "\n";
        return kBadInput;
    }
    SimulationState s;
    std::vector<io::PhaseRef> phases = s.phases();
    const io::CheckpointMeta m = io::read_checkpoint_file(
        path, phases, [&](const std::string& name, std::size_t n) { s.resize_phase(name, n); });
    std::cout << path << ": mixsph checkpoint, schema " << io::kCheckpointSchemaVersion << "\n"
              << "  step " << m.step << ", time " << m.time << " s, dt " << m.dt << " s, restarts "
              << m.restarts << "\n  frames written " << m.frames_written << ", next output at "
              << m.next_output_time << " s, next checkpoint at " << m.next_checkpoint_time << " s\n"
              << "  written by mixsph " << printable(m.version) << " (" << printable(m.git_revision)
              << "), config sha256 " << printable(m.config_sha256) << "\n";
    for (const auto& p : phases) {
        std::cout << "  /" << p.name << ": " << p.count << " particles:";
        for (const auto& f : p.registry.real)
            std::cout << " " << f.name;
        std::cout << "\n";
    }
    // what else makes find_resume_point skip a checkpoint that reads whole, in its words
    const std::string unusable = sum_missing ? printable(why) + " (copied without it? copy it too)"
                                 : !m.rates_valid ? std::string("rates not valid")
                                                  : std::string();
    if (!unusable.empty()) {
        std::cerr << "mixsph inspect: " << path << ": not usable, a resume skips it: " << unusable
                  << "\n";
        return kBadInput;
    }
    return kDone;
}

/// "x 0 .. 0.3, y 0 .. 0.1" for one field: each component's range, and how many of its
/// values are not finite (a frame of a run that failed may hold them).
std::string field_ranges(const io::FramePhase& ph, const std::string& name) {
    static const std::vector<std::string> kVector = {"x", "y"};
    static const std::vector<std::string> kStress = {"xx", "yy", "xy", "zz"};
    const int comps = ph.components.at(name);
    const std::vector<double>& data = ph.fields.at(name);
    std::ostringstream o;
    o.precision(6);
    std::size_t non_finite = 0;
    for (int c = 0; c < comps; ++c) {
        double lo = std::numeric_limits<double>::infinity(), hi = -lo;
        for (std::size_t i = static_cast<std::size_t>(c); i < data.size();
             i += static_cast<std::size_t>(comps)) {
            if (!std::isfinite(data[i])) {
                ++non_finite;
                continue;
            }
            lo = std::min(lo, data[i]);
            hi = std::max(hi, data[i]);
        }
        if (c > 0) o << ", ";
        if (comps == 2) o << kVector[static_cast<std::size_t>(c)] << " ";
        if (comps == 4) o << kStress[static_cast<std::size_t>(c)] << " ";
        if (comps != 1 && comps != 2 && comps != 4) o << c << ": ";
        if (lo > hi)
            o << "-";
        else
            o << lo << " .. " << hi;
    }
    if (non_finite > 0) o << " (" << non_finite << " values not finite)";
    return o.str();
}

int inspect_frame(const std::string& path) {
    // read whole through io, which checks every dataset's shape against its group's count
    const io::FrameData f = io::read_frame(path);
    std::cout << path << ": mixsph frame, schema " << f.schema_version << ", time " << f.time
              << " s, step " << f.step << "\n";
    if (!f.version.empty() || !f.config_sha256.empty())
        std::cout << "  written by mixsph " << printable(f.version) << " ("
                  << printable(f.git_revision) << "), config sha256 " << printable(f.config_sha256)
                  << ", dx " << f.dx << " m, h " << f.h << " m\n";
    if (f.phases.empty()) std::cout << "  no phase groups\n";
    for (const auto& [phase, ph] : f.phases) {
        std::cout << "  /" << phase << ": " << ph.count << " particles\n";
        for (const auto& [name, data] : ph.fields) {
            const std::string& units = ph.units.at(name);
            std::cout << "    " << name << (units.empty() ? "" : " [" + units + "]") << ": "
                      << (ph.count == 0 ? "-" : field_ranges(ph, name)) << "\n";
        }
    }
    return kDone;
}
} // namespace

int inspect_command(const std::string& given, bool follow_symlinks) {
    io::hdf5_quiet();
    std::string path = given;
    if (std::filesystem::is_directory(given)) {
        // a run directory: its newest checkpoint, the one a resume would try first. Also
        // its checkpoints/ given itself, and a campaign case's directory (its run is run/)
        const std::filesystem::path g(given);
        std::filesystem::path dir;
        std::string links_out; // where it would read: none may lead out of what was named
        if (std::filesystem::is_directory(g / "checkpoints")) {
            dir = g / "checkpoints";
            links_out = links_out_of_run_directory(given);
        } else if (const auto run = io::campaign_case_run(g)) {
            dir = *run / "checkpoints";
            // CASE/run, CASE/run/checkpoints, and the checkpoints in it
            const auto links = io::links_out_of(given, 3);
            if (!links.empty())
                links_out = io::links_out_refusal(links, "campaign case directory", given);
        }
        if (dir.empty() && !CheckpointStore(given, 1).list().empty()) {
            dir = g;
            const auto links = io::links_out_of(given, 1);
            if (!links.empty()) links_out = io::links_out_refusal(links, "directory", given);
        }
        if (dir.empty()) {
            std::cerr << "mixsph inspect: " << given
                      << ": a directory, and not a run directory (no checkpoints/); give a "
                         "checkpoint or frame file\n";
            return kBadInput;
        }
        if (!links_out.empty() && !follow_symlinks) {
            std::cerr << "mixsph inspect: " << links_out << "\n";
            return kBadInput;
        }
        const auto files = CheckpointStore(dir.string(), 1).list();
        if (files.empty()) {
            std::cerr << "mixsph inspect: " << given << ": the run has no checkpoint yet\n";
            return kBadInput;
        }
        path = files.front();
        std::cout << given << ": newest of " << files.size() << " checkpoint(s)\n";
    } else if (!std::filesystem::is_regular_file(given)) {
        std::cerr << "mixsph inspect: " << given << ": no such file\n";
        return kBadInput;
    }
    try {
        bool is_checkpoint = false;
        {
            const hid_t f =
                H5Fopen(path.c_str(), H5F_ACC_RDONLY, io::file_access_without_locking());
            if (f < 0) throw std::runtime_error(io::why_not_readable_hdf5(path));
            is_checkpoint = H5Aexists(f, "schema") > 0;
            H5Fclose(f);
        }
        return is_checkpoint ? inspect_checkpoint(path) : inspect_frame(path);
    } catch (const std::exception& e) {
        std::cerr << "mixsph inspect: " << path << ": " << printable(e.what()) << "\n";
        return kBadInput;
    }
}

} // namespace mixsph::runtime
