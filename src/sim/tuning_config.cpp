#include "sim/tuning_config.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <set>

#include "common/error.h"

namespace sg::sim {
namespace {

struct Reader {
  std::string file;

  [[noreturn]] void fail(const std::string& key, const std::string& what) const {
    throw Error(ErrorKind::RobotConfig, file, "tuning." + key, what);
  }

  double number(const YAML::Node& node, const std::string& key) const {
    double value = 0;
    try {
      value = node.as<double>();
    } catch (const YAML::Exception&) {
      fail(key, "must be a number");
    }
    if (!std::isfinite(value)) fail(key, "must be finite");
    return value;
  }

  int count(const YAML::Node& node, const std::string& key, int minimum) const {
    const double value = number(node, key);
    if (value != std::floor(value) || value < minimum || value > 1e6)
      fail(key, "must be an integer >= " + std::to_string(minimum));
    return static_cast<int>(value);
  }

  Interval interval(const YAML::Node& node, const std::string& key) const {
    if (!node.IsSequence() || node.size() != 2) fail(key, "must be [low, high]");
    const Interval out{number(node[0], key + "[0]"), number(node[1], key + "[1]")};
    if (out.lo <= 0) fail(key, "must be > 0");
    if (out.hi < out.lo) fail(key, "high must be >= low");
    return out;
  }
};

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
  const Reader r{file_label};
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::Exception& e) {
    r.fail("", std::string("is not valid YAML: ") + e.what());
  }
  if (!root.IsMap()) r.fail("", "must be a mapping");
  static const std::set<std::string> known{"rho",   "alpha", "v_max",         "margin_scale", "clearance",
                                           "batch", "holdout_batch", "evaluations", "algorithm"};
  for (const auto& kv : root) {
    const std::string key = kv.first.as<std::string>();
    if (!known.count(key)) r.fail(key, "unknown key");
  }
  if (root["rho"]) config.bounds.rho = r.interval(root["rho"], "rho");
  if (root["alpha"]) config.bounds.alpha = r.interval(root["alpha"], "alpha");
  if (root["v_max"]) config.bounds.v_max = r.interval(root["v_max"], "v_max");
  if (root["margin_scale"]) config.bounds.margin_scale = r.interval(root["margin_scale"], "margin_scale");
  if (root["clearance"]) {
    config.clearance = r.number(root["clearance"], "clearance");
    if (config.clearance < 0) r.fail("clearance", "must be >= 0");
  }
  if (root["batch"]) config.batch = r.count(root["batch"], "batch", 1);
  if (root["holdout_batch"]) config.holdout_batch = r.count(root["holdout_batch"], "holdout_batch", 0);
  if (root["evaluations"]) config.evaluations = r.count(root["evaluations"], "evaluations", 1);
  if (root["algorithm"]) {
    const auto algorithm =
        root["algorithm"].IsScalar() ? tuningAlgorithmFromName(root["algorithm"].Scalar()) : std::nullopt;
    if (!algorithm) r.fail("algorithm", "must be cobyla, sbplx or neldermead");
    config.algorithm = *algorithm;
  }
  return config;
}

}  // namespace sg::sim
