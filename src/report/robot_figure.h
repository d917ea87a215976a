#pragma once
// The whole robot in one picture: every body's mesh at one configuration with all spheres
// over it, in the three orthographic views at one scale.
#include <map>
#include <string>

#include "sphereguard/fit/sphere_set.h"
#include "sphereguard/report/canvas.h"
#include "sphereguard/report/robot_scene.h"

namespace sg::report {

Image renderRobotFigure(const RobotBodies& bodies, const std::map<std::string, Eigen::Isometry3d>& poses,
                        const fit::SphereSet* spheres, const std::string& title, const std::string& subtitle,
                        int view_px = 560);

}  // namespace sg::report
