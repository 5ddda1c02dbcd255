#include "jobs/slurm_script.hpp"

#include "jobs/case_lock.hpp"
#include "jobs/case_state.hpp"

#include <algorithm>
#include <filesystem>

namespace fs = std::filesystem;

namespace mixsph::jobs {

namespace {

/// Single-quoted for bash.
std::string quoted(const std::string& s) {
    std::string q = "'";
    for (const char c : s)
        q += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return q + "'";
}

/// Double-quoted for sbatch's reading of an #SBATCH line, which splits at white space
/// outside double quotes and takes a backslash as an escape (a root may hold spaces).
std::string directive_quoted(const std::string& s) {
    std::string q = "\"";
    for (const char c : s) {
        if (c == '"' || c == '\\') q += '\\';
        q += c;
    }
    return q + "\"";
}

std::string index_list(const std::vector<std::size_t>& idx) {
    std::string s;
    for (const auto i : idx)
        s += (s.empty() ? "" : ",") + std::to_string(i);
    return s;
}

} // namespace

SlurmScript make_slurm_script(const Manifest& m, const std::string& binary,
                              const std::string& root_override, bool follow_symlinks) {
    SlurmScript out;
    const double now = epoch_seconds();
    int threads = 1;
    for (std::size_t i = 0; i < m.cases.size(); ++i) {
        const std::string s = inspect_case(m.cases[i], now).state;
        if (s == "done" || s == "failed") continue;
        out.indices.push_back(i);
        threads = std::max(threads, m.cases[i].spec.policy.threads);
    }
    const fs::path dir = fs::path(m.root) / "slurm";
    out.path = (dir / (m.campaign + ".sbatch")).string();
    const std::string manifest = fs::absolute(m.path).string();
    // the ids pin each index to its case: if the manifest is edited while the array
    // waits, a task refuses instead of running whatever case moved to its index
    std::string ids = "ids=(";
    for (std::size_t k = 0; k < m.cases.size(); ++k)
        ids += (k ? " " : "") + m.cases[k].id;
    ids += ")\n";
    std::string worker = quoted(binary) + " jobs worker " + quoted(manifest) +
                         " --index \"$SLURM_ARRAY_TASK_ID\" --id \"${ids[$SLURM_ARRAY_TASK_ID]}\"";
    if (!root_override.empty()) worker += " --root " + quoted(fs::absolute(root_override).string());
    if (follow_symlinks) worker += " --follow-symlinks";
    std::string t;
    t += "#!/bin/bash\n";
    t += "# Written by `mixsph jobs slurm` for campaign " + m.campaign + " (manifest sha256 " +
         m.sha256.substr(0, 12) + "). One array task per unfinished case.\n";
    t += "#SBATCH --job-name=" + m.campaign + "\n";
    t += "#SBATCH --array=" + index_list(out.indices) + "%" + std::to_string(m.slurm.throttle) +
         "\n";
    t += "#SBATCH --ntasks=1\n";
    t += "#SBATCH --cpus-per-task=" + std::to_string(threads) + "\n";
    t += "#SBATCH --time=" + std::to_string(m.slurm.time_minutes) + "\n";
    t += "#SBATCH --signal=B:USR1@" + std::to_string(m.slurm.signal_seconds) + "\n";
    t += "#SBATCH --requeue\n";
    t += "#SBATCH --open-mode=append\n";
    t += "#SBATCH --output=" + directive_quoted((dir / "%A_%a.out").string()) + "\n";
    if (!m.slurm.partition.empty())
        t += "#SBATCH --partition=" + directive_quoted(m.slurm.partition) + "\n";
    // the site's directives, validated by the manifest's reader (one option a line)
    if (!m.slurm.account.empty())
        t += "#SBATCH --account=" + directive_quoted(m.slurm.account) + "\n";
    if (!m.slurm.qos.empty()) t += "#SBATCH --qos=" + directive_quoted(m.slurm.qos) + "\n";
    if (!m.slurm.memory.empty()) t += "#SBATCH --mem=" + m.slurm.memory + "\n";
    if (!m.slurm.constraint.empty())
        t += "#SBATCH --constraint=" + directive_quoted(m.slurm.constraint) + "\n";
    for (const auto& line : m.slurm.extra)
        t += "#SBATCH " + line + "\n";
    t += R"SH(
echo "task ${SLURM_ARRAY_TASK_ID} of job ${SLURM_ARRAY_JOB_ID} (job ${SLURM_JOB_ID}), restart ${SLURM_RESTART_COUNT:-0}, on $(hostname) at $(date -Is)"
# The worker runs in the background so this shell can take SLURM's signal and pass it on.
)SH";
    t += ids;
    t += worker + " &\n";
    t += R"SH(child=$!
trap 'echo "forwarding USR1 (time limit near)"; kill -USR1 "$child" 2>/dev/null' USR1
trap 'kill -TERM "$child" 2>/dev/null' TERM
while kill -0 "$child" 2>/dev/null; do wait "$child"; done
wait "$child"
rc=$?
echo "worker exit ${rc} at $(date -Is)"
if [ "$rc" -eq 3 ]; then
    # stopped after a checkpoint (time limit): run again and resume from it. The task by
    # its array name: one task's SLURM_JOB_ID is the array's own id, which scontrol reads
    # as the whole array (its running siblings would be killed and started again).
    echo "requeueing ${SLURM_ARRAY_JOB_ID}_${SLURM_ARRAY_TASK_ID}"
    scontrol requeue "${SLURM_ARRAY_JOB_ID}_${SLURM_ARRAY_TASK_ID}"
fi
exit "$rc"
)SH";
    out.text = t;
    return out;
}

} // namespace mixsph::jobs
