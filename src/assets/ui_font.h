// The one typeface of what phong-demo writes as text on pixels (captions, split-view labels, the
// viewer's lecture overlay): DejaVu Sans from Debian's fonts-dejavu-core, a declared dependency
// (scripts/install-deps.sh), so the same file on every machine it runs on. It covers the
// equations' Greek letters and symbols (θ, ε, α, ·, ², →), which ImGui's embedded font lacks.
#pragma once

#include <string>

namespace phong {

// PHONG_UI_FONT when set, else DejaVu Sans where Debian puts it; "" when that file is missing
// (callers then fall back to ImGui's embedded ProggyClean, Latin only).
std::string uiFontPath();

// The characters loaded from it (ImGui glyph ranges: pairs, 0-terminated): Latin, Greek,
// punctuation, super- and subscripts, arrows, mathematical operators.
const unsigned short* uiFontGlyphRanges();

}  // namespace phong
