#include "sphereguard/fit/metrics_table.h"

#include <algorithm>
#include <cstdio>
#include <vector>

namespace sg::fit {
namespace {

std::string fixed(double value, int digits) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*f", digits, value);
  return buffer;
}

std::string padded(const std::string& s, size_t width) { return s.size() >= width ? s : s + std::string(width - s.size(), ' '); }

std::string rightAligned(const std::string& s, size_t width) {
  return s.size() >= width ? s : std::string(width - s.size(), ' ') + s;
}

std::string metricsRow(const std::string& name, const Metrics& m, size_t name_width) {
  return padded(name, name_width) + rightAligned(std::to_string(m.n), 4) +
         rightAligned(fixed(100 * m.surface_coverage, 2) + "%", 10) + rightAligned(fixed(1000 * m.gap_max, 3), 9) +
         rightAligned(fixed(1000 * m.certified_gap_bound, 3), 9) + rightAligned(fixed(m.volume_ratio, 3), 8) +
         rightAligned(fixed(m.excess_ratio, 3), 8) + rightAligned(fixed(1000 * m.protrusion_max, 1), 9) +
         rightAligned(fixed(1000 * m.certification_growth, 3), 9) + rightAligned(fixed(m.fit_seconds, 2), 8) + "\n";
}

std::string comparisonColumns(const Metrics* m) {
  auto cell = rightAligned;
  if (m == nullptr) return cell("-", 4) + cell("-", 9) + cell("-", 9) + cell("-", 8) + cell("-", 9);
  return cell(std::to_string(m->n), 4) + cell(fixed(100 * m->surface_coverage, 1) + "%", 9) +
         cell(fixed(1000 * m->gap_max, 1), 9) + cell(fixed(m->excess_ratio, 3), 8) + cell(fixed(1000 * m->protrusion_max, 1), 9);
}

}  // namespace

std::string metricsTable(const SphereSet& set) {
  size_t width = 8;
  for (const auto& l : set.links) width = std::max(width, l.link.size() + 2);
  std::string out = padded("link", width) + rightAligned("n", 4) + rightAligned("coverage", 10) +
                    rightAligned("gap[mm]", 9) + rightAligned("cert[mm]", 9) + rightAligned("vol", 8) +
                    rightAligned("excess", 8) + rightAligned("prot[mm]", 9) + rightAligned("grow[mm]", 9) +
                    rightAligned("time[s]", 8) + "\n";
  for (const auto& l : set.links) out += metricsRow(l.link, l.metrics, width);
  out += metricsRow("total", set.total, width);
  return out;
}

std::string comparisonTable(const SphereSet* ours, const SphereSet& theirs) {
  std::vector<std::string> order;
  auto add = [&](const SphereSet& set) {
    for (const auto& l : set.links)
      if (std::find(order.begin(), order.end(), l.link) == order.end()) order.push_back(l.link);
  };
  if (ours) add(*ours);
  add(theirs);
  size_t width = 8;
  for (const auto& l : order) width = std::max(width, l.size() + 2);
  auto cell = rightAligned;
  const std::string head = cell("n", 4) + cell("coverage", 9) + cell("gap[mm]", 9) + cell("excess", 8) + cell("prot[mm]", 9);
  std::string out = std::string(width, ' ') + (ours ? "  | ours" + std::string(head.size() - 4, ' ') : "") + "  | theirs\n";
  out += "link" + std::string(width - 4, ' ') + (ours ? "  |" + head : "") + "  |" + head + "\n";
  for (const auto& link : order) {
    out += link + std::string(width - link.size(), ' ');
    if (ours) out += "  |" + comparisonColumns(ours->find(link) ? &ours->find(link)->metrics : nullptr);
    out += "  |" + comparisonColumns(theirs.find(link) ? &theirs.find(link)->metrics : nullptr) + "\n";
  }
  out += "total" + std::string(width - 5, ' ');
  if (ours) out += "  |" + comparisonColumns(&ours->total);
  out += "  |" + comparisonColumns(&theirs.total) + "\n";
  return out;
}

std::string linkProgressLine(const LinkSpheres& link) {
  return "  " + padded(link.link, 28) + " n=" + rightAligned(std::to_string(link.metrics.n), 2) + "  excess " +
         fixed(link.metrics.excess_ratio, 3) + "  coverage " + fixed(100 * link.metrics.surface_coverage, 2) + "%  " +
         fixed(link.metrics.fit_seconds, 2) + " s" + (link.note.empty() ? "" : "  (" + link.note + ")") + "\n";
}

}  // namespace sg::fit
