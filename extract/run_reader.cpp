#include "extract/run_reader.hpp"

#include "io/campaign_layout.hpp"
#include "io/frame_writer.hpp"
#include "runtime/run_directory.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace fs = std::filesystem;

namespace mixsph::extract {

RunFrames open_run(const std::string& dir, bool follow_symlinks) {
    const fs::path d(dir), cfg = d / "config.yaml", frames = d / "frames";
    // a file where a run directory goes: a manifest most likely (extract runout m.yaml)
    if (fs::is_regular_file(d))
        throw ExtractError(dir + ": a file, not a run directory (a run's --out)" +
                           (d.extension() == ".yaml" || d.extension() == ".yml"
                                ? std::string("; for a campaign manifest: --campaign ") + dir
                                : std::string()));
    if (!fs::is_directory(d)) throw ExtractError(dir + ": no such directory");
    if (!fs::is_regular_file(cfg) || !fs::is_directory(frames)) {
        // a campaign's case directory holds its run one level down, and its root holds
        // the queue's log (docs/jobs.md)
        if (const auto run = io::campaign_case_run(d))
            throw ExtractError(dir + ": a campaign case's directory; its run is " + run->string());
        if (io::is_campaign_root(d))
            throw ExtractError(dir +
                               ": a campaign's root; give its manifest with --campaign, or one "
                               "case's run (" +
                               dir + "/<case>/run)");
        throw ExtractError(dir + ": not a mixsph run directory (no config.yaml or frames/)");
    }
    if (const std::string links = runtime::links_out_of_run_directory(dir);
        !links.empty() && !follow_symlinks)
        throw ExtractError(links);
    RunFrames r{dir,
                [&] {
                    try {
                        return io::load_case_config(cfg.string(), {});
                    } catch (const io::ConfigErrors& e) {
                        throw ExtractError(cfg.string() + ": unreadable config:\n" + e.format());
                    }
                }(),
                {},
                {}};
    std::vector<std::string> files;
    for (const auto& e : fs::directory_iterator(frames)) {
        const std::string name = e.path().filename().string();
        if (name.rfind("frame_", 0) == 0 && e.path().extension() == ".h5")
            files.push_back(e.path().string());
    }
    std::sort(files.begin(), files.end());
    if (files.empty()) throw ExtractError(dir + ": the run has no frames yet");
    for (const auto& f : files) {
        try {
            r.times.push_back(io::read_frame_time(f));
        } catch (const std::exception& e) {
            throw ExtractError(std::string("damaged frame: ") + e.what());
        }
    }
    r.files = std::move(files);
    return r;
}

std::size_t RunFrames::nearest(double t) const {
    const double every = config.run.output_every;
    if (t < times.front() - 0.5 * every || t > times.back() + 0.5 * every) {
        std::ostringstream m;
        m << dir << ": time " << t << " s is outside the run's frames (" << times.front() << " to "
          << times.back() << " s)";
        throw ExtractError(m.str());
    }
    std::size_t best = 0;
    for (std::size_t k = 1; k < times.size(); ++k)
        if (std::abs(times[k] - t) < std::abs(times[best] - t)) best = k;
    return best;
}

io::FrameData RunFrames::read(std::size_t k) const {
    try {
        return io::read_frame(files.at(k));
    } catch (const std::runtime_error& e) {
        throw ExtractError(std::string("damaged frame: ") + e.what());
    }
}

std::map<std::string, std::vector<double>> read_series(const std::string& dir) {
    std::map<std::string, std::vector<double>> cols;
    std::ifstream in(fs::path(dir) / "series.csv");
    std::string line;
    if (!std::getline(in, line)) return cols;
    std::vector<std::string> names;
    std::stringstream hs(line);
    for (std::string h; std::getline(hs, h, ',');)
        names.push_back(h);
    while (std::getline(in, line)) {
        std::stringstream ls(line);
        std::size_t k = 0;
        for (std::string v; std::getline(ls, v, ',') && k < names.size(); ++k)
            cols[names[k]].push_back(std::strtod(v.c_str(), nullptr));
    }
    return cols;
}

} // namespace mixsph::extract
