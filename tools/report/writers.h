// The report's text: a Markdown file (figures as linked SVGs) and a self-contained HTML file
// (figures inline), both from the same computed characteristics and figures.
#pragma once

#include <string>
#include <vector>

#include "report/characteristics.h"
#include "report/curves.h"

namespace rtire::report {

/// Everything the writers print about one tyre.
struct TyreReport {
  std::string name;        ///< as given (path or builtin:NAME)
  std::string law;         ///< ModelName, e.g. "mf"
  NominalLoad nominal;
  Conditions conditions;
  std::vector<LoadCharacteristics> loads;
};

/// One table row's cell text for a value, with the row's format.
std::string FormatValue(const Field& f, const Value& v);

/// DIR/report.md: the conditions, one characteristics table per tyre, the figures as images.
std::string RenderMarkdown(const std::vector<TyreReport>& tyres, const std::vector<NamedFigure>& figures);

/// DIR/report.html: the same content with the SVGs inline; no external resources.
std::string RenderHtml(const std::vector<TyreReport>& tyres, const std::vector<std::string>& svgs,
                       const std::vector<NamedFigure>& figures);

}  // namespace rtire::report
