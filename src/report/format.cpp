#include "sphereguard/report/format.h"

#include <cmath>
#include <cstdio>

namespace sg::report {

std::string formatFixed(double value, int decimals) {
  if (!std::isfinite(value)) return value > 0 ? "inf" : "n/a";
  char buffer[48];
  std::snprintf(buffer, sizeof buffer, "%.*f", decimals, value);
  return buffer;
}

std::string formatMillimeters(double meters) {
  if (!std::isfinite(meters)) return meters > 0 ? "inf" : "n/a";
  const double mm = meters * 1000.0;
  // Millimetres with one decimal are what matters at link scale; small values keep two
  // significant digits so that 0.04 mm does not read as 0.0 mm.
  if (std::abs(mm) >= 1.0 || mm == 0.0) return formatFixed(mm, 1) + " mm";
  char buffer[48];
  std::snprintf(buffer, sizeof buffer, "%.2g mm", mm);
  return buffer;
}

std::string formatPercent(double fraction) {
  if (!std::isfinite(fraction)) return "n/a";
  // A coverage of 99.97 % must not print as 100.0 %: below one, truncate instead of round.
  if (fraction < 1.0 && fraction >= 0.9995) return formatFixed(std::floor(fraction * 1e4) / 100.0, 2) + " %";
  return formatFixed(fraction * 100.0, 1) + " %";
}

std::string formatSeconds(double seconds) { return formatFixed(seconds, 2) + " s"; }

}  // namespace sg::report
