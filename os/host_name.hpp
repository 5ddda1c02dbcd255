#pragma once
// This machine's name, as status.json, the run-directory lock and the campaign locks
// record it (a lock's holder is alive only if it runs on the same host).
#include <string>

namespace mixsph::os {

std::string host_name();

} // namespace mixsph::os
