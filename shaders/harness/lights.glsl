// lights.glsl: the harness between contract.glsl and an exercise file (a shade() and its
// helpers). The viewer, which draws one scene many times, compiles the scene's lights in
// (LIGHT_COUNT, and bit i of SPOT_LIGHTS, DIRECTIONAL_LIGHTS, SPECULAR_LIGHTS, ENABLED_LIGHTS and
// SPECULAR_INTENSITY_LIGHTS for light i); without them (one-frame `render`) one program serves every scene.
//
// Where they are compiled in and the exercise file does not read them itself (a student's
// shade(): COMPILE_IN_LIGHTS), its `lightCount` and `lights` become the scene's, constant where
// they are constant: its loop over the lights unrolls, and each light's type, whether it is on,
// and an I_s that is 0 are constants, so that the branches they decide and the terms they zero
// are compiled out (llvmpipe runs both sides of a branch). The file's code is unchanged: the
// same names, the same values (an I_s is zeroed only where it is 0, never for a Ks of 0: a
// shade() that multiplies I_s by Kd instead shows as it is graded).

#ifndef LIGHT_COUNT
#define LIGHT_COUNT lightCount
#endif

#ifdef COMPILE_IN_LIGHTS
bool compiledInBit(int mask, int i) { return ((mask >> i) & 1) != 0; }

// The scene's lights as the exercise file reads them: filled by main() before shade(), each
// entry at a constant index, so that the compiler keeps them in registers and folds what is
// constant (a function returning the array instead is drawn 37 times slower on llvmpipe).
Light compiledInLights[MAX_LIGHTS];

void compileInLights() {
  for (int i = 0; i < MAX_LIGHTS; ++i) {
    compiledInLights[i] = lights[i];
    // Past the scene's lights, a slot is off, as the uniforms' are (a loop to MAX_LIGHTS).
    compiledInLights[i].enabled = i < LIGHT_COUNT && compiledInBit(ENABLED_LIGHTS, i);
    compiledInLights[i].type = compiledInBit(SPOT_LIGHTS, i)          ? SPOT_LIGHT
                               : compiledInBit(DIRECTIONAL_LIGHTS, i) ? DIRECTIONAL_LIGHT
                                                                      : POINT_LIGHT;
    compiledInLights[i].spot = compiledInLights[i].type == SPOT_LIGHT;
    compiledInLights[i].position.w = compiledInLights[i].type == DIRECTIONAL_LIGHT ? 0.0 : 1.0;
    // An I_s that is 0 as the constant it is: its specular term is compiled out.
    if (!compiledInBit(SPECULAR_INTENSITY_LIGHTS, i)) compiledInLights[i].specular = vec3(0.0);
  }
}

#define lightCount LIGHT_COUNT
#define lights compiledInLights
#endif
