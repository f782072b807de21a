# The source files of the layers that the desktop build (src/CMakeLists.txt) and the web edition
# (web/CMakeLists.txt) both compile: one list for each, relative to src/, read by both. A file
# added here is built by both; a file one build alone compiles is added by that build.
set(PHONG_UTIL_SOURCES
  util/files.cpp util/memory.cpp util/paths.cpp util/text.cpp util/source_text.cpp)
set(PHONG_SCENE_SOURCES
  scene/scene.cpp
  scene/lighting_model.cpp
  scene/scene_json.cpp
  scene/scene_validate.cpp
  scene/parameter_ranges.cpp
  scene/scene_write.cpp
  scene/strict_json.cpp
  scene/scene_overrides.cpp
  scene/animation.cpp
  scene/default_view.cpp
  scene/lesson.cpp
  scene/variants.cpp
  scene/code_excerpt.cpp)
# Without the decoder: libspng and libjpeg-turbo on the desktop, stb_image on the web.
set(PHONG_IMAGE_SOURCES
  image/image.cpp image/image_format.cpp image/image_diff.cpp image/grid_layout.cpp)
set(PHONG_GLTF_SOURCES
  gltf/gltf_loader.cpp
  gltf/gltf_document_shape.cpp
  gltf/gltf_not_drawn.cpp
  gltf/gltf_prescan.cpp
  gltf/gltf_validate.cpp
  gltf/gltf_validate_nodes.cpp
  gltf/gltf_accessors.cpp
  gltf/gltf_scene_walk.cpp
  gltf/gltf_images.cpp
  gltf/gltf_lights.cpp
  gltf/gltf_element_names.cpp
  gltf/mipmaps.cpp)
set(PHONG_SHADING_SOURCES
  shading/phong_reference.cpp shading/false_colour.cpp shading/difference_map.cpp)
set(PHONG_TEXT_SOURCES text/ui_font.cpp text/burned_text.cpp text/code_view.cpp)
set(PHONG_LOAD_SOURCES load/load_input.cpp load/model_lights.cpp)
set(PHONG_GLSL_SOURCES glsl/glsl_tokens.cpp glsl/glsl_pattern.cpp glsl/mistake_catalogue.cpp)
set(PHONG_GL_SOURCES gl/gl.cpp gl/framebuffer.cpp gl/read_pixels.cpp gl/static_buffer.cpp)
set(PHONG_RENDER_SOURCES
  render/shader_program.cpp render/gpu_model.cpp render/phong_uniforms.cpp render/renderer.cpp)
set(PHONG_SLIDE_SOURCES slide/slide.cpp slide/slide_layout.cpp slide/lesson_slides.cpp)
# The viewer's parts with no window, no ImGui and no watcher: its state, keyboard, commands and
# scene view (the web edition drives them from a page).
set(PHONG_VIEWER_CORE_SOURCES
  viewer/camera_control.cpp
  viewer/commands.cpp
  viewer/key_bindings.cpp
  viewer/scene_edit.cpp
  viewer/viewer_state.cpp
  viewer/scene_history.cpp
  viewer/gizmo_geometry.cpp
  viewer/view_regions.cpp
  viewer/frame_capture.cpp
  viewer/scene_view.cpp
  viewer/document.cpp
  viewer/viewer_options.cpp)
