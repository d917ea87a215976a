# A small valid control-point YAML: the base every file of malformed/ breaks in one plac0.0, 0.0]}
    tip_offset: {xyz: [0.0, 0.0, 0.1], rpy: [0.0, 0.0, 0.0]}
    dof: 3
    joints:
   , radius: –—œ’, margin: 0.0}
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
metrics:
  - {link: link1, n: 1, surface_coverage: 1.0, gap_max: 0.0, gap_p95: 0.0, volume_ratio: 1.8, excess_ratio: 0.8, protrusion_max: 0.01, fit_seconds: 0.5, certified_gap_bound: 0.0, certification_growth: 0.0}
