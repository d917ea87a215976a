#include "sphereguard/report/provenance.h"

#include "sphereguard/report/html.h"

namespace sg::report {

std::string provenanceHtml(const std::string& heading, const Provenance& p) {
  if (p.empty()) return "";
  std::string out = "<details class=\"provenance\" open>\n<summary>" + htmlEscape(heading) + "</summary>\n";
  HtmlTable table;
  table.header = {"item", "value"};
  auto add = [&](const std::string& key, const std::string& value, bool code = false) {
    if (value.empty()) return;
    table.rows.push_back({htmlEscape(key), code ? "<code>" + htmlEscape(value) + "</code>" : htmlEscape(value)});
  };
  add("command", p.command_line, true);
  add("version", p.version);
  add("date", p.date);
  add("seed", p.seed);
  add("URDF", p.urdf, true);
  add("URDF SHA-256", p.urdf_sha256, true);
  add("spheres", p.spheres, true);
  add("config", p.config.empty() ? std::string("none") : p.config, !p.config.empty());
  std::string arms;
  for (const auto& arm : p.arms) arms += (arms.empty() ? "" : "; ") + arm;
  if (!arms.empty()) add(p.arms_proposed ? "arms (proposed from the URDF)" : "arms", arms);
  out += table.html();
  if (!p.warnings.empty()) {
    out += "<p class=\"note\">Warnings of the run:</p>\n<ul>\n";
    for (const auto& w : p.warnings) out += "<li>" + htmlEscape(w) + "</li>\n";
    out += "</ul>\n";
  }
  return out + "</details>\n";
}

}  // namespace sg::report
