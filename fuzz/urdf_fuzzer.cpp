// libFuzzer target: the URDF reader (robot::parseUrdf: the structural pass, then urdfdom)
// on arbitrary text. Rejections are sg::Error; anything else is a finding.
#include <cstddef>
#include <cstdint>
#include <string>

#include "sphereguard/common/error.h"
#include "sphereguard/robot/urdf_reader.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string xml(reinterpret_cast<const char*>(data), size);
  try {
    const sg::robot::UrdfDescription description = sg::robot::parseUrdf(xml, "fuzz.urdf");
    // What the reader promises: one root, links in tree order, a joint per non-root link.
    if (description.links.empty() || description.joints.size() + 1 != description.links.size()) __builtin_trap();
  } catch (const sg::Error&) {
  }
  return 0;
}
