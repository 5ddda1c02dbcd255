#pragma once
// How every extraction writes a number or a text cell into CSV, so that all of them read alike.
#include <string>
#include <vector>

namespace mixsph::extract {

/// Six significant digits: the frames are double, but six digits is what a profile or a
/// pressure needs and keeps the files diffable. NaN (no value) becomes `missing`.
std::string csv_number(double v, const char* missing = "nan");

/// "a,b,c" as finite numbers; throws ExtractError ("OPTION 'TEXT': 'ITEM' is not a
/// number") for an item that is not one, so every option of numbers reads alike.
std::vector<double> parse_numbers(const std::string& text, const std::string& option);

/// A text cell, quoted (RFC 4180) only when it holds a comma, a quote or a newline.
std::string csv_field(const std::string& s);

} // namespace mixsph::extract
