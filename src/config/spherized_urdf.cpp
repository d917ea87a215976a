#include "sphereguard/config/spherized_urdf.h"

#include <algorithm>
#include <map>

#include "sphereguard/common/atomic_file.h"
#include "sphereguard/common/error.h"
#include "sphereguard/config/number_text.h"
#include "sphereguard/config/xml_text.h"

namespace sg::config {
namespace {

// One element of the document as byte offsets into the text.
struct ElementSpan {
  std::string name;
  std::map<std::string, std::string> attributes;  // entity-decoded values
  size_t begin = 0;            // '<' of the start tag
  size_t start_tag_end = 0;    // one past the start tag's '>'
  size_t end = 0;              // one past the end tag's '>' (== start_tag_end when self-closing)
  bool self_closing = false;
  int depth = 0;               // 0 = the root element
  int parent = -1;             // index into the element list
  // Where each attribute value sits in the text, for in-place rewriting.
  std::map<std::string, std::pair<size_t, size_t>> attribute_spans;
};

class UrdfScanner {
 public:
  UrdfScanner(std::string_view text, const std::string& file) : text_(text), file_(file) {}

  std::vector<ElementSpan> scan() {
    std::vector<ElementSpan> elements;
    std::vector<int> open;
    size_t pos = 0;
    while ((pos = text_.find('<', pos)) != std::string_view::npos) {
      if (startsWith(pos, "<!--")) {
        pos = skipPast(pos, "-->");
      } else if (startsWith(pos, "<![CDATA[")) {
        pos = skipPast(pos, "]]>");
      } else if (startsWith(pos, "<?")) {
        pos = skipPast(pos, "?>");
      } else if (startsWith(pos, "<!")) {
        pos = skipPast(pos, ">");
      } else if (startsWith(pos, "</")) {
        const size_t close = skipPast(pos, ">");
        const std::string name = trim(text_.substr(pos + 2, close - 1 - (pos + 2)));
        if (open.empty() || elements[static_cast<size_t>(open.back())].name != name)
          fail(pos, "closing tag </" + name + "> does not match the open element");
        elements[static_cast<size_t>(open.back())].end = close;
        open.pop_back();
        pos = close;
      } else {
        ElementSpan element = readStartTag(pos);
        element.depth = static_cast<int>(open.size());
        element.parent = open.empty() ? -1 : open.back();
        pos = element.start_tag_end;
        elements.push_back(std::move(element));
        if (!elements.back().self_closing) open.push_back(static_cast<int>(elements.size()) - 1);
      }
    }
    if (!open.empty()) fail(elements[static_cast<size_t>(open.back())].begin, "element <" + elements[static_cast<size_t>(open.back())].name + "> is never closed");
    return elements;
  }

 private:
  bool startsWith(size_t pos, std::string_view prefix) const { return text_.substr(pos, prefix.size()) == prefix; }

  size_t skipPast(size_t pos, std::string_view terminator) const {
    const size_t found = text_.find(terminator, pos);
    if (found == std::string_view::npos) fail(pos, "unterminated markup");
    return found + terminator.size();
  }

  [[noreturn]] void fail(size_t pos, const std::string& what) const {
    const size_t line = static_cast<size_t>(std::count(text_.begin(), text_.begin() + static_cast<long>(pos), '\n')) + 1;
    throw Error(ErrorKind::Urdf, file_, "line " + std::to_string(line), what);
  }

  static std::string trim(std::string_view s) {
    const size_t first = s.find_first_not_of(" \t\r\n");
    if (first == std::string_view::npos) return "";
    const size_t last = s.find_last_not_of(" \t\r\n");
    return std::string(s.substr(first, last - first + 1));
  }

  static bool isSpace(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n'; }

  static std::string decodeEntities(std::string_view raw) {
    std::string out;
    for (size_t i = 0; i < raw.size(); ++i) {
      if (raw[i] != '&') {
        out += raw[i];
        continue;
      }
      const size_t semicolon = raw.find(';', i);
      const std::string_view entity = raw.substr(i + 1, semicolon == std::string_view::npos ? 0 : semicolon - i - 1);
      if (entity == "amp") out += '&';
      else if (entity == "lt") out += '<';
      else if (entity == "gt") out += '>';
      else if (entity == "quot") out += '"';
      else if (entity == "apos") out += '\'';
      else if (!entity.empty() && entity[0] == '#') {
        const bool hex = entity.size() > 1 && (entity[1] == 'x' || entity[1] == 'X');
        const long code = std::strtol(std::string(entity.substr(hex ? 2 : 1)).c_str(), nullptr, hex ? 16 : 10);
        if (code > 0 && code < 128) out += static_cast<char>(code);
      } else {
        out += '&';
        continue;
      }
      i = semicolon;
    }
    return out;
  }

  ElementSpan readStartTag(size_t begin) const {
    ElementSpan element;
    element.begin = begin;
    size_t pos = begin + 1;
    while (pos < text_.size() && !isSpace(text_[pos]) && text_[pos] != '>' && text_[pos] != '/') ++pos;
    element.name = std::string(text_.substr(begin + 1, pos - begin - 1));
    if (element.name.empty()) fail(begin, "'<' not followed by an element name");
    while (true) {
      while (pos < text_.size() && isSpace(text_[pos])) ++pos;
      if (pos >= text_.size()) fail(begin, "unterminated tag <" + element.name);
      if (text_[pos] == '>') {
        element.start_tag_end = pos + 1;
        break;
      }
      if (startsWith(pos, "/>")) {
        element.self_closing = true;
        element.start_tag_end = element.end = pos + 2;
        break;
      }
      const size_t name_begin = pos;
      while (pos < text_.size() && !isSpace(text_[pos]) && text_[pos] != '=' && text_[pos] != '>') ++pos;
      const std::string attribute(text_.substr(name_begin, pos - name_begin));
      while (pos < text_.size() && isSpace(text_[pos])) ++pos;
      if (pos >= text_.size() || text_[pos] != '=') fail(name_begin, "attribute " + attribute + " has no value");
      ++pos;
      while (pos < text_.size() && isSpace(text_[pos])) ++pos;
      if (pos >= text_.size() || (text_[pos] != '"' && text_[pos] != '\'')) fail(name_begin, "attribute " + attribute + " is not quoted");
      const char quote = text_[pos];
      const size_t value_begin = pos + 1;
      const size_t value_end = text_.find(quote, value_begin);
      if (value_end == std::string_view::npos) fail(name_begin, "attribute " + attribute + " is not closed");
      element.attributes[attribute] = decodeEntities(text_.substr(value_begin, value_end - value_begin));
      element.attribute_spans[attribute] = {value_begin, value_end};
      pos = value_end + 1;
    }
    return element;
  }

  std::string_view text_;
  std::string file_;
};


// Start of the line holding `pos` when only blanks precede it there, else `pos`.
size_t lineStartIfBlank(std::string_view text, size_t pos) {
  size_t p = pos;
  while (p > 0 && (text[p - 1] == ' ' || text[p - 1] == '\t')) --p;
  return (p == 0 || text[p - 1] == '\n') ? p : pos;
}

// One past the newline ending the line at `pos` when only blanks follow it there, else `pos`.
size_t lineEndIfBlank(std::string_view text, size_t pos) {
  size_t p = pos;
  while (p < text.size() && (text[p] == ' ' || text[p] == '\t' || text[p] == '\r')) ++p;
  return (p < text.size() && text[p] == '\n') ? p + 1 : (p == text.size() ? p : pos);
}

std::string indentOf(std::string_view text, size_t pos) {
  const size_t start = lineStartIfBlank(text, pos);
  return std::string(text.substr(start, pos - start));
}

std::string sphereBlock(const LinkSphereList& list, const std::string& indent) {
  std::string out = indent + "<!-- sphereguard: " + std::to_string(list.spheres.size()) +
                    " spheres replace this link's collision geometry -->\n";
  for (size_t i = 0; i < list.spheres.size(); ++i) {
    const auto& s = list.spheres[i];
    out += indent + "<collision name=\"" + xmlEscape(list.link) + "_sphere_" + std::to_string(i) + "\">\n";
    out += indent + "  <origin xyz=\"" + formatDouble(s.center.x()) + " " + formatDouble(s.center.y()) + " " +
           formatDouble(s.center.z()) + "\" rpy=\"0 0 0\"/>\n";
    out += indent + "  <geometry><sphere radius=\"" + formatDouble(s.radius) + "\"/></geometry>\n";
    out += indent + "</collision>\n";
  }
  return out;
}

struct Edit {
  size_t begin, end;
  std::string replacement;
};

}  // namespace

SpherizedUrdf spherizeUrdf(std::string_view text, const std::vector<LinkSphereList>& links, const std::string& file_label,
                           const SpherizeOptions& options) {
  const std::vector<ElementSpan> elements = UrdfScanner(text, file_label).scan();
  if (elements.empty() || elements.front().name != "robot")
    throw Error(ErrorKind::Urdf, file_label, "robot", "the root element is not <robot>");

  std::map<std::string, const LinkSphereList*> by_link;
  for (const auto& list : links) by_link[list.link] = &list;
  std::map<std::string, size_t> link_elements;  // name → index
  for (size_t i = 0; i < elements.size(); ++i)
    if (elements[i].depth == 1 && elements[i].name == "link") {
      auto it = elements[i].attributes.find("name");
      if (it == elements[i].attributes.end()) throw Error(ErrorKind::Urdf, file_label, "link", "a <link> has no name");
      link_elements[it->second] = i;
    }
  for (const auto& list : links)
    if (link_elements.count(list.link) == 0)
      throw Error(ErrorKind::Urdf, file_label, "link " + list.link, "has spheres but is not a link of this URDF");

  SpherizedUrdf result;
  std::vector<Edit> edits;
  for (const auto& [name, index] : link_elements) {
    const ElementSpan& link = elements[index];
    std::vector<const ElementSpan*> collisions;
    for (const auto& e : elements)
      if (e.parent == static_cast<int>(index) && e.name == "collision") collisions.push_back(&e);
    const auto sphere_it = by_link.find(name);
    if (sphere_it == by_link.end()) {
      if (collisions.empty()) continue;  // nothing to collide with: nothing to say
      result.unfitted_links.push_back(name);
      if (options.keep_unfitted_collisions) continue;
      for (const ElementSpan* c : collisions)
        edits.push_back({lineStartIfBlank(text, c->begin), lineEndIfBlank(text, c->end), ""});
      continue;
    }
    const std::string indent = indentOf(text, link.begin) + "  ";
    const std::string block = sphereBlock(*sphere_it->second, indent);
    if (link.self_closing) {
      // <link name="x"/> → <link name="x"> spheres </link>
      edits.push_back({link.start_tag_end - 2, link.start_tag_end, ">\n" + block + indentOf(text, link.begin) + "</link>"});
    } else if (collisions.empty()) {
      const size_t close_tag = text.rfind("</", link.end - 1);
      edits.push_back({lineStartIfBlank(text, close_tag), lineStartIfBlank(text, close_tag), block});
    } else {
      for (size_t c = 0; c < collisions.size(); ++c)
        edits.push_back({lineStartIfBlank(text, collisions[c]->begin), lineEndIfBlank(text, collisions[c]->end),
                         c == 0 ? block : ""});
    }
  }
  if (!options.source_folder.empty()) {
    for (const auto& e : elements) {
      if (e.name != "mesh") continue;
      auto span = e.attribute_spans.find("filename");
      if (span == e.attribute_spans.end()) continue;
      const std::string& filename = e.attributes.at("filename");
      if (filename.find("://") != std::string::npos || std::filesystem::path(filename).is_absolute()) continue;
      const auto absolute = std::filesystem::absolute(options.source_folder / filename).lexically_normal();
      auto rewritten = absolute.lexically_relative(std::filesystem::absolute(options.output_folder).lexically_normal());
      if (rewritten.empty()) rewritten = absolute;
      edits.push_back({span->second.first, span->second.second, xmlEscape(rewritten.generic_string())});
    }
  }
  std::sort(edits.begin(), edits.end(), [](const Edit& a, const Edit& b) { return a.begin < b.begin; });
  std::string out;
  size_t pos = 0;
  for (const auto& edit : edits) {
    if (edit.begin < pos) continue;  // a mesh inside a removed collision
    out.append(text.substr(pos, edit.begin - pos));
    out += edit.replacement;
    pos = edit.end;
  }
  out.append(text.substr(pos));
  result.text = std::move(out);
  return result;
}

std::vector<std::string> writeSpherizedUrdf(const std::filesystem::path& output, const std::filesystem::path& source_urdf,
                                            const std::vector<LinkSphereList>& links, bool keep_unfitted_collisions) {
  SpherizeOptions options;
  options.keep_unfitted_collisions = keep_unfitted_collisions;
  options.source_folder = std::filesystem::absolute(source_urdf).parent_path();
  options.output_folder = std::filesystem::absolute(output).parent_path();
  SpherizedUrdf result = spherizeUrdf(readFile(source_urdf), links, source_urdf.string(), options);
  writeFileAtomically(output, result.text);
  return result.unfitted_links;
}

}  // namespace sg::config
