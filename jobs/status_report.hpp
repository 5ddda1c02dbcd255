#pragma once
// `mixsph jobs status`: one row per case, for a person (a table) or a script (JSON).
#include "jobs/manifest.hpp"

#include <string>

namespace mixsph::jobs {

std::string status_table(const Manifest& m);
std::string status_json(const Manifest& m);

} // namespace mixsph::jobs
