// Property files from fitted models: the Magic Formula (every key rtire's MF reads, SI units,
// FITTYP 61/62 or 6 for MF 5.2), Fiala, linear and Harty (TYR501, SI units) files in the keys their loaders read
// (docs/models.md). The text reads back through rtire's parser to the same parameters (every
// number written with %.17g).
#pragma once

#include <string>
#include <vector>

#include "fit/stages.h"
#include "rtire/model.h"

namespace rtire::fit {

/// The .tir text of `m` as `model`; `comments` become '$' lines at the top.
std::string WriteTir(const Model& m, FitModel model, const std::vector<std::string>& comments);

}  // namespace rtire::fit
