#pragma once
// Every config key mixsph accepts, with type, default, range, units and meaning, as
// validation, the resolved config, `mixsph check` and docs/config.md read them. Built
// from the config table (io/config_table.hpp), where each key is written once.
#include <string>
#include <vector>

namespace mixsph::io {

enum class ValueType { Real, Integer, String, Choice };

struct KeySpec {
    std::string key; ///< "section.name" (or "name" at the top level)
    ValueType type;
    std::string default_value; ///< used when absent; empty with required = true
    bool required = false;
    double min = -1e308, max = 1e308;
    bool min_open = false, max_open = false; ///< exclusive bounds
    std::vector<std::string> choices;        ///< for ValueType::Choice
    std::string units;
    std::string doc;
    bool changeable_on_restart = false;
    /// For a key added after runs were made without it: the value that reproduces what
    /// mixsph did before. A run directory whose config.yaml lacks the key was run with
    /// this, so a resume compares against it, not against the new default.
    std::string legacy_value;
    /// A word a Real key accepts instead of a number ("auto" for numerics.dt); the case
    /// config resolves it to a number, which is what config.yaml then holds.
    std::string keyword;
};

const std::vector<KeySpec>& config_schema();

/// Another name accepted for a key: a config or --set may use either, never both.
struct KeyAlias {
    std::string alias;
    std::string key;
};
const std::vector<KeyAlias>& key_aliases();

/// The key named `key` or by its alias; nullptr for an unknown name.
const KeySpec* find_key(const std::string& key);
/// For an unknown key, " (did you mean <key>?)" naming the likeliest key meant, or "".
std::string key_hint(const std::string& key);

/// Markdown reference of every key (docs/config.md is this output).
std::string config_reference_markdown();

} // namespace mixsph::io
