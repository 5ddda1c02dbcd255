#include "app/option_checks.hpp"

#include <cmath>
#include <string>

namespace mixsph::app {

void refuse_empty_values(CLI::App& app) {
    const CLI::Validator non_empty(
        [](std::string& value) {
            return value.empty() ? std::string("an empty value is not allowed") : std::string();
        },
        "", "non-empty");
    for (CLI::Option* opt : app.get_options())
        if (opt->get_type_size_max() > 0) opt->check(non_empty);
    for (CLI::App* sub : app.get_subcommands([](CLI::App*) { return true; }))
        refuse_empty_values(*sub);
}

CLI::Validator seconds(bool zero_allowed) {
    return CLI::Validator(
        [zero_allowed](std::string& value) {
            double v = 0;
            if (!CLI::detail::lexical_cast(value, v) || !std::isfinite(v))
                return "'" + value + "' is not a number of seconds";
            if (v < 0 || (v == 0 && !zero_allowed))
                return "'" + value + "': must be " + (zero_allowed ? ">= 0" : "> 0") + " seconds";
            return std::string();
        },
        zero_allowed ? "SECONDS >= 0" : "SECONDS > 0", "seconds");
}

} // namespace mixsph::app
