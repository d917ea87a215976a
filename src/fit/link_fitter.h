#pragma once
// Fits n spheres to one link (DESIGN.md §2.2): from several starts, a gradient-based joint
// refinement of centers and radii under a penalty on uncovered surface points, ending on a
// dense lattice of the surface; the exact cover is then restored by growing radii, so
// every sample is covered. The objective is the union's volume outside the solid, with a
// price on how far the spheres stand proud of the surface (FitObjective). NLopt stays in
// the .cpp.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "sphereguard/fit/sphere_set.h"
#include "sphereguard/geometry/mesh_shape.h"
#include "sphereguard/robot/robot_config.h"

namespace sg::fit {

using robot::FitMethod;
using robot::fitMethodName;
using robot::parseFitMethod;
using robot::FitObjective;
using robot::fitObjectiveName;
using robot::parseFitObjective;

// The protrusion cap a link gets when none is given: this share of its cylinder radius (the
// largest distance of its geometry from its principal axis), so a thick base may stand
// farther proud than a slender forearm, and a small robot is held to its own scale.
inline constexpr double kDefaultProtrusionShare = 0.3;

// Derivative-free search of the centers (radii set by the coverage requirement) that can
// add one more start to the joint refinement; None (the default) skips it. See
// docs/fit_experiments.md for the comparison that chose the defaults.
enum class CenterOptimizer { Sbplx, Bobyqa, NelderMead, Cobyla, Praxis, None };
const char* centerOptimizerName(CenterOptimizer optimizer);
// Gradient-based joint refinement of centers and radii (penalty on uncovered samples, with
// a continuation to a hard cover); None skips it.
enum class JointOptimizer { None, Lbfgs, Mma, Slsqp };
const char* jointOptimizerName(JointOptimizer optimizer);

struct LinkFitOptions {
  FitMethod method = FitMethod::Optimized;
  FitObjective objective = FitObjective::Balanced;
  // [m] The protrusion cap of every link; 0: under Protrusion, protrusion_share × the link's
  // cylinder radius, under Balanced none.
  double max_protrusion = 0;
  double protrusion_share = kDefaultProtrusionShare;
  // Balanced's price of the largest protrusion [m³ per m, per m² of the link's surface]:
  // 0.1 trades 1 mm of the largest protrusion for a shell of 0.1 mm over the link. The
  // frontier that chose it: docs/fit_experiments.md.
  double protrusion_price = 0.1;
  CenterOptimizer optimizer = CenterOptimizer::None;
  JointOptimizer joint = JointOptimizer::Mma;
  uint64_t seed = 1;
  size_t surface_samples = 1500;    // area-uniform coverage samples (plus vertices and rims)
  // About this many points of a lattice on the surface (every vertex, every edge) that the
  // last joint rounds must cover; only those near the union's boundary enter the objective.
  // The closer it is to the continuous surface, the less the certification has to grow
  // the radii afterwards. 0: the coverage samples.
  size_t refine_samples = 30000;
  size_t volume_points = 24000;     // grid points of the padded box that estimate excess volume
  int starts = 8;                   // k-means++ starts (besides the cylinder model and a warm start)
  // After each coarse round only the better half of the starts goes on (never fewer than
  // refined_starts); false: every start runs every coarse round (fit v1).
  bool halving = true;
  int refined_starts = 2;           // starts, best first after the coarse rounds, refined on the lattice
  int swaps = 2;                    // then: move a small sphere elsewhere and refine, this many times
  int evaluations_per_variable = 60;  // center search budget per start: this × 4n objective calls
  int joint_evaluations = 60;       // joint budget per round: this + 10 × 4n objective calls
};

struct LinkFit {
  std::vector<Sphere> spheres;
  double excess_volume = 0;  // the optimizer's own estimate (its grid), m³
  // What the objective minimized: excess_volume plus the price of the volume past the
  // protrusion cap (equal to excess_volume under FitObjective::Volume), m³. Counts compare
  // by it.
  double score = 0;
  int evaluations = 0;
  std::string method;        // "optimized (NLopt LD_MMA, 6 starts)", "cylinder"
};

class LinkFitter {
 public:
  // Builds the sample sets once; fit() may then be called for several counts.
  LinkFitter(const geometry::MeshShape& shape, const LinkFitOptions& options);
  ~LinkFitter();
  LinkFitter(LinkFitter&&) noexcept;
  LinkFitter& operator=(LinkFitter&&) noexcept;

  // n >= 1 spheres covering every coverage sample. `warm_start` (a fit with fewer spheres)
  // adds a start that splits its worst sphere. Deterministic for the options' seed.
  // `effort` scales the optimizers' budgets (by-need allocation compares counts cheaply
  // at 0.25 and fits the chosen count at 1).
  LinkFit fit(int n, const std::vector<Sphere>* warm_start = nullptr, double effort = 1.0) const;

  // The optimizer's excess-volume estimate of any sphere set, m³.
  double estimatedExcess(const std::vector<Sphere>& spheres) const;
  // The objective's value of any sphere set (LinkFit::score), m³.
  double estimatedScore(const std::vector<Sphere>& spheres) const;
  const std::vector<Eigen::Vector3d>& samples() const;
  const geometry::MeshShape& shape() const;

  struct Impl;  // the sample sets; public only so the .cpp's free helpers can take it

 private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace sg::fit
