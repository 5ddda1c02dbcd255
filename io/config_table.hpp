#pragma once
// The config's table: one row per key, one block of rows per section. A row names the
// member the key sets, how its value is checked (range or choices), its units and doc
// text; its default is the member's value in a default-constructed SimulationParams or
// RunSettings (core/params.hpp, io/case_config.hpp), so each default is written once.
// The schema (config_schema()), the YAML -> SimulationParams conversion
// (to_case_config) and docs/config.md (config_reference_markdown) all come from here.
#include "io/case_config.hpp"
#include "io/config_schema.hpp"

#include <functional>
#include <string>
#include <vector>

namespace mixsph::io {

struct ConfigRow {
    /// Key, type, check, units, doc; default_value is the member's default as config text.
    KeySpec spec;
    /// Sets the member from the key's validated value in `config`.
    std::function<void(const Config& config, CaseConfig& out)> read;
    /// The member's value as config text (the canonical text check_value gives).
    std::function<std::string(const CaseConfig& in)> text;
};

/// Every key, in the order of the resolved config.
const std::vector<ConfigRow>& config_table();

/// The geometry builder a `case` names (consolidation is a soil_layer); DamBreak for a
/// name that is not a case.
CaseKind case_kind(const std::string& name);

} // namespace mixsph::io
