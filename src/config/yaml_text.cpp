#include "sphereguard/config/yaml_text.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <cstdio>

#include "sphereguard/config/number_text.h"

namespace sg::config {
namespace {

bool isPlainSafe(const std::string& text) {
  if (text.empty()) return false;
  const auto safe_char = [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '.' || c == '/' || c == '-';
  };
  if (!std::all_of(text.begin(), text.end(), safe_char)) return false;
  if (text.front() == '-') return false;  // "- x" / "-1" ambiguity: quote
  // Words YAML 1.1 or 1.2 would read as null, a bool or a number.
  std::string lower(text);
  std::transform(lower.begin(), lower.end(), lower.begin(), [](unsigned char c) { return std::tolower(c); });
  static constexpr std::array<const char*, 11> kReserved = {"null", "true", "false", "yes", "no", "on",
                                                            "off",  "y",    "n",     "~",   "nan"};
  for (const char* word : kReserved)
    if (lower == word) return false;
  if (parseDouble(text) || parseInteger(text)) return false;
  if (std::isdigit(static_cast<unsigned char>(text.front()))) return false;  // 1_000, 0x1f, dates
  return true;
}

}  // namespace

std::string yamlString(const std::string& text) {
  if (isPlainSafe(text)) return text;
  std::string quoted = "\"";
  for (char c : text) {
    const auto byte = static_cast<unsigned char>(c);
    if (c == '"' || c == '\\') {
      quoted += '\\';
      quoted += c;
    } else if (c == '\n') {
      quoted += "\\n";
    } else if (c == '\t') {
      quoted += "\\t";
    } else if (byte < 0x20 || byte == 0x7f) {
      char escape[8];
      std::snprintf(escape, sizeof(escape), "\\x%02x", byte);
      quoted += escape;
    } else {
      quoted += c;
    }
  }
  return quoted + "\"";
}

std::string yamlVector(const Eigen::Vector3d& v) {
  return "[" + formatDouble(v.x()) + ", " + formatDouble(v.y()) + ", " + formatDouble(v.z()) + "]";
}

std::string yamlFloat(double value) {
  std::string text = formatDouble(value);
  if (text.find_first_of(".eEn") == std::string::npos) text += ".0";
  return text;
}

std::string yamlList(const std::vector<std::string>& items) {
  std::string out = "[";
  for (size_t i = 0; i < items.size(); ++i) out += (i ? ", " : "") + yamlString(items[i]);
  return out + "]";
}

std::string yamlFloatList(const std::vector<double>& values) {
  std::string out = "[";
  for (size_t i = 0; i < values.size(); ++i) out += (i ? ", " : "") + yamlFloat(values[i]);
  return out + "]";
}

}  // namespace sg::config
