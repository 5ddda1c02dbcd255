#pragma once
// `mixsph --version`: what a bug report needs to rebuild this binary.
#include <string>

namespace mixsph::app {

/// The version, git revision, build type, compiler and library versions, one per line.
std::string version_text();

} // namespace mixsph::app
