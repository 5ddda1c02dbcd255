#include "runtime/checkpoint_store.hpp"

#include "io/atomic_file.hpp"
#include "io/file_bytes.hpp"
#include "io/sha256.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>

namespace fs = std::filesystem;

namespace mixsph::runtime {

namespace {
std::string file_bytes(const std::string& path) {
    std::string why;
    auto bytes = io::read_file_bytes(path, &why);
    if (!bytes) throw std::runtime_error("cannot read " + path + " (" + why + ")");
    return std::move(*bytes);
}

bool is_checkpoint_name(const std::string& name) {
    return name.rfind("checkpoint_", 0) == 0 && name.size() > 14 &&
           name.compare(name.size() - 3, 3, ".h5") == 0;
}

/// Reads every array back and compares it byte for byte with memory.
void verify_against_memory(const std::string& path, const io::CheckpointMeta& meta,
                           const std::vector<io::PhaseRef>& phases) {
    io::CheckpointReader r(path);
    const io::CheckpointMeta m = r.meta();
    if (m.step != meta.step || m.time != meta.time || m.config_sha256 != meta.config_sha256)
        throw std::runtime_error("verification of " + path + " failed: scalars differ");
    for (const auto& ph : phases) {
        if (r.phase_count(ph.name) != ph.count)
            throw std::runtime_error("verification of " + path + " failed: " + ph.name + " count");
        // read into fresh columns shaped like the phase's, then compare
        std::vector<RealColumn> real;
        std::vector<IndexColumn> index;
        FieldRegistry copy;
        for (const auto& f : ph.registry.real) {
            RealField g{f.name, f.units, f.role, {}};
            for (std::size_t c = 0; c < f.columns.size(); ++c)
                real.emplace_back(ph.count);
            copy.real.push_back(g);
        }
        for (std::size_t k = 0, col = 0; k < copy.real.size(); ++k)
            for (std::size_t c = 0; c < ph.registry.real[k].columns.size(); ++c)
                copy.real[k].columns.push_back(&real[col++]);
        index.reserve(ph.registry.index.size());
        for (const auto& f : ph.registry.index) {
            index.emplace_back(ph.count);
            copy.index.push_back({f.name, &index.back()});
        }
        r.read_phase(ph.name, copy, ph.count);
        for (std::size_t k = 0; k < copy.real.size(); ++k)
            for (std::size_t c = 0; c < copy.real[k].columns.size(); ++c)
                if (std::memcmp(copy.real[k].columns[c]->data(),
                                ph.registry.real[k].columns[c]->data(),
                                ph.count * sizeof(double)) != 0)
                    throw std::runtime_error("verification of " + path + " failed: " + ph.name +
                                             "/" + copy.real[k].name + " differs from memory");
        for (std::size_t k = 0; k < copy.index.size(); ++k)
            if (std::memcmp(copy.index[k].column->data(), ph.registry.index[k].column->data(),
                            ph.count * sizeof(std::int64_t)) != 0)
                throw std::runtime_error("verification of " + path + " failed: " + ph.name + "/" +
                                         copy.index[k].name + " differs from memory");
    }
}
} // namespace

std::string checkpoint_name(std::int64_t step) {
    char b[48];
    std::snprintf(b, sizeof b, "checkpoint_%012lld.h5", static_cast<long long>(step));
    return b;
}

CheckpointStore::CheckpointStore(std::string dir, int keep) : dir_(std::move(dir)), keep_(keep) {
    fs::create_directories(dir_);
}

std::vector<std::string> CheckpointStore::list() const {
    std::vector<std::string> names;
    std::error_code ec;
    for (const auto& e : fs::directory_iterator(dir_, ec)) {
        const std::string n = e.path().filename().string();
        if (is_checkpoint_name(n)) names.push_back(n);
    }
    // the zero-padded step makes name order step order
    std::sort(names.rbegin(), names.rend());
    std::vector<std::string> paths;
    for (const auto& n : names)
        paths.push_back(dir_ + "/" + n);
    return paths;
}

std::string CheckpointStore::check_sum(const std::string& path) const {
    std::ifstream side(path + ".sha256");
    if (!side) return "its checksum file " + path + ".sha256 is missing";
    std::string recorded;
    side >> recorded;
    std::string actual;
    try {
        actual = io::sha256_hex(file_bytes(path));
    } catch (const std::exception& e) {
        return e.what();
    }
    if (recorded != actual) return "SHA-256 mismatch (the file is truncated or corrupted)";
    return "";
}

std::string CheckpointStore::write(const io::CheckpointMeta& meta,
                                   const std::vector<io::PhaseRef>& phases,
                                   const std::function<bool()>& abort) {
    const auto t0 = std::chrono::steady_clock::now();
    const std::string final_path = dir_ + "/" + checkpoint_name(meta.step);
    const std::string tmp = final_path + ".tmp";
    auto fail = [&](auto&& error) {
        std::remove(tmp.c_str());
        throw error;
    };
    try {
        io::write_checkpoint_file(tmp, meta, phases);
        if (abort()) fail(CheckpointAborted("checkpoint write abandoned on request"));
        io::fsync_path(tmp);
        verify_against_memory(tmp, meta, phases);
        if (abort()) fail(CheckpointAborted("checkpoint write abandoned on request"));
        const std::string sum = io::sha256_hex(file_bytes(tmp));
        io::write_file_atomically(final_path + ".sha256",
                                  sum + "  " + checkpoint_name(meta.step) + "\n");
        io::commit_file(tmp, final_path);
    } catch (const CheckpointAborted&) {
        throw;
    } catch (const std::bad_alloc&) { // not an I/O failure: the caller says what it is
        std::remove(tmp.c_str());
        throw;
    } catch (const std::exception& e) {
        std::remove(tmp.c_str());
        throw std::runtime_error(std::string("cannot write checkpoint ") + final_path + ": " +
                                 e.what());
    }
    // only now: drop the oldest beyond keep
    const auto all = list();
    for (std::size_t k = static_cast<std::size_t>(std::max(keep_, 1)); k < all.size(); ++k) {
        std::remove(all[k].c_str());
        std::remove((all[k] + ".sha256").c_str());
    }
    last_write_seconds_ =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return final_path;
}

} // namespace mixsph::runtime
