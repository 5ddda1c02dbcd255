#include "app/option_scope.hpp"

#include "io/text_list.hpp"

#include <algorithm>

namespace mixsph::app {

CLI::Option* OptionScope::only_for(CLI::Option* option, std::vector<std::string> choices) {
    scoped_.emplace_back(option, std::move(choices));
    return option;
}

std::string OptionScope::misuse(const std::string& choice) const {
    for (const auto& [option, choices] : scoped_) {
        if (option->count() == 0) continue;
        if (std::find(choices.begin(), choices.end(), choice) != choices.end()) continue;
        return option->get_name() + " does not apply to " + choice + " (only to " +
               io::joined(choices, ", ", " and ") + ")";
    }
    return {};
}

} // namespace mixsph::app
