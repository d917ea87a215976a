#pragma once
// The report's one palette and type scale. Every picture takes its colours and font sizes
// from here, so a colour means the same thing on every image: the left arm is always blue,
// the guarded controller always green, a problem always red.
#include <string>

#include "sphereguard/report/canvas.h"

namespace sg::report::style {

// Surfaces and ink.
inline constexpr Color kBackground{255, 255, 255};
inline constexpr Color kPanel{247, 248, 250};        // view / plot area background
inline constexpr Color kPanelBorder{205, 210, 218};
inline constexpr Color kGrid{226, 230, 236};
inline constexpr Color kAxis{90, 96, 106};
inline constexpr Color kInk{33, 37, 41};             // titles, labels
inline constexpr Color kMutedInk{100, 106, 116};     // tick labels, notes
inline constexpr Color kMesh{176, 186, 198};         // shaded link geometry (before lighting)
inline constexpr Color kMeshOutline{70, 78, 90};

// Meaning.
inline constexpr Color kOurs{31, 119, 180};          // our fit / left arm (blue)
inline constexpr Color kOther{255, 127, 14};         // compared set / right arm (orange)
inline constexpr Color kCylinder{148, 103, 189};     // the paper's cylinder model (purple)
inline constexpr Color kGood{44, 160, 44};           // within threshold (green)
inline constexpr Color kProblem{214, 39, 40};        // uncovered point, worst protrusion, contact (red)
inline constexpr Color kHighlight{230, 0, 126};      // active sphere pair (magenta)
inline constexpr Color kThreshold{120, 120, 120};
inline constexpr Color kLeftArm = kOurs;
inline constexpr Color kRightArm = kOther;

// Qualitative colours for the spheres of one link (Tableau 10 without red, which means a problem).
Color sphereColor(int index);
// Line colour of a controller in simulation plots ("guarded", "paper", "apf", "none").
Color controllerColor(const std::string& controller);

// Type scale (Hershey fonts at ~1200 px wide images).
inline constexpr TextStyle kTitle{0.8, kInk, Font::Bold, 1};
inline constexpr TextStyle kSubtitle{0.6, kInk, Font::Bold, 1};
inline constexpr TextStyle kLabel{0.52, kInk, Font::Regular, 1};
inline constexpr TextStyle kTick{0.45, kMutedInk, Font::Regular, 1};
inline constexpr TextStyle kNote{0.47, kMutedInk, Font::Regular, 1};

}  // namespace sg::report::style
