#pragma once
// Reads an output frame back (the schema of docs/outputs.md), for extraction. Every dataset is
// checked against its group's count; a damaged or foreign file is an error naming it.
#include <cstdint>
#include <limits>
#include <map>
#include <string>
#include <vector>

namespace mixsph::io {

struct FramePhase {
    std::size_t count = 0;
    /// field name -> row-major data, count x components
    std::map<std::string, std::vector<double>> fields;
    std::map<std::string, int> components;
    std::map<std::string, std::string> units; ///< each dataset's `units` attribute ("" if none)

    bool has(const std::string& f) const { return fields.count(f) != 0; }
    /// Component c of particle i of field f.
    double at(const std::string& f, std::size_t i, int c = 0) const {
        return fields.at(
            f)[i * static_cast<std::size_t>(components.at(f)) + static_cast<std::size_t>(c)];
    }
};

struct FrameData {
    double time = 0;
    std::int64_t step = 0;
    std::int64_t schema_version = 0;          ///< 0: a frame written before the attribute existed
    std::map<std::string, FramePhase> phases; ///< "water", "soil", "platen" (those present)
    /// What the frame says of the run that wrote it ("" and NaN in a frame from before
    /// these attributes, or where one is not of its type: they describe, nothing reads
    /// the particles through them)
    std::string version, git_revision, config_sha256;
    double dx = std::numeric_limits<double>::quiet_NaN();
    double h = std::numeric_limits<double>::quiet_NaN();
};

/// Reads the whole frame; throws std::runtime_error("frame PATH: ...") when it cannot.
FrameData read_frame(const std::string& path);

} // namespace mixsph::io
