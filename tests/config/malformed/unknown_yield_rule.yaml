# One malformed case: see test_control_yaml_malformed.cpp for the expected error.
format: sphereguard-control-points
version: 1
robot: tiny
urdf: tiny.urdf
source_hash: ""
source_files: []
geometry: collision
arms:
  left:
    base_link: base
    tip_link: link3
    tool_frame: ""
    mount: {xyz: [0.0, 0.25, 0.0], rpy: [0.0, 0.0, 0.0]}
    tip_offset: {xyz: [0.0, 0.0, 0.1], rpy: [0.0, 0.0, 0.0]}
    dof: 3
    joints:
      - name: j1
        type: revolute
        link: link1
        origin: {xyz: [0.0, 0.0, 0.1], rpy: [0.0, 0.0, 0.0]}
        axis: [0.0, 0.0, 1.0]
      - name: j2
        type: revolute
        link: link2
        origin: {xyz: [0.0, 0.0, 0.2], rpy: [1.5707963267948966, 0.0, 0.0]}
        axis: [0.0, 0.0, 1.0]
      - name: j3
        type: continuous
        link: link3
        origin: {xyz: [0.3, 0.0, 0.0], rpy: [0.0, 0.0, 0.0]}
        axis: [0.0, 0.0, 1.0]
    lower: [-2.5, -1.5, -.inf]
    upper: [2.5, 1.5, .inf]
    max_velocity: [1.0, 1.0, 2.0]
    attached_links:
      - {link: hand, frame: 3, offset: {xyz: [0.0, 0.0, 0.05], rpy: [0.0, 0.0, 0.0]}}
    spheres:
      - {link: link1, frame: 1, center: [0.0, 0.0, 0.05], radius: 0.06, margin: 0.025}
      - {link: link2, frame: 2, center: [0.15, 0.0, 0.0], radius: 0.05, margin: 0.025}
      - {link: link3, frame: 3, center: [0.1, 0.0, 0.0], radius: 0.04, margin: 0.025}
      - {link: hand, frame: 3, center: [0.0, 0.0, 0.1], radius: 0.03, margin: 0.0}
body:
  links:
    - {link: torso, pose: {xyz: [0.0, 0.0, 0.5], rpy: [0.0, 0.0, 0.0]}}
  spheres:
    - {link: torso, center: [0.0, 0.0, 0.5], radius: 0.2, margin: 0.025}
ignored_pairs:
  - {link_a: link1, link_b: link2, reason: adjacent}
  - {link_a: torso, link_b: link1, reason: never}
controller:
  rate_hz: 50.0
  mode: guarded
  yield_rule: politest
metrics:
  - {link: link1, n: 1, surface_coverage: 1.0, gap_max: 0.0, gap_p95: 0.0, volume_ratio: 1.8, excess_ratio: 0.8, protrusion_max: 0.01, fit_seconds: 0.5, certified_gap_bound: 0.0, certification_growth: 0.0}
