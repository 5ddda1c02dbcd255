#include "extract/csv_format.hpp"

#include <cmath>
#include <cstdio>

namespace mixsph::extract {

std::string csv_number(double v, const char* missing) {
    if (std::isnan(v)) return missing;
    char b[40];
    std::snprintf(b, sizeof b, "%.6g", v);
    return b;
}

std::string csv_field(const std::string& s) {
    if (s.find_first_of(",\"\n") == std::string::npos) return s;
    std::string q = "\"";
    for (const char c : s)
        q += c == '"' ? std::string("\"\"") : std::string(1, c);
    return q + "\"";
}

} // namespace mixsph::extract
