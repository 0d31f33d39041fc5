// rtire's force laws: the one list. Everything that enumerates the laws comes from it: the
// ModelKind values, the Model union and its members, the names, the registry's dispatch
// (core/laws/src/visit_law.h), the runtime's entries, the detection order of DetectModel and the
// model blob's kind byte. Adding a law: docs/conventions.md, "Adding a law".
//
// X(Kind, ns): the law's kind is ModelKind::k<Kind> (write KindOf<ns::Params>() outside this
// file), `ns` its namespace and its member of Model. The order is fixed: it is the kind's value
// (1, 2, ...; 0 is kNone), which a model blob stores, and the order DetectModel asks the laws
// whether a file is theirs. A new law goes at the end.
#pragma once

#include "rtire/laws/brush.h"
#include "rtire/laws/fiala.h"
#include "rtire/laws/foundation.h"
#include "rtire/laws/harty.h"
#include "rtire/laws/hsri.h"
#include "rtire/laws/linear.h"
#include "rtire/laws/mf.h"

#define RTIRE_LAW_LIST(X)   \
  X(Harty, harty)           \
  X(MagicFormula, mf)       \
  X(Linear, linear)         \
  X(Hsri, hsri)             \
  X(Fiala, fiala)           \
  X(Foundation, foundation) \
  X(Brush, brush)
