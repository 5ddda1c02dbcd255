#pragma once
// A campaign manifest (docs/cli.md, docs/jobs.md): a base config, named cases and sweeps of
// `set` overrides, resolved into the list of cases the queue runs. Reading validates as
// strictly as a config does: every error at once, FILE:LINE:COL, nothing written.
#include "io/config.hpp"

#include <map>
#include <string>
#include <vector>

namespace mixsph::jobs {

/// How the queue treats one case (per case, or from `defaults`).
struct CasePolicy {
    int threads = 1;
    int retries = 1;            ///< extra attempts after an internal error (or a crash)
    bool retry_physics = false; ///< also retry a physics failure (exit 4)
};

/// What `jobs slurm` writes into the sbatch script.
struct SlurmSettings {
    long time_minutes = 60;    ///< --time per array task; a stopped task requeues itself
    long signal_seconds = 120; ///< --signal=B:USR1@SECONDS before the limit
    long throttle = 4;         ///< %N: array tasks running at once
    std::string partition;     ///< empty: the cluster's default
    // A site's directives, each validated (docs/jobs.md); empty: not written.
    std::string account;            ///< --account
    std::string qos;                ///< --qos
    std::string memory;             ///< --mem, e.g. 4G
    std::string constraint;         ///< --constraint, node features
    std::vector<std::string> extra; ///< further `--option[=value]` #SBATCH lines
};

/// One case as the manifest lists it, before resolution.
struct CaseSpec {
    std::string name;
    io::SourceLocation name_where;      ///< its `name:`, or the sweep value that named it
    std::vector<std::string> overrides; ///< "key=value", defaults first
    std::vector<io::SourceLocation> override_where; ///< where each override was written
    std::map<std::string, std::string> parameters;  ///< the swept / set keys and values
    CasePolicy policy;
};

/// A case resolved to a full config.
struct ResolvedCase {
    CaseSpec spec;
    std::string config_yaml; ///< canonical resolved config (what DIR/config.yaml holds)
    std::string id;          ///< first 12 hex digits of sha256(config_yaml)
    std::string dir;         ///< ROOT/<name>-<id>: the case directory
    double end_time = 0;
    double dt = 0; ///< its fixed (water's) step (with end_time, the step its run stops at)
};

struct Manifest {
    std::string path;   ///< the manifest file as given
    std::string sha256; ///< of its bytes
    std::string campaign;
    std::string root;      ///< absolute campaign root
    std::string base_path; ///< absolute path of the base config
    SlurmSettings slurm;
    std::vector<ResolvedCase> cases; ///< unique configs, manifest order
    /// Notes on which run a case is: "case B resolves to the same config as case A" (run
    /// once, as A), "case B ran before under another name" (it goes on in that directory).
    std::vector<std::string> duplicates;
};

/// Reads, validates and resolves MANIFEST. `root_override` (if non-empty) replaces the
/// manifest's `root` (e.g. a cluster's scratch directory). Throws io::ConfigErrors.
Manifest load_manifest(const std::string& path, const std::string& root_override = "");

/// A name fit for a directory: letters, digits, '.', '_', '-', at most 64 characters,
/// not starting with '.' or '-'. The queue refuses any other case or campaign name.
bool is_safe_name(const std::string& name);

} // namespace mixsph::jobs
