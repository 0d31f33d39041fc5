// Reading back what tools/plot/svg.cpp writes, for tests: the texts with their estimated
// extent, and each panel's lines against the legends that name them. Estimates a text's width
// with a fixed width per character (0.6 of the font size, 0.65 bold), as the writer does.
#pragma once

#include <cstdlib>
#include <string>
#include <vector>

namespace rtire::test {

/// The value of attribute `name` in the tag starting at `tag` ("" if absent).
inline std::string SvgAttr(const std::string& svg, std::size_t tag, const char* name) {
  const std::size_t end = svg.find('>', tag);
  const std::string key = std::string(" ") + name + "=\"";
  const std::size_t at = svg.find(key, tag);
  if (at == std::string::npos || at > end) return "";
  const std::size_t v = at + key.size();
  return svg.substr(v, svg.find('"', v) - v);
}

/// The characters of an element's text (entities counted as one, UTF-8 code points).
inline std::size_t SvgChars(const std::string& text) {
  std::size_t n = 0;
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (text[i] == '&') i = text.find(';', i);
    if ((static_cast<unsigned char>(text[i]) & 0xC0) != 0x80) ++n;
  }
  return n;
}

/// A text element's estimated horizontal extent, px.
struct SvgTextExtent {
  std::string text;
  double left_px, right_px;
};

/// Every unrotated <text> of the document with its estimated extent.
inline std::vector<SvgTextExtent> SvgTexts(const std::string& svg) {
  std::vector<SvgTextExtent> out;
  for (std::size_t at = svg.find("<text "); at != std::string::npos; at = svg.find("<text ", at + 1)) {
    if (!SvgAttr(svg, at, "transform").empty()) continue;  // the rotated y labels run vertically
    const std::size_t body = svg.find('>', at) + 1;
    const std::string text = svg.substr(body, svg.find("</text>", body) - body);
    const double font = std::atof(SvgAttr(svg, at, "font-size").c_str());
    const double em = SvgAttr(svg, at, "font-weight") == "bold" ? 0.65 : 0.6;
    const double w = static_cast<double>(SvgChars(text)) * font * em;
    const double x = std::atof(SvgAttr(svg, at, "x").c_str());
    const std::string anchor = SvgAttr(svg, at, "text-anchor");
    const double left = anchor == "middle" ? x - w / 2 : anchor == "end" ? x - w : x;
    out.push_back({text, left, left + w});
  }
  return out;
}

/// The document's width attribute, px.
inline double SvgWidth(const std::string& svg) { return std::atof(SvgAttr(svg, svg.find("<svg "), "width").c_str()); }

/// A line (polyline or marker) or a legend entry: its label and colour.
struct SvgKey {
  std::string label, colour;
  bool operator==(const SvgKey& o) const { return label == o.label && colour == o.colour; }
};

/// The legend entries (<g class="legend-entry">) in svg[begin, end).
inline std::vector<SvgKey> SvgLegendKeys(const std::string& svg, std::size_t begin, std::size_t end) {
  std::vector<SvgKey> keys;
  for (std::size_t at = svg.find("<g class=\"legend-entry\">", begin); at < end;
       at = svg.find("<g class=\"legend-entry\">", at + 1)) {
    const std::size_t line = svg.find("<line ", at), text = svg.find("<text ", at);
    const std::size_t body = svg.find('>', text) + 1;
    keys.push_back({svg.substr(body, svg.find("</text>", body) - body), SvgAttr(svg, line, "stroke")});
  }
  return keys;
}

/// One panel: its title, its lines and its own legend's entries.
struct SvgPanel {
  std::string title;
  std::vector<SvgKey> lines, legend;
};

/// The figure's legend and the panels (each <g class="panel"> up to the next or the end).
inline std::vector<SvgPanel> SvgPanels(const std::string& svg, std::vector<SvgKey>& figure_legend) {
  const std::string kPanel = "<g class=\"panel\">";
  const std::size_t first = svg.find(kPanel);
  figure_legend = SvgLegendKeys(svg, 0, first);
  std::vector<SvgPanel> panels;
  for (std::size_t at = first; at != std::string::npos;) {
    const std::size_t next = svg.find(kPanel, at + 1), end = next == std::string::npos ? svg.size() : next;
    SvgPanel p;
    const std::size_t title = svg.find("<text ", at), body = svg.find('>', title) + 1;
    p.title = svg.substr(body, svg.find("</text>", body) - body);
    for (const char* tag : {"<polyline ", "<circle "})
      for (std::size_t l = svg.find(tag, at); l < end; l = svg.find(tag, l + 1)) {
        const std::size_t t = svg.find("<title>", l) + 7;
        const std::string colour = SvgAttr(svg, l, std::string(tag) == "<circle " ? "fill" : "stroke");
        const SvgKey key{svg.substr(t, svg.find("</title>", t) - t), colour};
        bool seen = false;
        for (const SvgKey& k : p.lines) seen = seen || k == key;
        if (!seen) p.lines.push_back(key);
      }
    p.legend = SvgLegendKeys(svg, at, end);
    panels.push_back(p);
    at = next;
  }
  return panels;
}

/// The lines that neither the figure's legend nor their panel's own names, as
/// "panel: label (colour)"; empty when every line is named.
inline std::vector<std::string> SvgUnnamedLines(const std::string& svg) {
  std::vector<SvgKey> figure;
  std::vector<std::string> unnamed;
  for (const SvgPanel& p : SvgPanels(svg, figure))
    for (const SvgKey& line : p.lines) {
      bool named = false;
      const std::vector<SvgKey>* const legends[] = {&figure, &p.legend};
      for (const std::vector<SvgKey>* keys : legends)
        for (const SvgKey& k : *keys) named = named || k == line;
      if (!named) unnamed.push_back(p.title + ": " + line.label + " (" + line.colour + ")");
    }
  return unnamed;
}

/// The texts whose estimated extent leaves [0, the document's width], as "text: left..right px".
inline std::vector<std::string> SvgTextsOutside(const std::string& svg) {
  const double W = SvgWidth(svg);
  std::vector<std::string> outside;
  for (const SvgTextExtent& t : SvgTexts(svg))
    if (t.left_px < 0 || t.right_px > W)
      outside.push_back(t.text + ": " + std::to_string(t.left_px) + ".." + std::to_string(t.right_px) + " px of " +
                        std::to_string(W));
  return outside;
}

}  // namespace rtire::test
