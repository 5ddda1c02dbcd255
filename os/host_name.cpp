#include "os/host_name.hpp"

#include <unistd.h>

namespace mixsph::os {

std::string host_name() {
    char b[256] = {};
    ::gethostname(b, sizeof b - 1);
    return b;
}

} // namespace mixsph::os
