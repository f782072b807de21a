# libFuzzer targets (scripts/fuzz.sh builds and runs them; ctest does not). Needs clang; the
# libraries they link are built with -fsanitize=fuzzer-no-link,address,undefined by the script.
foreach(target scene gltf image compare)
  add_executable(fuzz_${target} fuzz_${target}.cpp)
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_compile_options(fuzz_${target} PRIVATE -fsanitize=fuzzer,address,undefined)
endforeach()
target_link_libraries(fuzz_scene PRIVATE phong_scene)
target_link_libraries(fuzz_gltf PRIVATE phong_assets)
target_link_libraries(fuzz_image PRIVATE phong_assets)
target_link_libraries(fuzz_compare PRIVATE phong_assets)
