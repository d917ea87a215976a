# sphereguard robot config: two UR10e arms (6-DOF each) on one fixture, 1 m apart.
# Format: see src/robot/robot_config.h. Every key but `arms` is optional; unknown keys are
# errors. The URDF is given on the command line (--urdf), e.g.
#   $SPHEREGUARD_ROBOTS/dual_ur10e/dual_ur10e.urdf
robot: dual_ur10e

# Collision: closed STL meshes; visual: DAE meshes.
geometry: collision

# The fixture is turned 90 degrees about z, so the arm whose base sits at +0.5 m along the
# fixture's x is on the robot's left (+y in the root frame). Tool frames: ROS-Industrial tool0/tool1.
arms:
  left:  {base: base_link, tip: wrist_3_link, tool: tool0}
  right: {base: base_link_1, tip: wrist_3_link_1, tool: tool1}

# The fixture the two arms stand on is left unfitted (this config predates the rule that
# every link with geometry is fitted; `sphereguard fit` without a config covers it).
exclude_links: [world_base_link]

repulsion_threshold: 0.05     # rho [m]

fit:
  method: optimized
  spheres_per_arm: 10
  seed: 1

# guard_clearance: the guard keeps every close sphere pair at least 1 cm apart; the spheres
# enclose the meshes, so the arms keep at least 1 cm (tune's default required clearance).
controller: {rate_hz: 50, v_max: 0.25, alpha: 6, damping: 0.05, mode: guarded, beta_guard: 0.3,
             guard_clearance: 0.01}
