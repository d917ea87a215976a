#pragma once
// Fits n spheres to one link (DESIGN.md §2.2): centers optimized with NLopt, radii set by
// the coverage requirement, so every optimizer sample is covered at every step and the
// objective is the union's volume outside the solid. NLopt stays in the .cpp.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "fit/sphere_set.h"
#include "geometry/mesh_shape.h"

namespace sg::fit {

enum class FitMethod { Optimized, Cylinder };
const char* fitMethodName(FitMethod method);
FitMethod parseFitMethod(const std::string& name);  // "optimized" | "cylinder"; throws Usage

// Local optimizers the fitter can run on the centers (see link_fitter.cpp for the
// comparison that chose the default).
enum class CenterOptimizer { Sbplx, Bobyqa, NelderMead, Cobyla, Praxis };
const char* centerOptimizerName(CenterOptimizer optimizer);
// Gradient-based joint refinement of centers and radii (penalty on uncovered samples, with
// a continuation to a hard cover); None skips it.
enum class JointOptimizer { None, Lbfgs, Mma, Slsqp };
const char* jointOptimizerName(JointOptimizer optimizer);

struct LinkFitOptions {
  FitMethod method = FitMethod::Optimized;
  CenterOptimizer optimizer = CenterOptimizer::Sbplx;
  JointOptimizer joint = JointOptimizer::Mma;
  uint64_t seed = 1;
  size_t surface_samples = 1500;    // area-uniform coverage samples (plus vertices and rims)
  size_t volume_points = 20000;     // grid points of the padded box that estimate excess volume
  int evaluations_per_variable = 60;  // NLopt budget per start: this × 4n objective calls
};

struct LinkFit {
  std::vector<Sphere> spheres;
  double excess_volume = 0;  // the optimizer's own estimate (its grid), m³
  int evaluations = 0;
  std::string method;        // "optimized (NLopt LN_SBPLX)", "cylinder"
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
  const std::vector<Eigen::Vector3d>& samples() const;
  const geometry::MeshShape& shape() const;

  struct Impl;  // the sample sets; public only so the .cpp's free helpers can take it

 private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace sg::fit
