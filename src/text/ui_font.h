// The typefaces of what phong-demo writes as text on pixels: DejaVu Sans (captions, split-view
// labels, the lecture overlay) and DejaVu Sans Mono (the panel, whose columns line up), from
// Debian's fonts-dejavu-core, a declared dependency (scripts/install-deps.sh): the same files on
// every machine phong-demo runs on. They cover the equations' Greek letters and symbols
// (θ, ε, α, ·, ², →), which ImGui's embedded font lacks.
#pragma once

namespace phong {

constexpr char kUiFontPath[] = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";
constexpr char kUiMonoFontPath[] = "/usr/share/fonts/truetype/dejavu/DejaVuSansMono.ttf";

// The characters loaded from them (ImGui glyph ranges: pairs, 0-terminated): Latin, Greek,
// punctuation, super- and subscripts, arrows, mathematical operators.
const unsigned short* uiFontGlyphRanges();

}  // namespace phong
