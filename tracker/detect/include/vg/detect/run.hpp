#pragma once
// One horizontal run of bright pixels (no other dependency: the ISA-specific scan files
// include only this).

namespace vg::detect {

struct Run {
  int x0;  // first bright pixel (full-image column)
  int x1;  // last bright pixel, inclusive
  int y;   // full-image row
};

}  // namespace vg::detect
