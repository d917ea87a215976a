#pragma once
// Text for XML attributes and content (the spherized URDF, the SRDF).
#include <string>

namespace sg::config {

// & < > " escaped.
std::string xmlEscape(const std::string& text);

}  // namespace sg::config
