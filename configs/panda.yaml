# sphereguard robot config: Franka Emika Panda (one 7-DOF arm with its hand).
# Format: see src/robot/robot_config.h. Every key but `arms` is optional; unknown keys are
# errors. The URDF is given on the command line (--urdf), e.g.
#   $SPHEREGUARD_ROBOTS/panda/franka_panda.urdf
robot: panda

# Collision: closed OBJ hulls; visual: DAE meshes (they agree to a few millimetres).
geometry: collision

# One arm: link0 (the base, fixed to base_link) to the hand; the tool frame ee_link sits
# 10 cm in front of the hand. The fingers are prismatic joints of the hand, not arm joints.
arms:
  arm: {base: panda_link0, tip: panda_hand, tool: ee_link}

repulsion_threshold: 0.05     # rho [m]

fit:
  method: optimized
  spheres_per_arm: 10
  seed: 1

controller: {rate_hz: 50, v_max: 0.25, alpha: 6, damping: 0.05, mode: guarded, beta_guard: 0.3}
