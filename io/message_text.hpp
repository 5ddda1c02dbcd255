#pragma once
// What a message may quote of a file it reads. A config or manifest path can name any
// file (a symlinked config.yaml, `mixsph check` on a file that is not YAML), and errors
// go to the terminal and into log.txt: a message quotes a key only when it looks like
// one, and at most a short, printable fragment of a value.
#include <cctype>
#include <string>

namespace mixsph::io {

/// A key as a message shows it: as written when it could be a key name (letters,
/// digits, `_ . - [ ]`, at most 64 characters); otherwise its leading letters, digits
/// and `_` (at most 16) and "...", never the rest of the line.
inline std::string key_as_shown(const std::string& key) {
    const auto name_char = [](char c) {
        return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '.' || c == '-' ||
               c == '[' || c == ']';
    };
    bool plain = !key.empty() && key.size() <= 64;
    for (const char c : key)
        plain = plain && name_char(c);
    if (plain) return key;
    std::string lead;
    for (const char c : key) {
        if (lead.size() == 16 || !(std::isalnum(static_cast<unsigned char>(c)) || c == '_')) break;
        lead += c;
    }
    return lead + "...";
}

/// A value as a message quotes it: at most 40 characters, anything but printable ASCII
/// as '?', "..." when cut.
inline std::string value_as_shown(const std::string& value) {
    std::string shown;
    for (const char c : value) {
        if (shown.size() == 40) return shown + "...";
        shown += c >= ' ' && c < 0x7F ? c : '?';
    }
    return shown;
}

} // namespace mixsph::io
