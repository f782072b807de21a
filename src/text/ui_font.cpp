#include "text/ui_font.h"

namespace phong {

const unsigned short* uiFontGlyphRanges() {
  static const unsigned short ranges[] = {
      0x0020, 0x00FF,  // Basic Latin, Latin-1 (·, ², °)
      0x0370, 0x03FF,  // Greek: α, ε, θ, π
      0x2000, 0x206F,  // punctuation: – — ‘ ’ “ ” …
      0x2070, 0x209F,  // super- and subscripts
      0x2190, 0x21FF,  // arrows
      0x2200, 0x22FF,  // mathematical operators: − · ≤ ≥ √
      0,
  };
  return ranges;
}

}  // namespace phong
