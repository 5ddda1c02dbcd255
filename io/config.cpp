#include "io/config.hpp"

#include "io/config_schema.hpp"
#include "io/file_bytes.hpp"
#include "io/message_text.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <set>
#include <sstream>

namespace mixsph::io {

std::string ConfigError::format() const {
    std::ostringstream o;
    o << where.file;
    if (where.line > 0) o << ':' << where.line << ':' << where.col; // 0: the file as a whole
    // the key as read from the file: the file may be anything (a symlinked config.yaml)
    o << ": " << (key.empty() ? "" : key_as_shown(key) + ": ") << message;
    return o.str();
}

std::string ConfigErrors::format() const {
    std::string s;
    for (const auto& e : errors)
        s += e.format() + "\n";
    return s;
}

namespace {

SourceLocation at(const std::string& file, const YAML::Mark& m) {
    // yaml-cpp marks are 0-based, and -1 when unknown
    return {file, m.line >= 0 ? m.line + 1 : 0, m.column >= 0 ? m.column + 1 : 0};
}

bool parse_real(const std::string& t, double& out) {
    if (t.empty()) return false;
    const char* b = t.data();
    const char* e = b + t.size();
    if (*b == '+') ++b;
    auto r = std::from_chars(b, e, out);
    return r.ec == std::errc() && r.ptr == e && std::isfinite(out);
}

bool parse_integer(const std::string& t, long& out) {
    if (t.empty()) return false;
    // decimal only: "017" must not silently become octal 15
    if (t.size() > 1 && t[0] == '0') return false;
    auto r = std::from_chars(t.data(), t.data() + t.size(), out);
    return r.ec == std::errc() && r.ptr == t.data() + t.size();
}

} // namespace

std::string canonical_real(double v) {
    char buf[64];
    auto r = std::to_chars(buf, buf + sizeof buf, v);
    std::string s(buf, r.ptr);
    // keep it a YAML float, not an int, so the type survives a round trip
    if (s.find_first_of(".eEn") == std::string::npos) s += ".0";
    return s;
}

namespace {

std::string describe_range(const KeySpec& k) {
    std::ostringstream o;
    if (k.min > -1e307) o << (k.min_open ? "> " : ">= ") << k.min;
    if (k.max < 1e307) o << (k.min > -1e307 ? " and " : "") << (k.max_open ? "< " : "<= ") << k.max;
    return o.str();
}

/// Checks a raw scalar against its spec; on success returns the canonical text.
bool check_value(const KeySpec& k, const std::string& raw, std::string& canonical,
                 std::string& why) {
    switch (k.type) {
    case ValueType::Real: {
        if (!k.keyword.empty() && raw == k.keyword) {
            canonical = raw;
            return true;
        }
        double v;
        if (!parse_real(raw, v)) {
            why = "expected a number" + (k.keyword.empty() ? "" : " or " + k.keyword) + ", got '" +
                  value_as_shown(raw) + "'";
            return false;
        }
        if ((k.min_open ? v <= k.min : v < k.min) || (k.max_open ? v >= k.max : v > k.max)) {
            why = "value " + value_as_shown(raw) + " out of range (must be " + describe_range(k) +
                  ")";
            return false;
        }
        canonical = canonical_real(v);
        return true;
    }
    case ValueType::Integer: {
        if (!k.keyword.empty() && raw == k.keyword) {
            canonical = raw;
            return true;
        }
        long v;
        if (!parse_integer(raw, v)) {
            why = "expected a whole number (decimal)" +
                  (k.keyword.empty() ? "" : " or " + k.keyword) + ", got '" + value_as_shown(raw) +
                  "'";
            return false;
        }
        const double x = static_cast<double>(v);
        if ((k.min_open ? x <= k.min : x < k.min) || (k.max_open ? x >= k.max : x > k.max)) {
            why = "value " + value_as_shown(raw) + " out of range (must be " + describe_range(k) +
                  ")";
            return false;
        }
        canonical = std::to_string(v);
        return true;
    }
    case ValueType::Choice: {
        for (const auto& c : k.choices)
            if (raw == c) {
                canonical = raw;
                return true;
            }
        why = "'" + value_as_shown(raw) + "' is not one of:";
        for (const auto& c : k.choices)
            why += " " + c;
        return false;
    }
    case ValueType::String:
        canonical = raw;
        return true;
    }
    return false;
}

struct RawEntry {
    std::string text;
    SourceLocation where;
    std::string written; ///< the name it was given: the key or an alias of it
};

/// Reads the document's keys into `raw`; false when the document itself could not be
/// read (syntax, empty, not a mapping), so that no key of it can be called missing.
} // namespace

std::string yaml_syntax_error(const std::string& text, const std::string& parser_message,
                              int error_line) {
    std::string out = "YAML syntax error: " + parser_message;
    std::size_t begin = 0;
    for (int line = 1; begin < text.size() && line <= error_line; ++line) {
        const std::size_t end = std::min(text.find('\n', begin), text.size());
        const std::size_t first = text.find_first_not_of(' ', begin);
        if (first < end && text[first] == '\t')
            return out + "; line " + std::to_string(line) +
                   " is indented with a tab, which YAML does not allow: indent with spaces";
        begin = end + 1;
    }
    return out;
}

namespace {
bool is_document_marker(const std::string& line) {
    for (const char* m : {"---", "..."})
        if (line.rfind(m, 0) == 0 &&
            (line.size() == 3 || line[3] == ' ' || line[3] == '\t' || line[3] == '\r'))
            return true;
    return false;
}

/// The key a line sets ("base" of "  base: x"), or "" when it sets none.
std::string key_of_line(const std::string& line) {
    const std::size_t b = line.find_first_not_of(" -\t");
    const std::size_t colon = line.find(':');
    if (b == std::string::npos || colon == std::string::npos || colon < b) return "";
    std::string k = line.substr(b, colon - b);
    while (!k.empty() && (k.back() == ' ' || k.back() == '\t'))
        k.pop_back();
    return k;
}
} // namespace

std::optional<ConfigError> not_one_yaml_document(const std::string& text, const std::string& file) {
    std::vector<std::string> lines;
    for (std::size_t b = 0; b <= text.size();) {
        const std::size_t e = std::min(text.find('\n', b), text.size());
        lines.push_back(text.substr(b, e - b));
        b = e + 1;
    }
    for (std::size_t i = 0; i < lines.size(); ++i) {
        const std::size_t nul = lines[i].find('\0');
        if (nul == std::string::npos) continue;
        return ConfigError({file, static_cast<int>(i + 1), static_cast<int>(nul + 1)},
                           key_of_line(lines[i].substr(0, nul)),
                           "a NUL byte: the file is not text (a value would be cut short "
                           "there)");
    }
    const std::vector<YAML::Node> docs = YAML::LoadAll(text);
    // an empty document after the first (a trailing `---`) ignores nothing
    if (std::none_of(docs.begin() + (docs.empty() ? 0 : 1), docs.end(),
                     [](const YAML::Node& d) { return !d.IsNull(); }))
        return std::nullopt;
    // the marker line that ends the first document's content
    bool content = false;
    int line = 0;
    for (std::size_t i = 0; i < lines.size() && line == 0; ++i) {
        const std::string& l = lines[i];
        if (is_document_marker(l)) {
            if (content || l.rfind("...", 0) == 0) line = static_cast<int>(i + 1);
            continue;
        }
        const std::size_t b = l.find_first_not_of(" \t\r");
        if (b != std::string::npos && l[b] != '#') content = true;
    }
    std::string key;
    for (std::size_t d = 1; d < docs.size() && key.empty(); ++d)
        if (docs[d].IsMap() && docs[d].size() > 0) key = docs[d].begin()->first.Scalar();
    return ConfigError({file, line > 0 ? line : 1, 1}, key,
                       "a second YAML document (after '---' or '...') would be ignored: the "
                       "file must hold one document");
}

namespace {

bool read_yaml(const std::string& text, const std::string& file,
               std::map<std::string, RawEntry>& raw, std::vector<ConfigError>& errors) {
    YAML::Node root;
    try {
        if (auto e = not_one_yaml_document(text, file)) {
            errors.push_back(*e);
            return false;
        }
        root = YAML::Load(text);
    } catch (const YAML::ParserException& e) {
        errors.push_back({at(file, e.mark), "", yaml_syntax_error(text, e.msg, e.mark.line + 1)});
        return false;
    }
    if (root.IsNull()) {
        errors.push_back({{file, 1, 1}, "", "the config is empty"});
        return false;
    }
    if (!root.IsMap()) {
        errors.push_back({at(file, root.Mark()), "", "the config must be a mapping of sections"});
        return false;
    }
    std::set<std::string> seen_sections;
    auto add_scalar = [&](const std::string& key, const YAML::Node& keynode, const YAML::Node& v) {
        const KeySpec* spec = find_key(key);
        if (!spec) {
            errors.push_back({at(file, keynode.Mark()), key, "unknown key" + key_hint(key)});
            return;
        }
        if (raw.count(spec->key)) {
            // under either of its names (key_aliases)
            errors.push_back(
                {at(file, keynode.Mark()), key,
                 "duplicate key (first set at line " + std::to_string(raw[spec->key].where.line) +
                     (raw[spec->key].written == key ? std::string()
                                                    : " as " + raw[spec->key].written) +
                     ")"});
            return;
        }
        if (v.IsNull()) {
            errors.push_back({at(file, keynode.Mark()), key, "missing value"});
            return;
        }
        if (!v.IsScalar()) {
            errors.push_back(
                {at(file, v.Mark()), key, "expected a single value, not a list or mapping"});
            return;
        }
        if (v.Scalar().find('\0') != std::string::npos) { // a "\0" escape
            errors.push_back({at(file, v.Mark()), key, "the value holds a NUL byte"});
            return;
        }
        raw[spec->key] = {v.Scalar(), at(file, v.Mark()), key};
    };
    for (const auto& entry : root) {
        const YAML::Node& keynode = entry.first;
        const YAML::Node& v = entry.second;
        const std::string name = keynode.Scalar();
        if (v.IsMap()) {
            if (!seen_sections.insert(name).second) {
                errors.push_back({at(file, keynode.Mark()), name, "duplicate section"});
                continue;
            }
            bool any = false;
            for (const auto& k : config_schema())
                any = any || k.key.rfind(name + ".", 0) == 0;
            if (!any) {
                errors.push_back({at(file, keynode.Mark()), name, "unknown section"});
                continue;
            }
            for (const auto& item : v)
                add_scalar(name + "." + item.first.Scalar(), item.first, item.second);
        } else {
            add_scalar(name, keynode, v);
        }
    }
    return true;
}

SourceLocation section_location(const std::map<std::string, RawEntry>& raw, const std::string& key,
                                const std::string& file) {
    // a missing key is reported where its section is (or the file start)
    const auto dot = key.find('.');
    if (dot != std::string::npos) {
        const std::string prefix = key.substr(0, dot + 1);
        for (const auto& [k, e] : raw)
            if (k.rfind(prefix, 0) == 0 && e.where.file == file) return e.where;
    }
    return {file, 1, 1};
}

Config resolve(const std::string& text, const std::string& path,
               const std::vector<std::string>& overrides) {
    std::vector<ConfigError> errors;
    std::map<std::string, RawEntry> raw;
    const bool document_read = read_yaml(text, path, raw, errors);
    for (std::size_t i = 0; i < overrides.size(); ++i) {
        const std::string& o = overrides[i];
        const SourceLocation where{"--set", static_cast<int>(i + 1), 1};
        const auto eq = o.find('=');
        if (eq == std::string::npos || eq == 0) {
            errors.push_back({where, o, "expected --set section.key=value"});
            continue;
        }
        const std::string key = o.substr(0, eq);
        const KeySpec* spec = find_key(key);
        if (!spec) {
            errors.push_back({where, key, "unknown key" + key_hint(key)});
            continue;
        }
        raw[spec->key] = {o.substr(eq + 1), where, key};
    }
    Config cfg;
    for (const auto& k : config_schema()) {
        auto it = raw.find(k.key);
        ConfigValue v;
        std::string source;
        if (it == raw.end()) {
            if (k.required) {
                // a key written without a value was already reported where it stands
                const bool reported = std::any_of(errors.begin(), errors.end(), [&](const auto& e) {
                    const KeySpec* spec = find_key(e.key);
                    return spec && spec->key == k.key;
                });
                if (document_read && !reported)
                    errors.push_back(
                        {section_location(raw, k.key, path), k.key, "required key is missing"});
                continue;
            }
            source = k.default_value;
            v.where = {"default", 0, 0};
        } else {
            source = it->second.text;
            v.where = it->second.where;
            v.is_default = false;
        }
        std::string why;
        if (!check_value(k, source, v.text, why)) {
            errors.push_back({v.where, k.key, why});
            continue;
        }
        cfg.values[k.key] = v;
    }
    if (cfg.values.count("name") && cfg.values["name"].text.empty() && cfg.values.count("case"))
        cfg.values["name"].text = cfg.values["case"].text;
    // Keys without a usable value fall back to their default (or the first choice) so
    // later cross-key checks can run; is_valid() tells them apart.
    for (const auto& k : config_schema()) {
        if (cfg.values.count(k.key)) continue;
        ConfigValue v;
        v.where = {"invalid", 0, 0};
        std::string why;
        const std::string fallback = !k.default_value.empty()
                                         ? k.default_value
                                         : (k.type == ValueType::Choice ? k.choices.front() : "1");
        check_value(k, fallback, v.text, why);
        cfg.values[k.key] = v;
    }
    // a campaign manifest where a case config goes: one error that says so, rather than
    // every key a case config lacks
    const auto manifest_key = std::find_if(errors.begin(), errors.end(), [&](const auto& e) {
        return e.key == "campaign" && e.where.file == path;
    });
    if (manifest_key != errors.end() && !raw.count("case"))
        errors = {{manifest_key->where, "campaign",
                   "this is a campaign manifest, not a case config: give it to `mixsph jobs "
                   "run` (or `jobs status`, `jobs slurm`)"}};
    cfg.errors = std::move(errors);
    return cfg;
}

} // namespace

double Config::real(const std::string& key) const {
    double v = 0;
    parse_real(values.at(key).text, v);
    return v;
}

long Config::integer(const std::string& key) const {
    long v = 0;
    parse_integer(values.at(key).text, v);
    return v;
}

const std::string& Config::text(const std::string& key) const {
    return values.at(key).text;
}
bool Config::is_valid(const std::string& key) const {
    return values.at(key).where.file != "invalid";
}
const SourceLocation& Config::where(const std::string& key) const {
    return values.at(key).where;
}

namespace {
/// The schema's default of a key in its canonical text (empty when it has none).
std::string canonical_default(const KeySpec& k) {
    if (k.required) return "";
    std::string text, why;
    return check_value(k, k.default_value, text, why) ? text : k.default_value;
}
} // namespace

std::string Config::emit_yaml(bool only_non_default) const {
    std::ostringstream o;
    std::string section;
    for (const auto& k : config_schema()) {
        auto it = values.find(k.key);
        if (it == values.end()) continue;
        if (only_non_default &&
            (k.changeable_on_restart || (!k.required && it->second.text == canonical_default(k))))
            continue;
        const auto dot = k.key.find('.');
        std::string value = it->second.text;
        if (k.type == ValueType::String) value = YAML::Dump(YAML::Node(value));
        if (dot == std::string::npos) {
            o << k.key << ": " << value << "\n";
            continue;
        }
        const std::string s = k.key.substr(0, dot);
        if (s != section) {
            o << s << ":\n";
            section = s;
        }
        o << "  " << k.key.substr(dot + 1) << ": " << value << "\n";
    }
    return o.str();
}

std::string Config::canonical_yaml() const {
    return "# mixsph resolved config: every key, defaults filled in.\n" + emit_yaml(false);
}

std::string Config::identity_yaml() const {
    return emit_yaml(true);
}

void sort_errors(std::vector<ConfigError>& errors) {
    std::stable_sort(errors.begin(), errors.end(), [](const ConfigError& a, const ConfigError& b) {
        // the file first, then command-line overrides, then anything only defaults explain
        auto rank = [](const ConfigError& e) {
            return e.where.file == "--set" ? 1 : (e.where.line == 0 ? 2 : 0);
        };
        if (rank(a) != rank(b)) return rank(a) < rank(b);
        if (a.where.line != b.where.line) return a.where.line < b.where.line;
        return a.where.col < b.where.col;
    });
}

Config read_config_text(const std::string& yaml_text, const std::string& path,
                        const std::vector<std::string>& overrides) {
    return resolve(yaml_text, path, overrides);
}

Config read_config(const std::string& path, const std::vector<std::string>& overrides) {
    std::string why;
    const auto text = read_file_bytes(path, &why, kTextInputLimit);
    if (!text) {
        Config c = resolve("{}", path, {});
        c.errors = {ConfigError({path, 0, 0}, "", "cannot read the config file (" + why + ")")};
        return c;
    }
    return resolve(*text, path, overrides);
}

namespace {
Config or_throw(Config c) {
    if (!c.errors.empty()) {
        sort_errors(c.errors);
        throw ConfigErrors(std::move(c.errors));
    }
    return c;
}
} // namespace

Config parse_config(const std::string& yaml_text, const std::string& path,
                    const std::vector<std::string>& overrides) {
    return or_throw(read_config_text(yaml_text, path, overrides));
}

Config load_config(const std::string& path, const std::vector<std::string>& overrides) {
    return or_throw(read_config(path, overrides));
}

} // namespace mixsph::io
