// The lights and camera a glTF file brings (KHR_lights_punctual, cameras, as Blender exports
// them), mapped to the demo's Phong parameters. docs/lighting.md, "Lights from glTF files", gives
// the reasoning and the limits:
//
//   point, spot   Il = Is = color; C = (1, 0, 1/I) with I in candela: f_att = I / (I + d²),
//                 the inverse-square law where d² ≫ I, and Il itself (not infinity) at the light
//   directional   Il = Is = color · min(1, E / 1 lux)
//   spot          ε = outerConeAngle; n fitted so that s(θ) follows glTF's smooth edge between
//                 innerConeAngle and outerConeAngle (n = 0 for a hard edge, inner = outer)
//   range         not mapped (Phong's f_att has no cut-off): a warning naming the light
//   intensity 0   the light is off (enabled: false)
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "gltf/model_data.h"
#include "scene/scene.h"

namespace phong {

// Every light of the model, in file order; what cannot be mapped is a warning naming the light,
// appended to `warnings`.
std::vector<Light> phongLightsFromModel(const ModelData& model, std::vector<std::string>& warnings);

// The camera of glTF cameras[camera_index] (-1: the first perspective camera), looking along its
// −Z at the model; nullopt when the model has none. Throws phong::Error(path, ...) when
// camera_index names none, or an orthographic one.
std::optional<Camera> cameraFromModel(const ModelData& model, int camera_index,
                                      const std::string& path);

// glTF's spot falloff, clamp((cosθ − cos outer) / (cos inner − cos outer), 0, 1)², and the n
// whose Phong falloff ((cosθ − cos ε) / (1 − cos ε))^n, with ε = outer, is closest to it over the
// cone (least squares in θ).
float gltfSpotFalloff(float theta, float inner, float outer);
float fittedSpotExponent(float inner, float outer);

}  // namespace phong
