#pragma once
// How well a set of spheres covers a link's geometry: the quality metrics of DESIGN.md §2.2,
// with the same definitions everywhere in the project. The fit computes them
// (fit::Metrics), the control-point YAML records them per link (LinkMetrics), the report
// draws them.

namespace sg::config {

struct SphereMetrics {
  int n = 0;                       // sphere count
  double surface_coverage = 0;     // fraction of surface samples within 0.1 mm of the union
  double gap_max = 0;              // [m] worst sample outside the union
  double gap_p95 = 0;              // [m]
  double volume_ratio = 0;         // vol(union) / vol(geometry)
  double excess_ratio = 0;         // vol(union outside geometry) / vol(geometry)
  double protrusion_max = 0;       // [m] farthest point of the union outside the geometry
  double fit_seconds = 0;
  double certified_gap_bound = 0;  // [m] sample-free upper bound on the worst gap (0 = covered)
  double certification_growth = 0; // [m] largest radius growth the certification applied
  double geometry_volume = 0;      // [m³] vol(geometry), for totals
  double union_volume = 0;         // [m³]
  double excess_volume = 0;        // [m³]
  double surface_area = 0;         // [m²] area of the covered surface, weights coverage in totals
};

}  // namespace sg::config
