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

# Left unfitted: the torso/pedestal body (`base`) and the head. With body pairs on, a torso
# sphere inside an arm sphere's influence at home makes the controller repel before anything
# moves (see below); `sphereguard fit` without this config covers them.
exclude_links: [base, head]

# No body spheres. The torso's collision mesh is one rigid body with the pedestal (fixed
# joints), and a small sphere budget wraps both in a sphere of about 1 m radius that every
# arm sphere sits inside at home: with body pairs on, the controller then repels from the
# start and no arm moves (validate: 0% success, measured). The head's collision geometry is
# a 1 mm placeholder sphere. The controller's job here is arm against arm; add
# `body_links: [torso]` with `fit: {link_spheres: {torso: 12}}` to guard the torso too.

repulsion_threshold: 0.05     # rho [m]: repulsion starts at 5 cm surface distance
# margin: 0.025               # default rho/2

# 20 spheres per arm, not the paper's 10: Baxter's collision cylinders are long and fat, and
# 10 spheres (one or two per link) stick out up to 81 mm past them (excess ratio 1.83), so
# the controller brakes for arms that are 10 cm apart. 20 per arm: excess 0.51, at most
# 38 mm; validate (50 random scenarios, seed 7, guarded): 44% of the runs succeed, against
# 35% with 10 per arm on an easier batch (targets clear of the larger spheres). 30 per arm
# gave no more (44%).
fit:
  method: optimized           # optimized | cylinder
  spheres_per_arm: 20
  seed: 1

# guard_clearance: the guard keeps every close sphere pair at least 1 cm apart; the spheres
# enclose the meshes, so the arms keep at least 1 cm (tune's default required clearance).
controller: {rate_hz: 50, v_max: 0.25, alpha: 6, damping: 0.05, mode: guarded, beta_guard: 0.3,
             guard_clearance: 0.01}

# tune's search bounds. Wider than the defaults below: on Baxter the search drives rho and
# several margin scales to the default lower bounds (20 mm, 0.5), where the guard clearance
# (1 cm) still keeps the arms apart.
tuning: {rho: [0.01, 0.10], margin_scale: [0.25, 2.0]}
