// The tools' SVG writer (tools/plot/svg.h): every line of every panel is named by a legend, and
// no text runs past the figure, by reading the document back (support/svg_check.h).
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "plot/svg.h"
#include "support/svg_check.h"

namespace rtire::test {
namespace {

plot::Series Line(const char* label, const char* colour, bool dashed = false) {
  plot::Series s;
  s.label = label;
  s.colour = colour;
  s.dashed = dashed;
  s.x = {0, 1, 2};
  s.y = {0, 1, 0};
  return s;
}

std::string Join(const std::vector<std::string>& v) {
  std::string s;
  for (const std::string& x : v) s += x + "\n";
  return s;
}

// A drive-like figure: one steer line first, then per-wheel panels in the same first colour.
plot::Figure PerWheelFigure() {
  plot::Figure f;
  f.title = "step steer";
  f.subtitle = "small car";
  f.panels.push_back({"road-wheel steer", "delta (deg)", {Line("delta", "#1f5fbf")}});
  f.panels.push_back({"vertical load", "F_z (N)",
                      {Line("FL", "#1f5fbf"), Line("FR", "#d0402a", true), Line("RL", "#2a9d4a"),
                       Line("RR", "#8a4fbf", true)}});
  return f;
}

TEST(Plot, EveryPanelNamesEachOfItsLines) {
  const std::string svg = plot::Render(PerWheelFigure());
  std::vector<SvgKey> figure;
  const std::vector<SvgPanel> panels = SvgPanels(svg, figure);
  ASSERT_EQ(panels.size(), 2u);
  EXPECT_EQ(panels[1].lines.size(), 4u) << "the reader sees the four wheels' lines";
  // The figure's legend names delta only; the wheels' panel names its four lines itself (FL
  // shares delta's colour, so only its own legend says which line it is).
  EXPECT_EQ(figure, (std::vector<SvgKey>{{"delta", "#1f5fbf"}}));
  EXPECT_EQ(panels[1].legend.size(), 4u);
  EXPECT_TRUE(SvgUnnamedLines(svg).empty()) << Join(SvgUnnamedLines(svg));
}

TEST(Plot, SeriesSharedByEveryPanelHaveOneFigureLegend) {
  // GIVEN the rig's layout: forward and reverse in every panel
  plot::Figure f;
  for (const char* t : {"F_x", "F_y", "F_z"})
    f.panels.push_back({t, "(N)", {Line("forward (V > 0)", "#1f5fbf"), Line("reverse (V < 0)", "#d0402a", true)}});
  const std::string svg = plot::Render(f);
  // THEN the figure's legend names them and no panel repeats it
  EXPECT_EQ(svg.find("panel-legend"), std::string::npos);
  EXPECT_TRUE(SvgUnnamedLines(svg).empty()) << Join(SvgUnnamedLines(svg));
}

TEST(Plot, LongTitleAndSubtitleWrapWithinTheFigure) {
  // GIVEN a one-panel report figure 640 px wide with a subtitle of about 2,000 px at 12 px
  plot::Figure f = PerWheelFigure();
  f.panels.resize(1);
  f.columns = 1;
  f.panel_width_px = 640;
  f.title = "Lateral force F_y(α) of every tyre asked for, at every load asked for, and at camber";
  std::string tyres;
  for (int i = 0; i < 12; ++i) tyres += std::string(i == 0 ? "" : ", ") + "builtin:mf61_car_variant_" + std::to_string(i);
  f.subtitle = tyres + "; steady state, forward running, ISO-W at the nominal load";
  const std::string svg = plot::Render(f);
  // THEN no text leaves the 640 px, and the subtitle's words are all there, in order
  EXPECT_EQ(SvgWidth(svg), 640.0);
  EXPECT_TRUE(SvgTextsOutside(svg).empty()) << Join(SvgTextsOutside(svg));
  std::string shown;
  for (const SvgTextExtent& t : SvgTexts(svg))
    if (t.text.find("variant") != std::string::npos || t.text.find("ISO-W") != std::string::npos)
      shown += (shown.empty() ? "" : " ") + t.text;
  EXPECT_EQ(shown, f.subtitle);
}

TEST(Plot, LongPanelTitleAndAxisLabelShrinkToTheirPanel) {
  plot::Figure f = PerWheelFigure();
  f.columns = 2;
  f.x_label = "slip: alpha (deg) in the pure lateral panels, kappa (-) in the others, as titled";
  f.panels[1].title = "longitudinal force of each wheel through the whole manoeuvre";
  const std::string svg = plot::Render(f);
  EXPECT_TRUE(SvgTextsOutside(svg).empty()) << Join(SvgTextsOutside(svg));
  // The estimate itself flags a text placed past the edge (the check can fail).
  EXPECT_FALSE(SvgTextsOutside("<svg width=\"100\"><text x=\"90\" font-size=\"10\">wide text</text></svg>").empty());
}

}  // namespace
}  // namespace rtire::test
