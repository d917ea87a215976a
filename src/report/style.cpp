#include "sphereguard/report/style.h"

#include <array>

namespace sg::report::style {

Color sphereColor(int index) {
  static constexpr std::array<Color, 9> kColors{{{31, 119, 180},
                                                 {255, 127, 14},
                                                 {44, 160, 44},
                                                 {148, 103, 189},
                                                 {140, 86, 75},
                                                 {227, 119, 194},
                                                 {127, 127, 127},
                                                 {188, 189, 34},
                                                 {23, 190, 207}}};
  return kColors[static_cast<size_t>(index < 0 ? -index : index) % kColors.size()];
}

Color controllerColor(const std::string& controller) {
  if (controller == "guarded") return kGood;
  if (controller == "paper") return kOurs;
  if (controller == "apf") return kOther;
  if (controller == "none") return Color{127, 127, 127};
  return kCylinder;
}

}  // namespace sg::report::style
