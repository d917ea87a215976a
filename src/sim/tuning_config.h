#pragma once
// The `tuning:` section of a robot config (configs/*.yaml), kept there as YAML text by
// robot::RobotConfig::tuning_yaml: the bounds `sphereguard tune` searches within and what it
// requires of every tuned setting. Every key is optional.
//
//   tuning:
//     rho: [0.02, 0.10]          # repulsion threshold ρ [m]
//     alpha: [2, 12]             # sigmoid shape factor α
//     v_max: [0.1, 0.5]          # sigmoid amplitude V_max [m/s]
//     margin_scale: [0.5, 2.0]   # per-link factor on the margins (m_i = m_i⁰ · ρ/ρ⁰ · s_link)
//     clearance: 0.01            # [m] minimum true mesh distance over the whole batch
//     training_clearance: 0.02   # [m] what the search demands on its own batch (default 2 x
//                                #     clearance: a setting tuned to just meet the clearance on the
//                                #     batch it saw misses it on others, as measured on Baxter;
//                                #     1 x when the guard keeps sphere gaps >= clearance)
//     batch: 30                  # random scenarios the optimizer sees
//     holdout_batch: 30          # differently seeded scenarios it never sees
//     evaluations: 60            # simulated batches the optimizer may spend
//     screening: 15              # of those, points of a space-filling design tried before the
//                                #     local search, which starts from the best (default: a
//                                #     quarter of the evaluations; 0: local search from the
//                                #     config's own setting only)
//     algorithm: cobyla          # cobyla | sbplx | neldermead
#include <algorithm>
#include <optional>
#include <string>

namespace sg::sim {

struct Interval {
  double lo = 0, hi = 0;
};

struct TuningBounds {
  Interval rho{0.02, 0.10};
  Interval alpha{2.0, 12.0};
  Interval v_max{0.10, 0.50};
  Interval margin_scale{0.5, 2.0};
};

enum class TuningAlgorithm { Cobyla, Sbplx, NelderMead };
const char* tuningAlgorithmName(TuningAlgorithm algorithm);
std::optional<TuningAlgorithm> tuningAlgorithmFromName(const std::string& name);

struct TuningConfig {
  TuningBounds bounds;
  double clearance = 0.01;
  std::optional<double> training_clearance;
  double searchClearance() const { return training_clearance.value_or(2 * clearance); }
  int batch = 30;
  int holdout_batch = 30;
  int evaluations = 60;
  std::optional<int> screening;
  int screeningCount() const { return std::min(screening.value_or(evaluations / 4), std::max(0, evaluations - 1)); }
  TuningAlgorithm algorithm = TuningAlgorithm::Cobyla;
};

// Parses the section's YAML text ("" gives the defaults). Unknown keys, bad values and
// empty or inverted intervals throw sg::Error(RobotConfig) "FILE: tuning.KEY: what".
TuningConfig parseTuningConfig(const std::string& yaml_text, const std::string& file_label);

// What `tune`'s flags override of the section (unset / "": the section's value).
struct TuningOverrides {
  std::optional<int> batch, holdout_batch, evaluations, screening;
  std::optional<double> clearance, training_clearance;
  std::string algorithm;
};

// `config` with `overrides` applied, then checked as a whole. Throws sg::Error(Usage) naming
// the flag whose value is out of range (--batch < 1, --clearance < 0, a training clearance
// below the clearance, an unknown --algorithm, ...).
TuningConfig withOverrides(TuningConfig config, const TuningOverrides& overrides);

}  // namespace sg::sim
