#pragma once
// How numbers are written on the images and in the HTML tables (one way everywhere).
#include <string>

namespace sg::report {

std::string formatMillimeters(double meters);  // "3.1 mm", "0.05 mm", "n/a" when not finite
std::string formatPercent(double fraction);    // "99.8 %"
std::string formatFixed(double value, int decimals);
std::string formatSeconds(double seconds);     // "1.24 s"

}  // namespace sg::report
