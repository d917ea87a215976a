#pragma once
// The report's HTML: one self-contained page (inline CSS, no scripts, no network) whose
// images are relative links to the PNGs beside it. Sections are written as fragments by the
// fit and simulation reports; the index stitches whichever fragments exist.
#include <filesystem>
#include <string>
#include <vector>

namespace sg::report {

std::string htmlEscape(const std::string& text);

// A table: header cells, then rows of already-escaped cell HTML. A cell whose text starts
// with a digit, sign or "n/a" is right-aligned (numbers line up).
struct HtmlTable {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  std::string caption;
  std::string html() const;
};

// A value cell marked bad (red) or good (green).
std::string badCell(const std::string& text);
std::string goodCell(const std::string& text);

std::string htmlFigure(const std::string& image_relative, const std::string& caption, const std::string& anchor = "");

// File names of the report's pieces inside the report folder.
inline constexpr const char* kIndexFile = "index.html";
inline constexpr const char* kFitSectionFile = "fit.section.html";
inline constexpr const char* kSimSectionFile = "simulation.section.html";
inline constexpr const char* kTuningSectionFile = "tuning.section.html";

// Rewrites report_dir/index.html from the section fragments present (fit, simulation, tuning).
std::filesystem::path writeIndex(const std::filesystem::path& report_dir, const std::string& title);

// A name safe as a file name on every system ("left/link 3" → "left_link_3").
std::string safeFileName(const std::string& name);

}  // namespace sg::report
