#pragma once
// A validated config: every schema key with its value and where it came from.
// Loading collects all errors at once (FILE:LINE:COL: key: what is wrong) and never
// touches the file system beyond reading the config.
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace mixsph::io {

struct SourceLocation {
    std::string file; ///< config path, or "--set" for command-line overrides
    int line = 0;     ///< 1-based; 0 = unknown
    int col = 0;
    SourceLocation() = default;
    SourceLocation(std::string f, int l, int c) : file(std::move(f)), line(l), col(c) {}
};

struct ConfigError {
    SourceLocation where;
    std::string key;
    std::string message;
    ConfigError(SourceLocation w, std::string k, std::string m)
        : where(std::move(w)), key(std::move(k)), message(std::move(m)) {}
    std::string format() const; ///< "FILE:LINE:COL: key: message"
};

/// Thrown with every error found, so callers can report all of them and exit 2.
struct ConfigErrors : std::exception {
    std::vector<ConfigError> errors;
    explicit ConfigErrors(std::vector<ConfigError> e) : errors(std::move(e)) {}
    const char* what() const noexcept override { return "invalid configuration"; }
    std::string format() const;
};

struct ConfigValue {
    std::string text;     ///< canonical text of the value
    SourceLocation where; ///< where it was set (file, --set, or default)
    bool is_default = true;
};

class Config {
  public:
    std::map<std::string, ConfigValue> values; ///< every schema key, defaults filled
    /// Problems found while reading (empty for a config returned by load_config).
    /// Keys with an invalid value hold their default so cross-key checks can still run.
    std::vector<ConfigError> errors;
    bool is_valid(const std::string& key) const;

    double real(const std::string& key) const;
    long integer(const std::string& key) const;
    const std::string& text(const std::string& key) const;
    const SourceLocation& where(const std::string& key) const;

    /// Resolved config as YAML, sections in schema order: what DIR/config.yaml holds.
    std::string canonical_yaml() const;
    /// The keys whose value differs from the schema's default, canonically, less the keys
    /// a resume may change (time.end, output and checkpoint cadence): what makes a case
    /// the case it is. A campaign's case id hashes this, so a mixsph that adds a key
    /// with a default leaves every existing id as it was, and a campaign whose end time
    /// is moved on keeps its cases, which resume.
    std::string identity_yaml() const;

  private:
    std::string emit_yaml(bool only_non_default) const;
};

/// Reads and validates CONFIG with `--set key=value` overrides applied on top.
/// Throws ConfigErrors listing every problem.
Config load_config(const std::string& path, const std::vector<std::string>& overrides);

/// Same, from YAML text (tests; `path` is only used in messages).
Config parse_config(const std::string& yaml_text, const std::string& path,
                    const std::vector<std::string>& overrides);

/// Like load_config but never throws for bad input: errors are in Config::errors.
Config read_config(const std::string& path, const std::vector<std::string>& overrides);
Config read_config_text(const std::string& yaml_text, const std::string& path,
                        const std::vector<std::string>& overrides);

/// How a config holds a real number: the shortest text that reads back to it, and a YAML
/// float ("1.0", not "1").
std::string canonical_real(double v);

/// The message for a YAML parser error in `text`: the parser's own words, and, when a
/// line up to the error is indented with a tab (which YAML forbids, and which the
/// parser reports as something else), that line.
std::string yaml_syntax_error(const std::string& text, const std::string& parser_message,
                              int error_line);

/// YAML::Load reads a file's first document and ignores the rest: a second document
/// (after a `---` or `...` line) would be dropped without a word. The error for it, at the
/// line that starts it and naming its first key, or nullopt when `text` holds one
/// document. A NUL byte, which cuts a path or a name short where the system reads it,
/// is refused the same way (text files hold none). Throws YAML::ParserException as Load.
std::optional<ConfigError> not_one_yaml_document(const std::string& text, const std::string& file);

/// Errors sorted by file, line, column (command-line overrides last).
void sort_errors(std::vector<ConfigError>& errors);

} // namespace mixsph::io
