#include "sphereguard/sim/tuning_config.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <set>

#include "sphereguard/common/error.h"
#include "sphereguard/sim/config_section_reader.h"

namespace sg::sim {
namespace {

int count(const ConfigSectionReader& r, const YAML::Node& node, const std::string& key, int minimum) {
  const double value = r.finite(node, key);
  if (value != std::floor(value) || value < minimum || value > 1e6)
    r.fail(key, "must be an integer >= " + std::to_string(minimum));
  return static_cast<int>(value);
}

Interval interval(const ConfigSectionReader& r, const YAML::Node& node, const std::string& key) {
  if (!node.IsSequence() || node.size() != 2) r.fail(key, "must be [low, high]");
  const Interval out{r.finite(node[0], key + "[0]"), r.finite(node[1], key + "[1]")};
  if (out.lo <= 0) r.fail(key, "must be > 0");
  if (out.hi < out.lo) r.fail(key, "high must be >= low");
  return out;
}

}  // namespace

const char* tuningAlgorithmName(TuningAlgorithm algorithm) {
  switch (algorithm) {
    case TuningAlgorithm::Cobyla: return "cobyla";
    case TuningAlgorithm::Sbplx: return "sbplx";
    case TuningAlgorithm::NelderMead: return "neldermead";
  }
  return "?";
}

std::optional<TuningAlgorithm> tuningAlgorithmFromName(const std::string& name) {
  if (name == "cobyla") return TuningAlgorithm::Cobyla;
  if (name == "sbplx") return TuningAlgorithm::Sbplx;
  if (name == "neldermead") return TuningAlgorithm::NelderMead;
  return std::nullopt;
}

TuningConfig parseTuningConfig(const std::string& yaml_text, const std::string& file_label) {
  TuningConfig config;
  if (yaml_text.empty()) return config;
  const ConfigSectionReader r{file_label, "tuning"};
  const YAML::Node root = r.load(yaml_text);
  if (!root || root.IsNull()) return config;
  r.checkKeys(root, "", {"rho", "alpha", "v_max", "margin_scale", "clearance", "training_clearance", "batch", "holdout_batch", "evaluations",
                         "screening", "algorithm"});
  if (root["rho"]) config.bounds.rho = interval(r, root["rho"], "rho");
  if (root["alpha"]) config.bounds.alpha = interval(r, root["alpha"], "alpha");
  if (root["v_max"]) config.bounds.v_max = interval(r, root["v_max"], "v_max");
  if (root["margin_scale"]) config.bounds.margin_scale = interval(r, root["margin_scale"], "margin_scale");
  if (root["clearance"]) {
    config.clearance = r.number(root["clearance"], "clearance", false);
  }
  if (root["training_clearance"])
    config.training_clearance = r.number(root["training_clearance"], "training_clearance", false);
  if (root["batch"]) config.batch = count(r, root["batch"], "batch", 1);
  if (root["holdout_batch"]) config.holdout_batch = count(r, root["holdout_batch"], "holdout_batch", 0);
  if (root["evaluations"]) config.evaluations = count(r, root["evaluations"], "evaluations", 1);
  if (root["screening"]) config.screening = count(r, root["screening"], "screening", 0);
  if (root["algorithm"]) {
    const auto algorithm =
        root["algorithm"].IsScalar() ? tuningAlgorithmFromName(root["algorithm"].Scalar()) : std::nullopt;
    if (!algorithm) r.fail("algorithm", "must be cobyla, sbplx or neldermead");
    config.algorithm = *algorithm;
  }
  return config;
}

TuningConfig withOverrides(TuningConfig config, const TuningOverrides& overrides) {
  if (overrides.batch) config.batch = *overrides.batch;
  if (overrides.holdout_batch) config.holdout_batch = *overrides.holdout_batch;
  if (overrides.evaluations) config.evaluations = *overrides.evaluations;
  if (overrides.screening) config.screening = *overrides.screening;
  if (overrides.clearance) config.clearance = *overrides.clearance;
  if (overrides.training_clearance) config.training_clearance = *overrides.training_clearance;
  if (!overrides.algorithm.empty()) {
    const auto algorithm = tuningAlgorithmFromName(overrides.algorithm);
    if (!algorithm) throw Error(ErrorKind::Usage, "--algorithm", overrides.algorithm, "expected cobyla, sbplx or neldermead");
    config.algorithm = *algorithm;
  }
  if (config.batch < 1) throw Error(ErrorKind::Usage, "--batch", std::to_string(config.batch), "must be >= 1");
  if (config.holdout_batch < 0)
    throw Error(ErrorKind::Usage, "--holdout-batch", std::to_string(config.holdout_batch), "must be >= 0");
  if (config.evaluations < 1)
    throw Error(ErrorKind::Usage, "--evaluations", std::to_string(config.evaluations), "must be >= 1");
  if (config.screening && *config.screening < 0)
    throw Error(ErrorKind::Usage, "--screening", std::to_string(*config.screening), "must be >= 0");
  if (config.clearance < 0) throw Error(ErrorKind::Usage, "--clearance", std::to_string(config.clearance), "must be >= 0");
  if (config.searchClearance() < config.clearance)
    throw Error(ErrorKind::Usage, "--training-clearance", std::to_string(config.searchClearance()),
                "must be >= --clearance");
  return config;
}

}  // namespace sg::sim
