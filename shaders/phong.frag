// The exercise's solution: shade() and its helpers, the Phong sum of docs/lighting.md in eye
// space,
//
//   I = Ia·Ka + Ke + Σ f_att · s · ( Il·Kd·max(N·L, 0) + Is·Ks·max(R·V, 0)^α ),  clamped to [0, 1]
//
// What it reads (the lights, view, ambient, Ks, shininess, the term switches) is declared in
// contract.glsl, compiled before it; phong-demo's harness (shaders/harness/) calls shade() at
// each pixel. This is the lecturer's copy: `phong-demo handout` gives students the starter.

// f_att = 1 / (c0 + c1·d + c2·d²)
float attenuation(vec3 C, float d) {
  return 1.0 / (C.x + C.y * d + C.z * d * d);
}

// s = ((cos θ − cos ε) / (1 − cos ε))^n inside the cone, 0 outside
float spotFalloff(float cosTheta, float cosCutoff, float n) {
  if (cosTheta <= cosCutoff) return 0.0;
  return pow((cosTheta - cosCutoff) / (1.0 - cosCutoff), n);
}

// L: from P towards the light. A directional light's position has w = 0: the way towards it.
vec3 toLight(Light light, vec3 P) {
  vec4 Pl = view * light.position;
  return normalize(Pl.xyz - P * Pl.w);
}

// The light's f_att at P, d its distance from P; 1 for a directional light, at infinity
float lightAttenuation(Light light, vec3 P) {
  if (light.type == DIRECTIONAL_LIGHT) return 1.0;
  vec3 Pl = vec3(view * light.position);
  return attenuation(light.attenuation, distance(Pl, P));
}

// The light's s, with cos θ = D·(−L) for a spot of axis D; 1 for the other lights
float lightSpot(Light light, vec3 L) {
  if (light.type != SPOT_LIGHT) return 1.0;
  vec3 D = normalize(vec3(view * vec4(light.direction, 0.0)));
  return spotFalloff(dot(D, -L), light.cosCutoff, light.exponent);
}

// Il·Kd·max(N·L, 0)
vec3 diffuseTerm(Light light, vec3 N, vec3 L, vec3 Kd) {
  return light.diffuse * Kd * max(dot(N, L), 0.0);
}

// Is·Ks·max(R·V, 0)^α with R = reflect(−L, N); none where the light is behind the surface
vec3 specularTerm(Light light, vec3 N, vec3 L, vec3 V) {
  if (dot(N, L) <= 0.0) return vec3(0.0);
  vec3 R = reflect(-L, N);
  return light.specular * Ks * pow(max(dot(R, V), 0.0), shininess);
}

// I = Ia·Ka + Ke + Σ f_att·s·(diffuse + specular), clamped to [0, 1]; Ka = Kd
vec3 shade(vec3 P, vec3 N, vec3 Kd, vec3 Ke) {
  vec3 V = normalize(-P);
  vec3 color = vec3(0.0);
  if (useAmbient) color += ambient * Kd;
  if (useEmissive) color += Ke;
  for (int i = 0; i < lightCount; ++i) {
    Light light = lights[i];
    if (light.enabled) {
      vec3 L = toLight(light, P);
      vec3 terms = vec3(0.0);
      if (useDiffuse) terms += diffuseTerm(light, N, L, Kd);
      if (useSpecular) terms += specularTerm(light, N, L, V);
      color += lightAttenuation(light, P) * lightSpot(light, L) * terms;
    }
  }
  return clamp(color, 0.0, 1.0);
}
