#include "extract/csv_format.hpp"
#include "extract/run_reader.hpp"

#include <cmath>
#include <cstdio>
#include <sstream>

namespace mixsph::extract {

std::string csv_number(double v, const char* missing) {
    if (std::isnan(v)) return missing;
    char b[40];
    std::snprintf(b, sizeof b, "%.6g", v);
    return b;
}

std::vector<double> parse_numbers(const std::string& text, const std::string& option) {
    std::vector<double> v;
    std::stringstream in(text);
    std::string item;
    while (std::getline(in, item, ',')) {
        std::size_t used = 0;
        double d = 0;
        try {
            d = std::stod(item, &used);
        } catch (const std::exception&) {
            used = 0;
        }
        if (used == 0 || used != item.size() || !std::isfinite(d))
            throw ExtractError(option + " '" + text + "': '" + item + "' is not a number");
        v.push_back(d);
    }
    return v;
}

std::string csv_field(const std::string& s) {
    if (s.find_first_of(",\"\n") == std::string::npos) return s;
    std::string q = "\"";
    for (const char c : s)
        q += c == '"' ? std::string("\"\"") : std::string(1, c);
    return q + "\"";
}

} // namespace mixsph::extract
