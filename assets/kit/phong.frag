// phong.frag: your exercise. Write shade(), the Phong lighting model (iluminación de Phong).
//
// phong-demo calls shade() for every pixel of the mesh. What it gives you (the lights, the
// material, the switches) is declared in contract.glsl: read it, do not copy it here.
// Everything is in eye space: the eye is at the origin, so the view vector is V = normalize(-P).
//
//   I = Ia·Ka + Ke + Σ f_att · s · (Il·Kd·max(N·L, 0) + Is·Ks·max(R·V, 0)^α), clamped to [0, 1]
//
// As handed out, shade() returns the ambient term alone. Each TODO is one part of the sum, in
// the order the README suggests; `phong-demo view --shader phong.frag` shows every save.

// TODO 1, attenuation (atenuación): f_att = 1 / (c0 + c1·d + c2·d²), with C = (c0, c1, c2)
// and d the distance from P to the light.
float attenuation(vec3 C, float d) {
  return 1.0;
}

// TODO 2, the spot's falloff (foco): s = ((cos θ − cos ε) / (1 − cos ε))^n inside the cone,
// where cos θ = D·(−L) is above cos ε; 0 outside it.
float spotFalloff(float cosTheta, float cosCutoff, float n) {
  return 1.0;
}

vec3 shade(vec3 P, vec3 N, vec3 Kd, vec3 Ke) {
  vec3 V = normalize(-P);  // from P towards the eye
  vec3 color = vec3(0.0);
  if (useAmbient) color += ambient * Kd;  // the ambient term: Ia·Ka, with Ka = Kd

  // TODO 3, emission (emisión): add Ke, when useEmissive.

  for (int i = 0; i < lightCount; ++i) {
    Light light = lights[i];
    if (light.enabled) {
      // TODO 4, the light vector L: the unit vector from P towards the light, in eye space.
      // view * light.position is the light in eye space; where its w is 0 (a directional
      // light), it is already the way towards the light.

      // TODO 5, the weight f_att · s: 1 for a DIRECTIONAL_LIGHT; attenuation() at the
      // distance d from P for the others; and for a SPOT_LIGHT, times spotFalloff() with D,
      // the spot's axis light.direction, taken to eye space as a direction (w = 0).

      // TODO 6, the diffuse term (difusa): Il·Kd·max(N·L, 0), when useDiffuse.

      // TODO 7, the specular term (especular): Is·Ks·max(R·V, 0)^α with R = reflect(−L, N),
      // and none where N·L <= 0 (the light is behind the surface), when useSpecular.

      // Then: color += weight * (the diffuse term + the specular term);
    }
  }
  return clamp(color, 0.0, 1.0);
}
