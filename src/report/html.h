#pragma once
// The report's HTML: one self-contained page (inline CSS, no scripts, no network) whose
// images are relative links to the PNGs beside it. Sections are written as fragments by the
// fit and simulation reports; the index stitches whichever fragments exist: the verdict box
// and the provenance block at the top, then the sections.
#include <filesystem>
#include <string>
#include <vector>

namespace sg::report {

std::string htmlEscape(const std::string& text);

// A table: header cells, then rows of already-escaped cell HTML. A cell whose text starts
// with a digit, sign or "n/a" is right-aligned (numbers line up).
// The table sits in a box that scrolls sideways on a narrow screen instead of widening the page.
struct HtmlTable {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  std::string caption;
  std::string html() const;
  // Removes the columns from `first` on whose every cell reads as the number 0 ("0", "0.000",
  // "0.0 mm"), returning their headers: a column of zeros says nothing a sentence cannot.
  std::vector<std::string> dropZeroColumns(size_t first = 1);
};

// The number a cell shows (tags stripped, a unit after it allowed); NaN when it shows none.
double cellNumber(const std::string& cell);

// A value cell marked bad (red) or good (green).
std::string badCell(const std::string& text);
std::string goodCell(const std::string& text);

std::string htmlFigure(const std::string& image_relative, const std::string& caption, const std::string& anchor = "");

// File names of the report's pieces inside the report folder.
inline constexpr const char* kIndexFile = "index.html";
inline constexpr const char* kFitSectionFile = "fit.section.html";
inline constexpr const char* kSimSectionFile = "simulation.section.html";
inline constexpr const char* kTuningSectionFile = "tuning.section.html";
inline constexpr const char* kViewerFile = "viewer.html";
inline constexpr const char* kViewerFitData = "viewer.fit.json";
inline constexpr const char* kViewerSimData = "viewer.sim.json";
inline constexpr const char* kFitVerdictFile = "fit.verdict.html";
inline constexpr const char* kSimVerdictFile = "simulation.verdict.html";
inline constexpr const char* kFitProvenanceFile = "fit.provenance.html";
inline constexpr const char* kSimProvenanceFile = "simulation.provenance.html";

// Rewrites report_dir/index.html from the fragments present: verdicts (fit, simulation),
// provenance blocks, sections (fit, simulation, tuning), and a link to the 3D viewer.
std::filesystem::path writeIndex(const std::filesystem::path& report_dir, const std::string& title);

// A name safe as a file name on every system ("left/link 3" → "left_link_3").
std::string safeFileName(const std::string& name);

}  // namespace sg::report
