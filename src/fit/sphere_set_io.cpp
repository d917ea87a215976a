#include "sphereguard/fit/sphere_set_io.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdio>
#include <utility>
#include <nlohmann/json.hpp>

#include "sphereguard/common/atomic_file.h"
#include "sphereguard/common/error.h"
#include "sphereguard/common/sha256.h"
#include "sphereguard/config/curobo_spheres.h"
#include "sphereguard/config/xrdf.h"
#include "sphereguard/robot/robot_model.h"

namespace sg::fit {
namespace {

std::string formatNumber(double value) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.9f", value);
  std::string s = buffer;
  // Trailing zeros carry nothing; "-0.000000000" reads back as 0 anyway.
  while (s.size() > 1 && s.back() == '0') s.pop_back();
  if (!s.empty() && s.back() == '.') s.pop_back();
  if (s == "-0") s = "0";
  return s;
}

std::string quoted(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

Sphere readSphere(const YAML::Node& node, const std::string& file, const std::string& element) {
  const YAML::Node center = node["center"];
  const YAML::Node radius = node["radius"];
  if (!center || !center.IsSequence() || center.size() != 3 || !radius)
    throw Error(ErrorKind::Io, file, element, "expected {center: [x, y, z], radius: r}");
  Sphere s;
  try {
    for (int d = 0; d < 3; ++d) s.center[d] = center[d].as<double>();
    s.radius = radius.as<double>();
  } catch (const YAML::Exception&) {
    throw Error(ErrorKind::Io, file, element, "center and radius must be numbers");
  }
  if (!std::isfinite(s.radius) || !s.center.allFinite())
    throw Error(ErrorKind::Io, file, element, "center and radius must be finite");
  return s;
}

YAML::Node parseYaml(const std::string& text, const std::string& file) {
  try {
    return YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw Error(ErrorKind::Io, file, "line " + std::to_string(e.mark.line + 1), e.msg);
  }
}

// metrics.json's names (DESIGN.md §2.2) for the real-valued fields of Metrics, in the order
// they are written; `n` is written first and read as an integer.
constexpr std::pair<const char*, double Metrics::*> kMetricFields[] = {
    {"surface_coverage", &Metrics::surface_coverage},
    {"gap_max", &Metrics::gap_max},
    {"gap_p95", &Metrics::gap_p95},
    {"volume_ratio", &Metrics::volume_ratio},
    {"excess_ratio", &Metrics::excess_ratio},
    {"protrusion_max", &Metrics::protrusion_max},
    {"fit_seconds", &Metrics::fit_seconds},
    {"certified_gap_bound", &Metrics::certified_gap_bound},
    {"certification_growth", &Metrics::certification_growth},
    {"geometry_volume", &Metrics::geometry_volume},
    {"union_volume", &Metrics::union_volume},
    {"excess_volume", &Metrics::excess_volume},
    {"surface_area", &Metrics::surface_area},
};

nlohmann::ordered_json metricsObject(const Metrics& m) {
  nlohmann::ordered_json j;
  j["n"] = m.n;
  for (const auto& [name, field] : kMetricFields) j[name] = m.*field;
  return j;
}

std::string quotedList(const std::vector<std::string>& items) {
  std::string out = "[";
  for (size_t i = 0; i < items.size(); ++i) out += (i ? ", " : "") + quoted(items[i]);
  return out + "]";
}

std::string robotRecordYaml(const RobotRecord& record) {
  std::string out = "# The robot this was fitted on (paths relative to this file): later commands need only --spheres.\n";
  out += "robot:\n";
  out += "  urdf: " + quoted(record.urdf) + "\n";
  if (!record.urdf_sha256.empty()) out += "  urdf_sha256: " + quoted(record.urdf_sha256) + "\n";
  if (!record.config.empty()) out += "  config: " + quoted(record.config) + "\n";
  if (!record.config_sha256.empty()) out += "  config_sha256: " + quoted(record.config_sha256) + "\n";
  out += "  geometry: " + quoted(record.geometry) + "\n";
  if (!record.package_dirs.empty()) {
    out += "  package_dirs:\n";
    for (const auto& [package, dir] : record.package_dirs) out += "    " + quoted(package) + ": " + quoted(dir) + "\n";
  }
  out += "  arms:" + std::string(record.arms.empty() ? " []" : "") + "\n";
  for (const auto& arm : record.arms)
    out += "    - {name: " + quoted(arm.name) + ", base: " + quoted(arm.base) + ", tip: " + quoted(arm.tip) +
           (arm.tool.empty() ? "" : ", tool: " + quoted(arm.tool)) + "}\n";
  out += "  body_links: " + quotedList(record.body_links) + "\n";
  return out;
}

std::string scalarAt(const YAML::Node& node, const std::string& key, const std::string& file, const std::string& path,
                     bool required) {
  const YAML::Node value = node[key];
  if (!value || value.IsNull()) {
    if (required) throw Error(ErrorKind::Io, file, path + "." + key, "missing");
    return "";
  }
  if (!value.IsScalar()) throw Error(ErrorKind::Io, file, path + "." + key, "expected a string");
  return value.Scalar();
}

RobotRecord readRobotRecord(const YAML::Node& node, const std::string& file) {
  if (!node.IsMap()) throw Error(ErrorKind::Io, file, "robot", "expected a map (urdf, arms, ...)");
  RobotRecord record;
  record.urdf = scalarAt(node, "urdf", file, "robot", true);
  record.urdf_sha256 = scalarAt(node, "urdf_sha256", file, "robot", false);
  record.config = scalarAt(node, "config", file, "robot", false);
  record.config_sha256 = scalarAt(node, "config_sha256", file, "robot", false);
  const std::string geometry = scalarAt(node, "geometry", file, "robot", false);
  if (!geometry.empty()) record.geometry = geometry;
  if (const YAML::Node dirs = node["package_dirs"]; dirs && !dirs.IsNull()) {
    if (!dirs.IsMap()) throw Error(ErrorKind::Io, file, "robot.package_dirs", "expected a map PKG: DIR");
    for (const auto& entry : dirs) {
      if (!entry.second.IsScalar()) throw Error(ErrorKind::Io, file, "robot.package_dirs", "expected a map PKG: DIR");
      record.package_dirs.emplace_back(entry.first.as<std::string>(), entry.second.Scalar());
    }
  }
  if (const YAML::Node arms = node["arms"]; arms && !arms.IsNull()) {
    if (!arms.IsSequence()) throw Error(ErrorKind::Io, file, "robot.arms", "expected a list of {name, base, tip}");
    for (size_t i = 0; i < arms.size(); ++i) {
      const std::string path = "robot.arms[" + std::to_string(i) + "]";
      if (!arms[i].IsMap()) throw Error(ErrorKind::Io, file, path, "expected {name, base, tip}");
      record.arms.push_back({scalarAt(arms[i], "name", file, path, true), scalarAt(arms[i], "base", file, path, true),
                             scalarAt(arms[i], "tip", file, path, true), scalarAt(arms[i], "tool", file, path, false)});
    }
  }
  if (const YAML::Node bodies = node["body_links"]; bodies && !bodies.IsNull()) {
    if (!bodies.IsSequence()) throw Error(ErrorKind::Io, file, "robot.body_links", "expected a list of link names");
    for (const auto& body : bodies) {
      if (!body.IsScalar()) throw Error(ErrorKind::Io, file, "robot.body_links", "expected a list of link names");
      record.body_links.push_back(body.Scalar());
    }
  }
  return record;
}

}  // namespace

SphereSetFormat parseSphereSetFormat(const std::string& name) {
  if (name == "ours") return SphereSetFormat::Ours;
  if (name == "curobo") return SphereSetFormat::Curobo;
  if (name == "urdf") return SphereSetFormat::Urdf;
  if (name == "xrdf") return SphereSetFormat::Xrdf;
  throw Error(ErrorKind::Usage, "--format", name, "unknown sphere set format (expected curobo, xrdf, urdf or ours)");
}

std::string sphereSetYaml(const SphereSet& set) {
  std::string out;
  out += "# Sphere set written by sphereguard fit: centers [m] in each link's frame, geometric radii [m].\n";
  out += "format: sphereguard-spheres\nversion: 1\n";
  out += "source: " + quoted(set.source) + "\n";
  if (set.robot) out += robotRecordYaml(*set.robot);
  out += "links:\n";
  for (const auto& link : set.links) {
    out += "  " + quoted(link.link) + ":\n";
    out += "    method: " + quoted(link.method) + "\n";
    out += "    spheres:\n";
    for (const auto& s : link.spheres) {
      // Rounded up to the printed precision: the certified cover must survive the round trip.
      const double radius = std::ceil(s.radius * 1e9) / 1e9 + 1e-9;
      out += "      - {center: [" + formatNumber(s.center.x()) + ", " + formatNumber(s.center.y()) + ", " +
             formatNumber(s.center.z()) + "], radius: " + formatNumber(radius) + "}\n";
    }
  }
  return out;
}

SphereSet readOurSpheres(const std::filesystem::path& path) { return readOurSpheresText(readFile(path), path.string()); }

SphereSet readOurSpheresText(const std::string& text, const std::string& file) {
  const YAML::Node root = parseYaml(text, file);
  if (!root["format"] || root["format"].as<std::string>() != "sphereguard-spheres")
    throw Error(ErrorKind::Io, file, "format", "not a sphereguard spheres file (expected format: sphereguard-spheres)");
  SphereSet set;
  set.source = "ours: " + file;
  if (const YAML::Node robot = root["robot"]; robot && !robot.IsNull()) set.robot = readRobotRecord(robot, file);
  const YAML::Node links = root["links"];
  if (!links || !links.IsMap()) throw Error(ErrorKind::Io, file, "links", "expected a map of link → {spheres}");
  for (const auto& entry : links) {
    LinkSpheres link;
    link.link = entry.first.as<std::string>();
    link.method = entry.second["method"] ? entry.second["method"].as<std::string>() : "ours";
    const YAML::Node spheres = entry.second["spheres"];
    if (!spheres || !spheres.IsSequence())
      throw Error(ErrorKind::Io, file, "links." + link.link + ".spheres", "expected a list of spheres");
    for (size_t i = 0; i < spheres.size(); ++i)
      link.spheres.push_back(readSphere(spheres[i], file, "links." + link.link + ".spheres[" + std::to_string(i) + "]"));
    set.links.push_back(std::move(link));
  }
  return set;
}

namespace {

// cuRobo's spheres (from a robot config, a spheres file or an XRDF) as a sphere set.
SphereSet fromCuroboSpheres(const config::CuroboSpheres& curobo, const std::string& format, const std::filesystem::path& path) {
  SphereSet set;
  set.source = format + ": " + path.string();
  for (const auto& list : curobo.links) {
    LinkSpheres link;
    link.link = list.link;
    link.method = "imported " + format;
    for (const auto& sphere : list.spheres) link.spheres.push_back({sphere.center, sphere.radius});
    set.links.push_back(std::move(link));
  }
  for (const auto& warning : curobo.warnings) set.note += (set.note.empty() ? "" : "; ") + warning;
  return set;
}

}  // namespace

SphereSet readCuroboSpheres(const std::filesystem::path& path) {
  // One reader of cuRobo's files for every command (import, compare, report): its rules for
  // robot configs, bare spheres files and referenced ones, and for radius <= 0 placeholders.
  return fromCuroboSpheres(config::readCuroboSpheres(path), "curobo", path);
}

SphereSet readXrdfSpheres(const std::filesystem::path& path) {
  return fromCuroboSpheres(config::readXrdf(path), "xrdf", path);
}

SphereSet readUrdfSpheres(const std::filesystem::path& path) {
  robot::LoadOptions options;
  options.load_meshes = false;
  const robot::RobotModel model = robot::RobotModel::load(path, options);
  SphereSet set;
  set.source = "urdf: " + path.string();
  int skipped = 0;
  for (const auto& link : model.links()) {
    LinkSpheres out;
    out.link = link.name;
    out.method = "imported urdf";
    for (const auto& element : link.collision.elements) {
      if (element.shape != robot::GeometryElement::Shape::Sphere) continue;
      if (!(element.radius > 0)) {  // as cuRobo's placeholders: not a sphere
        ++skipped;
        continue;
      }
      Sphere s;
      s.center = element.origin.translation();
      s.radius = element.radius;
      out.spheres.push_back(s);
    }
    if (!out.spheres.empty()) set.links.push_back(std::move(out));
  }
  if (skipped > 0)
    set.note = path.string() + ": " + std::to_string(skipped) + " <sphere> element(s) with radius <= 0 skipped";
  if (set.links.empty())
    throw Error(ErrorKind::Io, path.string(), "collision", "no <sphere> collision geometry in any link");
  return set;
}

SphereSet readSphereSet(const std::filesystem::path& path, SphereSetFormat format) {
  switch (format) {
    case SphereSetFormat::Ours: return readOurSpheres(path);
    case SphereSetFormat::Curobo: return readCuroboSpheres(path);
    case SphereSetFormat::Urdf: return readUrdfSpheres(path);
    case SphereSetFormat::Xrdf: return readXrdfSpheres(path);
  }
  return {};
}

std::string metricsJson(const SphereSet& set, std::string_view spheres_yaml) {
  nlohmann::ordered_json j;
  j["source"] = set.source;
  if (!spheres_yaml.empty()) j["spheres_yaml_sha256"] = sha256Hex(spheres_yaml);
  if (!set.note.empty()) j["note"] = set.note;
  nlohmann::ordered_json links = nlohmann::ordered_json::object();
  for (const auto& link : set.links) {
    nlohmann::ordered_json entry = metricsObject(link.metrics);
    entry["method"] = link.method;
    entry["geometry_closed"] = link.geometryClosed();
    entry["solid"] = link.solid;
    if (!link.note.empty()) entry["note"] = link.note;
    links[link.link] = entry;
  }
  j["links"] = links;
  j["total"] = metricsObject(set.total);
  return j.dump(2) + "\n";
}

namespace {

void metricsFromJson(const nlohmann::json& j, Metrics& m) {
  if (j.contains("n") && j["n"].is_number_integer()) m.n = j["n"].get<int>();
  for (const auto& [name, field] : kMetricFields)
    if (j.contains(name) && j[name].is_number()) m.*field = j[name].get<double>();
}

}  // namespace

bool readMetricsJson(const std::filesystem::path& path, SphereSet& set, std::string_view spheres_yaml) {
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(readFile(path));
  } catch (const nlohmann::json::exception& e) {
    throw Error(ErrorKind::Io, path.string(), "metrics", std::string("is not valid JSON: ") + e.what());
  }
  if (!j.is_object() || !j.contains("links") || !j["links"].is_object())
    throw Error(ErrorKind::Io, path.string(), "links", "missing: not a metrics.json written by sphereguard fit");
  if (!spheres_yaml.empty() && j.contains("spheres_yaml_sha256") &&
      (!j["spheres_yaml_sha256"].is_string() || j["spheres_yaml_sha256"].get<std::string>() != sha256Hex(spheres_yaml)))
    return false;
  for (auto& link : set.links)
    if (j["links"].contains(link.link) && j["links"][link.link].is_object())
      metricsFromJson(j["links"][link.link], link.metrics);
  if (j.contains("total") && j["total"].is_object()) metricsFromJson(j["total"], set.total);
  return true;
}

void writeFitOutputs(const std::filesystem::path& dir, const SphereSet& set) {
  const std::string spheres_yaml = sphereSetYaml(set);
  writeFileAtomically(dir / "metrics.json", metricsJson(set, spheres_yaml));
  writeFileAtomically(dir / "spheres.yaml", spheres_yaml);
}

}  // namespace sg::fit
