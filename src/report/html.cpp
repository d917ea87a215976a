#include "sphereguard/report/html.h"

#include <cctype>
#include <cmath>
#include <cstdlib>

#include "sphereguard/common/atomic_file.h"
#include "sphereguard/config/xml_text.h"
#include "sphereguard/report/viewer.h"

namespace sg::report {
namespace {

constexpr const char* kCss = R"(
:root { --ink:#212529; --muted:#646a74; --line:#dde1e7; --panel:#f7f8fa; --blue:#1f77b4; --red:#d62728; --green:#2ca02c; }
* { box-sizing: border-box; }
body { margin: 0; font: 15px/1.5 -apple-system, "Segoe UI", Roboto, "Helvetica Neue", Arial, sans-serif; color: var(--ink); background: #fff; }
header { padding: 22px 32px 14px; border-bottom: 1px solid var(--line); background: var(--panel); }
header h1 { margin: 0 0 4px; font-size: 24px; }
header p { margin: 0; color: var(--muted); }
nav { padding: 8px 32px; border-bottom: 1px solid var(--line); position: sticky; top: 0; background: #fff; z-index: 1; }
nav a { margin-right: 18px; color: var(--blue); text-decoration: none; font-weight: 600; }
main { padding: 8px 32px 48px; max-width: 1800px; }
h2 { margin: 34px 0 8px; font-size: 20px; border-bottom: 2px solid var(--line); padding-bottom: 4px; }
h3 { margin: 26px 0 6px; font-size: 17px; }
p.note { color: var(--muted); margin: 4px 0 12px; max-width: 1000px; }
div.table-box { max-width: 100%; overflow-x: auto; margin: 10px 0 18px; }
table { border-collapse: collapse; font-size: 14px; }
caption { text-align: left; color: var(--muted); padding-bottom: 4px; }
th, td { padding: 5px 12px; border-bottom: 1px solid var(--line); }
th { background: var(--panel); text-align: left; font-weight: 600; white-space: nowrap; }
tbody tr:nth-child(even) { background: #fbfbfc; }
td.num { text-align: right; font-variant-numeric: tabular-nums; white-space: nowrap; }
td a { color: var(--blue); text-decoration: none; }
.bad { color: var(--red); font-weight: 600; }
.good { color: var(--green); font-weight: 600; }
figure { margin: 14px 0 26px; }
figure img { max-width: 100%; height: auto; border: 1px solid var(--line); border-radius: 4px; }
figcaption { color: var(--muted); font-size: 13px; margin-top: 4px; }
section.verdict { margin: 18px 0 8px; padding: 12px 18px; border: 1px solid var(--line); border-left: 5px solid var(--blue); border-radius: 4px; background: var(--panel); }
section.verdict h2 { margin: 0 0 6px; border: 0; padding: 0; }
section.verdict ul { margin: 4px 0 8px; padding-left: 20px; }
details.provenance { margin: 10px 0; }
details.provenance summary { cursor: pointer; font-weight: 600; }
details.provenance td { text-align: left; white-space: normal; }
details.provenance td:first-child { color: var(--muted); white-space: nowrap; }
details.provenance td:last-child { word-break: break-all; }
dl.terms { display: grid; grid-template-columns: max-content 1fr; gap: 2px 14px; font-size: 14px; max-width: 1000px; }
dl.terms dt { font-weight: 600; } dl.terms dd { margin: 0; color: var(--muted); }
a.viewer { display: inline-block; margin: 8px 0; padding: 6px 14px; border-radius: 4px; background: var(--blue); color: #fff; text-decoration: none; font-weight: 600; }
@media (max-width: 700px) { header, nav, main { padding-left: 12px; padding-right: 12px; } }
)";

bool looksNumeric(const std::string& cell) {
  // Strip one leading tag (a coloured cell) before looking at the text.
  std::string text = cell;
  if (!text.empty() && text[0] == '<') {
    const auto close = text.find('>');
    if (close != std::string::npos) text = text.substr(close + 1);
  }
  if (text.empty()) return false;
  if (text.rfind("n/a", 0) == 0 || text.rfind("inf", 0) == 0) return true;
  return std::isdigit(static_cast<unsigned char>(text[0])) || ((text[0] == '-' || text[0] == '+') && text.size() > 1);
}

}  // namespace

// HTML text and attributes need what XML's do.
std::string htmlEscape(const std::string& text) { return config::xmlEscape(text); }

std::string HtmlTable::html() const {
  std::string out = "<div class=\"table-box\"><table>\n";
  if (!caption.empty()) out += "<caption>" + htmlEscape(caption) + "</caption>\n";
  out += "<thead><tr>";
  for (const auto& h : header) out += "<th>" + htmlEscape(h) + "</th>";
  out += "</tr></thead>\n<tbody>\n";
  for (const auto& row : rows) {
    out += "<tr>";
    for (const auto& cell : row) out += (looksNumeric(cell) ? "<td class=\"num\">" : "<td>") + cell + "</td>";
    out += "</tr>\n";
  }
  out += "</tbody></table></div>\n";
  return out;
}

double cellNumber(const std::string& cell) {
  std::string text;
  bool in_tag = false;
  for (char c : cell) {
    if (c == '<') in_tag = true;
    else if (c == '>') in_tag = false;
    else if (!in_tag) text += c;
  }
  const char* begin = text.c_str();
  char* end = nullptr;
  const double value = std::strtod(begin, &end);
  if (end == begin) return std::nan("");
  // After the number only a unit may follow (" mm", "%", " s").
  for (const char* p = end; *p != '\0'; ++p)
    if (std::isdigit(static_cast<unsigned char>(*p))) return std::nan("");
  return value;
}

std::vector<std::string> HtmlTable::dropZeroColumns(size_t first) {
  std::vector<std::string> dropped;
  if (rows.empty()) return dropped;
  for (size_t c = header.size(); c-- > first;) {
    bool zero = true;
    for (const auto& row : rows) zero = zero && c < row.size() && cellNumber(row[c]) == 0.0;
    if (!zero) continue;
    dropped.insert(dropped.begin(), header[c]);
    header.erase(header.begin() + static_cast<std::ptrdiff_t>(c));
    for (auto& row : rows)
      if (c < row.size()) row.erase(row.begin() + static_cast<std::ptrdiff_t>(c));
  }
  return dropped;
}

std::string badCell(const std::string& text) { return "<span class=\"bad\">" + htmlEscape(text) + "</span>"; }
std::string goodCell(const std::string& text) { return "<span class=\"good\">" + htmlEscape(text) + "</span>"; }

std::string htmlFigure(const std::string& image_relative, const std::string& caption, const std::string& anchor) {
  std::string out = "<figure";
  if (!anchor.empty()) out += " id=\"" + htmlEscape(anchor) + "\"";
  out += "><a href=\"" + htmlEscape(image_relative) + "\"><img src=\"" + htmlEscape(image_relative) + "\" alt=\"" +
         htmlEscape(caption) + "\" loading=\"lazy\"></a>";
  if (!caption.empty()) out += "<figcaption>" + htmlEscape(caption) + "</figcaption>";
  out += "</figure>\n";
  return out;
}

std::filesystem::path writeIndex(const std::filesystem::path& report_dir, const std::string& title) {
  auto fragment = [&](const char* name) {
    return std::filesystem::exists(report_dir / name) ? readFile(report_dir / name) : std::string();
  };
  const std::string fit = fragment(kFitSectionFile), sim = fragment(kSimSectionFile), tuning = fragment(kTuningSectionFile);
  const std::string verdicts = fragment(kFitVerdictFile) + fragment(kSimVerdictFile);
  const std::string provenance = fragment(kFitProvenanceFile) + fragment(kSimProvenanceFile);
  std::string page = "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
                     "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n<title>" +
                     htmlEscape(title) + "</title>\n<style>" + kCss + "</style>\n</head>\n<body>\n";
  page += "<header><h1>" + htmlEscape(title) +
          "</h1><p>sphereguard report: sphere collision model and self-collision avoidance. "
          "Click an image to open it at full size.</p></header>\n<nav>";
  if (!verdicts.empty()) page += "<a href=\"#verdict\">Verdict</a>";
  if (!fit.empty())
    page += "<a href=\"#fit-summary\">Sphere model</a><a href=\"#robot\">Robot</a><a href=\"#links\">Links</a>";
  if (!sim.empty()) page += "<a href=\"#simulation\">Simulation</a>";
  if (!tuning.empty()) page += "<a href=\"#tuning\">Tuning</a>";
  const bool viewer = std::filesystem::exists(report_dir / kViewerFile);
  if (viewer) page += "<a href=\"viewer.html\">3D viewer</a>";
  page += "</nav>\n<main>\n";
  if (!verdicts.empty()) page += "<section class=\"verdict\" id=\"verdict\">\n<h2>Verdict</h2>\n" + verdicts + "</section>\n";
  if (viewer)
    page += "<p><a class=\"viewer\" href=\"viewer.html\">Open the 3D viewer</a> <span class=\"note\">each link's mesh "
            "and spheres, turnable; and the simulation replayed (opens from the file, no network needed)</span></p>\n";
  else if (const std::string why = viewerUnavailableReason(); !why.empty() && (!fit.empty() || !sim.empty()))
    page += "<p class=\"note\">No 3D viewer: " + htmlEscape(why) + ".</p>\n";
  page += provenance + fit + sim + tuning + "</main>\n</body>\n</html>\n";
  const auto path = report_dir / kIndexFile;
  writeFileAtomically(path, page);
  return path;
}

std::string safeFileName(const std::string& name) {
  std::string out;
  for (char c : name) out += (std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '.') ? c : '_';
  return out.empty() ? "unnamed" : out;
}

}  // namespace sg::report
