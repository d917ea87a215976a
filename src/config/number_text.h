#pragma once
// Doubles as text, exactly: the shortest decimal that reads back to the same double, in a
// form both YAML 1.1 (PyYAML, cuRobo) and YAML 1.2 read as a float ("1.0", "2.5e-05").
// This is what makes write → read → write of the control-point YAML give the same bytes.
#include <optional>
#include <string>
#include <string_view>

namespace sg::config {

// Shortest round-trip text; -0 is written as 0.0, infinities as .inf / -.inf, NaN as .nan.
std::string formatDouble(double value);

// Reads a decimal or YAML special float (.inf, -.inf, .nan in any YAML spelling). The whole
// text must be the number; nullopt otherwise.
std::optional<double> parseDouble(std::string_view text);

// Reads a decimal integer (optional sign); nullopt unless the whole text is one that fits.
std::optional<long long> parseInteger(std::string_view text);

}  // namespace sg::config
