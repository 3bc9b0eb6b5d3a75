#pragma once
// Parsing helpers shared by the text formats (ENVI headers, CSV and ASCII spectral libraries).
#include <optional>
#include <string>

namespace spectramap {

std::string trimmed(const std::string& text);
std::string lowerCase(std::string text);
std::string collapseSpaces(const std::string& text);  // trims and replaces runs of white space by one space
// Parses a whole field as a double (surrounding blanks allowed); nullopt when it is not a number.
std::optional<double> parseNumber(const std::string& text);

}  // namespace spectramap
