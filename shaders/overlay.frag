// The cached panel, blended over the frame. The texture holds premultiplied colour: ImGui's
// blend (SRC_ALPHA, ONE_MINUS_SRC_ALPHA for colour; ONE, ONE_MINUS_SRC_ALPHA for alpha) into a
// transparent target accumulates exactly that, so ONE, ONE_MINUS_SRC_ALPHA here gives the pixels
// ImGui would have drawn straight into the frame (up to one more 8-bit rounding).

uniform sampler2D overlay;  // the size of the framebuffer: texel = pixel

out vec4 fragColor;

void main() {
  fragColor = texelFetch(overlay, ivec2(gl_FragCoord.xy), 0);
}
