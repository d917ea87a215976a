# sphereguard robot config: Rethink Baxter (two 7-DOF arms).
# Format: see src/robot/robot_config.h. Every key but `arms` is optional; unknown keys are
# errors. The URDF is given on the command line (--urdf), e.g.
#   $SPHEREGUARD_ROBOTS/baxter/baxter_description/urdf/baxter.urdf
# Its meshes use package://baxter_description/..., found by walking up from the URDF.
robot: baxter

# Baxter's collision geometry is cylinders (part of each arm sits on the fixed helper links
# *_upper_elbow_visual / *_upper_forearm_visual, merged into the moving link). Use
# --geometry visual to fit the DAE shells instead.
geometry: collision

# Both arms start at the torso; the tip is the hand (fixed to the wrist), the tool frame the
# gripper's endpoint.
arms:
  left:  {base: torso, tip: left_hand, tool: left_gripper}
  right: {base: torso, tip: right_hand, tool: right_gripper}

# Static links covered by body spheres: the torso (collision mesh) and the head (its
# collision geometry is a 1 mm sphere; the visual H0.DAE is the real shape).
body_links: [torso, head]

repulsion_threshold: 0.05     # rho [m]: repulsion starts at 5 cm surface distance
# margin: 0.025               # default rho/2

fit:
  method: optimized           # optimized | cylinder
  spheres_per_arm: 10         # the paper's budget
  seed: 1

controller: {rate_hz: 50, v_max: 0.25, alpha: 6, damping: 0.05, mode: guarded, beta_guard: 0.3}
