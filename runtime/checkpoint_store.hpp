#pragma once
// Where checkpoints live and how they are committed (docs/restart.md): write NAME.tmp,
// fsync, re-open and verify every array against memory, record the whole-file SHA-256
// beside it (sha256sum format), rename, fsync the directory; only then delete the
// oldest beyond `keep`. Loading takes the newest checkpoint that passes every check and
// says why it skipped the others.
#include "io/checkpoint.hpp"

#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace mixsph::runtime {

struct CheckpointAborted : std::runtime_error {
    using std::runtime_error::runtime_error;
};

class CheckpointStore {
  public:
    CheckpointStore(std::string dir, int keep);

    /// Checkpoint files present (committed names only), newest (highest step) first.
    std::vector<std::string> list() const;

    /// Commits a checkpoint; `abort()` is polled between stages and, when true, the
    /// temporary file is removed and CheckpointAborted thrown (the last one stays valid).
    /// Returns the committed path. Throws std::runtime_error on I/O failure (tmp removed).
    std::string write(const io::CheckpointMeta& meta, const std::vector<io::PhaseRef>& phases,
                      const std::function<bool()>& abort);

    /// Verifies the file against its SHA-256 sidecar; returns "" or the reason it fails.
    std::string check_sum(const std::string& path) const;

    const std::string& dir() const { return dir_; }
    double last_write_seconds() const { return last_write_seconds_; }

  private:
    std::string dir_;
    int keep_;
    double last_write_seconds_ = 0;
};

/// "checkpoint_000000001234.h5"
std::string checkpoint_name(std::int64_t step);

} // namespace mixsph::runtime
