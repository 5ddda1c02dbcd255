#include "jobs/manifest.hpp"

#include "io/case_config.hpp"
#include "io/config_schema.hpp"
#include "io/file_bytes.hpp"
#include "io/message_text.hpp"
#include "io/sha256.hpp"
#include "io/text_list.hpp"
#include "jobs/case_record.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <filesystem>
#include <map>
#include <set>

namespace fs = std::filesystem;

namespace mixsph::jobs {

bool is_safe_name(const std::string& name) {
    if (name.empty() || name.size() > 64 || name[0] == '.' || name[0] == '-') return false;
    for (const char c : name)
        if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '_' || c == '-'))
            return false;
    return true;
}

namespace {

using io::ConfigError;
using io::SourceLocation;

/// Collects errors against one manifest file.
struct Reader {
    std::string file;
    std::vector<ConfigError> errors;

    SourceLocation at(const YAML::Node& n) const {
        const YAML::Mark m = n.Mark();
        return {file, m.line >= 0 ? m.line + 1 : 0, m.column >= 0 ? m.column + 1 : 0};
    }
    void error(const YAML::Node& n, const std::string& key, const std::string& msg) {
        errors.push_back({at(n), key, msg});
    }

    /// A scalar (the node's text) or an error.
    bool scalar(const YAML::Node& n, const std::string& key, std::string& out) {
        if (!n.IsScalar()) {
            error(n, key, "expected a single value");
            return false;
        }
        if (n.Scalar().find('\0') != std::string::npos) {
            // a "\0" escape: the path or name would end there where the system reads it
            error(n, key, "the value holds a NUL byte");
            return false;
        }
        out = n.Scalar();
        return true;
    }

    /// yaml-cpp keeps every entry of a mapping and `node[key]` finds the first: a key
    /// given twice (two `sweep:`) would silently drop the second. Refused at every level.
    void no_duplicate_keys(const YAML::Node& n, const std::string& where) {
        if (n.IsMap()) {
            std::map<std::string, int> first_line;
            for (const auto& kv : n) {
                const std::string k = kv.first.IsScalar() ? kv.first.Scalar() : "?";
                const std::string path = where.empty() ? k : where + "." + k;
                const auto [it, fresh] = first_line.emplace(k, at(kv.first).line);
                if (!fresh)
                    error(kv.first, path,
                          "duplicate key (first set at line " + std::to_string(it->second) + ")");
                no_duplicate_keys(kv.second, path);
            }
        } else if (n.IsSequence()) {
            for (std::size_t i = 0; i < n.size(); ++i)
                no_duplicate_keys(n[i], where + "[" + std::to_string(i) + "]");
        }
    }
    bool integer(const YAML::Node& n, const std::string& key, long lo, long hi, long& out) {
        std::string t;
        if (!scalar(n, key, t)) return false;
        std::size_t used = 0;
        try {
            out = std::stol(t, &used);
        } catch (const std::exception&) {
            used = 0;
        }
        if (used == 0 || used != t.size() || out < lo || out > hi) {
            error(n, key,
                  "expected an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) +
                      "], got '" + io::value_as_shown(t) + "'");
            return false;
        }
        return true;
    }
    bool boolean(const YAML::Node& n, const std::string& key, bool& out) {
        std::string t;
        if (!scalar(n, key, t)) return false;
        if (t == "true" || t == "false") {
            out = t == "true";
            return true;
        }
        error(n, key, "expected true or false, got '" + io::value_as_shown(t) + "'");
        return false;
    }

    /// Checks that a mapping holds only the listed keys.
    void only_keys(const YAML::Node& map, const std::string& where,
                   const std::set<std::string>& allowed) {
        for (const auto& kv : map) {
            const std::string k = kv.first.Scalar();
            if (!allowed.count(k)) {
                error(kv.first, where.empty() ? k : where + "." + k,
                      "unknown key (expected one of: " +
                          io::joined({allowed.begin(), allowed.end()}) + ")");
            }
        }
    }

    /// `set: {section.key: value, ...}` appended to a case's overrides.
    void read_set(const YAML::Node& set, const std::string& where, CaseSpec& spec) {
        if (!set.IsMap()) {
            error(set, where, "expected a mapping of config keys to values");
            return;
        }
        for (const auto& kv : set) {
            const std::string key = kv.first.Scalar();
            if (!io::find_key(key)) {
                error(kv.first, where + "." + key, "unknown config key" + io::key_hint(key));
                continue;
            }
            std::string value;
            if (!scalar(kv.second, where + "." + key, value)) continue;
            add_override(spec, key, value, at(kv.second));
        }
    }

    static void add_override(CaseSpec& spec, const std::string& key, const std::string& value,
                             const SourceLocation& where) {
        spec.overrides.push_back(key + "=" + value);
        spec.override_where.push_back(where);
        spec.parameters[key] = value;
    }

    void read_policy(const YAML::Node& n, const std::string& where, CasePolicy& p) {
        long v = 0;
        if (n["threads"] && integer(n["threads"], where + ".threads", 1, 4096, v))
            p.threads = static_cast<int>(v);
        if (n["retries"] && integer(n["retries"], where + ".retries", 0, 100, v))
            p.retries = static_cast<int>(v);
        if (n["retry_physics"])
            boolean(n["retry_physics"], where + ".retry_physics", p.retry_physics);
    }

    /// A sweep axis: `key: [v1, v2, ...]`.
    bool read_axis(const YAML::Node& key_node, const YAML::Node& values, const std::string& where,
                   std::vector<std::pair<std::string, std::vector<YAML::Node>>>& axes) {
        const std::string key = key_node.Scalar();
        if (!io::find_key(key)) {
            error(key_node, where + "." + key, "unknown config key" + io::key_hint(key));
            return false;
        }
        if (!values.IsSequence() || values.size() == 0) {
            error(values, where + "." + key, "expected a non-empty list of values");
            return false;
        }
        std::vector<YAML::Node> list;
        for (const auto& v : values) {
            std::string t;
            if (scalar(v, where + "." + key, t)) list.push_back(v);
        }
        axes.emplace_back(key, list);
        return list.size() == values.size();
    }
};

std::string leaf(const std::string& key) {
    const auto d = key.rfind('.');
    return d == std::string::npos ? key : key.substr(d + 1);
}

/// "hydraulic_conductivity_5.0e-3": readable, and safe by construction.
std::string sweep_case_name(const std::vector<std::pair<std::string, std::string>>& combo) {
    std::string name;
    for (const auto& [key, value] : combo) {
        std::string v;
        for (const char c : value)
            v += (std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '-' || c == '+')
                     ? c
                     : '_';
        name += (name.empty() ? "" : "_") + leaf(key) + "_" + v;
    }
    if (name.size() > 64) name.resize(64);
    while (!name.empty() && (name[0] == '.' || name[0] == '-'))
        name.erase(0, 1);
    return name;
}

/// A path the manifest names for its root: relative, no "..", nothing odd.
bool is_safe_relative_path(const std::string& p) {
    if (p.empty() || p[0] == '/') return false;
    for (const auto& part : fs::path(p)) {
        const std::string s = part.string();
        if (s == "." || s.empty()) continue;
        if (s == ".." || !is_safe_name(s)) return false;
    }
    return true;
}

/// A case renamed in the manifest keeps the run it had. Its directory is named
/// <name>-<first 8 of id>, so a new name alone would start it again from t = 0 beside its
/// finished run; the old directory's job.json holds the whole id, which decides.
void keep_renamed_cases_runs(Manifest& m) {
    std::error_code ec;
    const auto missing = [&](const ResolvedCase& c) { return !fs::exists(c.dir, ec); };
    if (std::none_of(m.cases.begin(), m.cases.end(), missing)) return;
    std::map<std::string, std::string> dir_of_id; // the first of two old names
    for (const auto& r : recorded_cases(m.root))
        dir_of_id.emplace(r.id, r.dir);
    std::set<std::string> taken;
    for (const auto& c : m.cases)
        taken.insert(c.dir);
    for (auto& c : m.cases) {
        const auto it = dir_of_id.find(c.id);
        if (!missing(c) || it == dir_of_id.end() || taken.count(it->second)) continue;
        c.dir = it->second;
        m.duplicates.push_back("case " + c.spec.name +
                               " ran before under another name: it goes on in " +
                               fs::path(it->second).filename().string());
    }
}

/// The options the batch script sets itself, which an `extra` line may not set again
/// (sbatch takes a unique prefix of a long option too: `--arr` is `--array`).
const std::vector<std::string> kScriptOptions = {
    "array",     "job-name", "ntasks",     "cpus-per-task", "time",
    "signal",    "requeue",  "no-requeue", "open-mode",     "output",
    "partition", "account",  "qos",        "mem",           "constraint"};

/// `slurm: {account, qos, memory, constraint, extra}`: a site's directives, each checked
/// so that a line of the script can say nothing but the one option it is for.
void read_site_directives(Reader& r, const YAML::Node& s, SlurmSettings& out) {
    const auto chars_in = [](const std::string& v, const std::string& allowed) {
        return !v.empty() && v.size() <= 256 && std::all_of(v.begin(), v.end(), [&](char c) {
            return std::isalnum(static_cast<unsigned char>(c)) ||
                   allowed.find(c) != std::string::npos;
        });
    };
    if (s["account"] && r.scalar(s["account"], "slurm.account", out.account) &&
        !is_safe_name(out.account))
        r.error(s["account"], "slurm.account",
                "not a valid account name (letters, digits, '.', '_', '-')");
    if (s["qos"] && r.scalar(s["qos"], "slurm.qos", out.qos) && !is_safe_name(out.qos))
        r.error(s["qos"], "slurm.qos", "not a valid QoS name (letters, digits, '.', '_', '-')");
    if (s["memory"] && r.scalar(s["memory"], "slurm.memory", out.memory)) {
        const std::string& v = out.memory;
        const std::size_t digits = v.find_first_not_of("0123456789");
        const bool ok =
            !v.empty() && v[0] != '0' && digits != 0 && v.size() <= 12 &&
            (digits == std::string::npos ||
             (digits + 1 == v.size() && std::string("KMGT").find(v[digits]) != std::string::npos));
        if (!ok)
            r.error(s["memory"], "slurm.memory",
                    "expected a size such as 4G or 4000M (a whole number, then K, M, G or T; "
                    "megabytes without), got '" +
                        io::value_as_shown(v) + "'");
    }
    if (s["constraint"] && r.scalar(s["constraint"], "slurm.constraint", out.constraint) &&
        !chars_in(out.constraint, "_.-&|,()[]*:"))
        r.error(s["constraint"], "slurm.constraint",
                "not a node-feature expression (letters, digits and _ . - & | , ( ) [ ] * :)");
    if (const YAML::Node e = s["extra"]) {
        if (!e.IsSequence()) {
            r.error(e, "slurm.extra", "expected a list of sbatch options, e.g. [--mail-type=END]");
            return;
        }
        for (const auto& line : e) {
            std::string v;
            if (!r.scalar(line, "slurm.extra", v)) continue;
            const bool dashes = v.size() > 2 && v.compare(0, 2, "--") == 0;
            const std::string name = dashes ? v.substr(2, v.find('=') - 2) : std::string();
            const bool long_option =
                dashes && chars_in(name, "-") && std::isalpha(static_cast<unsigned char>(name[0]));
            const bool printable =
                std::all_of(v.begin(), v.end(), [](char c) { return c > ' ' && c < 0x7F; }) &&
                v.find_first_of("\"'\\`$") == std::string::npos;
            if (!long_option || !printable) {
                r.error(line, "slurm.extra",
                        "'" + io::value_as_shown(v) +
                            "' is not one sbatch long option (--name or --name=value, no spaces, "
                            "quotes, backslashes, '$' or '`')");
                continue;
            }
            const auto set_by_script = std::find_if(
                kScriptOptions.begin(), kScriptOptions.end(),
                [&](const std::string& o) { return o.compare(0, name.size(), name) == 0; });
            if (set_by_script != kScriptOptions.end()) {
                r.error(line, "slurm.extra",
                        "--" + name + ": the script sets --" + *set_by_script +
                            " itself (from the manifest's slurm keys and cases)");
                continue;
            }
            out.extra.push_back(v);
        }
    }
}

} // namespace

Manifest load_manifest(const std::string& path, const std::string& root_override) {
    Reader r{path, {}};
    Manifest m;
    m.path = path;
    std::string why;
    const auto read = io::read_file_bytes(path, &why, io::kTextInputLimit);
    if (!read)
        throw io::ConfigErrors({{{path, 0, 0}, "", "cannot read the manifest (" + why + ")"}});
    const std::string& text = *read;
    m.sha256 = io::sha256_hex(text);
    YAML::Node root;
    try {
        if (auto e = io::not_one_yaml_document(text, path)) throw io::ConfigErrors({*e});
        root = YAML::Load(text);
    } catch (const YAML::ParserException& e) {
        throw io::ConfigErrors({{{path, e.mark.line + 1, e.mark.column + 1},
                                 "",
                                 io::yaml_syntax_error(text, e.msg, e.mark.line + 1)}});
    }
    if (!root.IsMap())
        throw io::ConfigErrors({{{path, 1, 1}, "", "the manifest must be a mapping"}});
    // a case config where a manifest goes: one error that says so
    if (root["case"] && !root["campaign"])
        throw io::ConfigErrors(
            {{{path, root["case"].Mark().line + 1, 1},
              "case",
              "this is a case config, not a campaign manifest: run it with `mixsph run " + path +
                  "`, or name it as a manifest's `base:`"}});
    r.no_duplicate_keys(root, "");
    r.only_keys(root, "",
                {"campaign", "root", "base", "defaults", "cases", "sweep", "zip", "slurm"});
    const fs::path manifest_dir = fs::absolute(path).parent_path();

    for (const char* required : {"campaign", "base"})
        if (!root[required])
            r.errors.push_back({{path, 1, 1}, required, "required key is missing"});
    if (root["campaign"] && r.scalar(root["campaign"], "campaign", m.campaign) &&
        !is_safe_name(m.campaign))
        r.error(root["campaign"], "campaign",
                "'" + io::value_as_shown(m.campaign) +
                    "' is not a safe name (letters, digits, '.', '_', '-')");
    std::string root_text = m.campaign;
    if (root["root"] && r.scalar(root["root"], "root", root_text) &&
        !is_safe_relative_path(root_text))
        r.error(root["root"], "root",
                "'" + io::value_as_shown(root_text) +
                    "' must be a relative path below the manifest's directory, without '..' (use "
                    "--root for another place)");
    m.root = root_override.empty() ? (manifest_dir / root_text).lexically_normal().string()
                                   : fs::absolute(root_override).lexically_normal().string();
    std::string base_text;
    if (root["base"] && r.scalar(root["base"], "base", base_text)) {
        m.base_path = (manifest_dir / base_text).lexically_normal().string();
        if (!fs::is_regular_file(m.base_path))
            r.error(root["base"], "base", "no such config: " + m.base_path);
    }

    CaseSpec defaults;
    if (const YAML::Node d = root["defaults"]) {
        if (!d.IsMap()) {
            r.error(d, "defaults", "expected a mapping");
        } else {
            r.only_keys(d, "defaults", {"set", "threads", "retries", "retry_physics"});
            if (d["set"]) r.read_set(d["set"], "defaults.set", defaults);
            r.read_policy(d, "defaults", defaults.policy);
        }
    }
    defaults.parameters.clear(); // a case's parameters are what distinguishes it

    std::vector<CaseSpec> specs;
    if (const YAML::Node cases = root["cases"]) {
        if (!cases.IsSequence()) r.error(cases, "cases", "expected a list of cases");
        for (std::size_t i = 0; cases.IsSequence() && i < cases.size(); ++i) {
            const YAML::Node c = cases[i];
            const std::string where = "cases[" + std::to_string(i) + "]";
            if (!c.IsMap()) {
                r.error(c, where, "expected a mapping with name and set");
                continue;
            }
            r.only_keys(c, where, {"name", "set", "threads", "retries", "retry_physics"});
            CaseSpec s = defaults;
            if (!c["name"]) {
                r.error(c, where + ".name", "required key is missing");
                continue;
            }
            if (!r.scalar(c["name"], where + ".name", s.name)) continue;
            s.name_where = r.at(c["name"]);
            if (!is_safe_name(s.name)) {
                r.error(c["name"], where + ".name",
                        "'" + io::value_as_shown(s.name) +
                            "' is not a safe name: letters, digits, '.', '_', '-', at most 64, "
                            "not starting with '.' or '-' (no paths)");
                continue;
            }
            if (c["set"]) r.read_set(c["set"], where + ".set", s);
            r.read_policy(c, where, s.policy);
            specs.push_back(std::move(s));
        }
    }

    // sweep: Cartesian product of its axes; zip: lists walked together; both: product.
    std::vector<std::pair<std::string, std::vector<YAML::Node>>> sweep_axes, zip_axes;
    bool axes_ok = true;
    for (const char* section : {"sweep", "zip"}) {
        const YAML::Node s = root[section];
        if (!s) continue;
        if (!s.IsMap()) {
            r.error(s, section, "expected a mapping of config keys to lists of values");
            axes_ok = false;
            continue;
        }
        for (const auto& kv : s)
            axes_ok &= r.read_axis(kv.first, kv.second, section,
                                   section[0] == 's' ? sweep_axes : zip_axes);
    }
    std::size_t zip_rows = zip_axes.empty() ? 1 : zip_axes.front().second.size();
    for (const auto& [key, values] : zip_axes)
        if (values.size() != zip_rows) {
            r.error(root["zip"][key], "zip." + key,
                    "has " + std::to_string(values.size()) + " values, the first list has " +
                        std::to_string(zip_rows) + ": zipped lists must have equal lengths");
            axes_ok = false;
        }
    if (axes_ok && (!sweep_axes.empty() || !zip_axes.empty())) {
        std::size_t combos = zip_rows;
        for (const auto& a : sweep_axes)
            combos *= a.second.size();
        if (combos > 10000)
            r.error(root[sweep_axes.empty() ? "zip" : "sweep"], "sweep",
                    std::to_string(combos) + " cases: more than 10000 is surely a mistake");
        else
            for (std::size_t c = 0; c < combos; ++c) {
                CaseSpec s = defaults;
                std::vector<std::pair<std::string, std::string>> combo;
                // the zipped row varies fastest, then the sweep's last axis, ... its first
                const std::size_t row = c % zip_rows;
                std::size_t rest = c / zip_rows;
                for (auto a = sweep_axes.rbegin(); a != sweep_axes.rend(); ++a) {
                    const std::size_t k = rest % a->second.size();
                    rest /= a->second.size();
                    combo.insert(combo.begin(), {a->first, a->second[k].Scalar()});
                    Reader::add_override(s, a->first, a->second[k].Scalar(), r.at(a->second[k]));
                }
                for (const auto& [key, values] : zip_axes) {
                    combo.emplace_back(key, values[row].Scalar());
                    Reader::add_override(s, key, values[row].Scalar(), r.at(values[row]));
                }
                s.name = sweep_case_name(combo);
                s.name_where = s.override_where.back(); // the last value it was named by
                specs.push_back(std::move(s));
            }
    }

    if (const YAML::Node s = root["slurm"]) {
        if (!s.IsMap()) {
            r.error(s, "slurm", "expected a mapping");
        } else {
            r.only_keys(s, "slurm",
                        {"time_minutes", "signal_seconds", "throttle", "partition", "account",
                         "qos", "memory", "constraint", "extra"});
            if (s["time_minutes"])
                r.integer(s["time_minutes"], "slurm.time_minutes", 1, 525600, m.slurm.time_minutes);
            if (s["signal_seconds"])
                r.integer(s["signal_seconds"], "slurm.signal_seconds", 10, 65535,
                          m.slurm.signal_seconds);
            if (s["throttle"])
                r.integer(s["throttle"], "slurm.throttle", 1, 100000, m.slurm.throttle);
            if (s["partition"] && r.scalar(s["partition"], "slurm.partition", m.slurm.partition) &&
                !is_safe_name(m.slurm.partition))
                r.error(s["partition"], "slurm.partition", "not a valid partition name");
            read_site_directives(r, s, m.slurm);
        }
    }
    if (specs.empty() && r.errors.empty())
        r.errors.push_back(
            {{path, 1, 1}, "cases", "the manifest defines no case (cases: or sweep:)"});

    std::set<std::string> names;
    for (const auto& s : specs)
        if (!names.insert(s.name).second)
            r.errors.push_back({s.name_where, "name", "two cases are named '" + s.name + "'"});
    if (m.base_path.empty() || !fs::is_regular_file(m.base_path)) {
        io::sort_errors(r.errors);
        throw io::ConfigErrors(r.errors);
    }

    // Resolve every case against the base; override errors point into the manifest.
    const std::string base_text_bytes =
        io::read_file_bytes(m.base_path, nullptr, io::kTextInputLimit).value_or("");
    std::set<std::string> reported;
    std::map<std::string, std::string> name_of_id;
    std::map<std::string, io::Config> config_of_id; // to tell a duplicate from a variant
    for (auto& s : specs) {
        std::vector<ConfigError> errs;
        io::CaseConfig cc;
        try {
            io::Config c = io::read_config_text(base_text_bytes, m.base_path, s.overrides);
            errs = c.errors;
            if (errs.empty()) cc = io::to_case_config(c);
        } catch (const io::ConfigErrors& e) {
            errs = e.errors;
        }
        for (auto e : errs) {
            if (e.where.file == "--set" && e.where.line >= 1 &&
                e.where.line <= static_cast<int>(s.override_where.size()))
                e.where = s.override_where[e.where.line - 1];
            e.message = "case " + s.name + ": " + e.message;
            if (reported.insert(e.format()).second) r.errors.push_back(e);
        }
        if (!errs.empty()) continue;
        ResolvedCase rc;
        rc.spec = s;
        rc.config_yaml = cc.config.canonical_yaml();
        // the id hashes only what differs from the defaults, so that a newer mixsph,
        // which may add keys with defaults, still finds a campaign's finished cases
        rc.id = io::sha256_hex(cc.config.identity_yaml()).substr(0, 12);
        rc.dir = (fs::path(m.root) / (s.name + "-" + rc.id.substr(0, 8))).string();
        rc.end_time = cc.run.end_time;
        rc.dt = cc.sim.numerics.water_dt();
        const auto [it, fresh] = name_of_id.emplace(rc.id, s.name);
        if (fresh) config_of_id.emplace(rc.id, cc.config);
        if (!fresh) {
            // the same case, but to another end or with other output: one run directory
            // cannot be both (the id leaves out what a resume may change)
            const io::ConfigDrift d = io::config_drift(config_of_id.at(rc.id), cc.config);
            if (!d.allowed.empty()) {
                r.errors.push_back({s.name_where, "name",
                                    "case " + s.name + " is case " + it->second +
                                        " with only what a resume may change changed (" +
                                        io::joined(d.allowed, "; ") +
                                        "): they would share one run; give them the same values"});
                continue;
            }
            m.duplicates.push_back("case " + s.name + " resolves to the same config as case " +
                                   it->second + ": it runs once, as " + it->second);
            continue;
        }
        m.cases.push_back(std::move(rc));
    }
    if (!r.errors.empty()) {
        io::sort_errors(r.errors);
        throw io::ConfigErrors(r.errors);
    }
    keep_renamed_cases_runs(m);
    return m;
}

} // namespace mixsph::jobs
