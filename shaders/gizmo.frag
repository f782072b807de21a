// The viewer's light gizmos: flat colour, drawn over the lit scene, never in F12 screenshots.

in vec3 vColour;

out vec4 fragColor;

void main() {
  fragColor = vec4(vColour, 1.0);
}
