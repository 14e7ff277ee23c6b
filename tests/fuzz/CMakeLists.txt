# libFuzzer targets (tools/fuzz.sh builds them with clang into build-fuzz/, with ROLLSIM_FUZZ=ON and the
# whole build instrumented by -fsanitize=fuzzer-no-link,address,undefined). Never part of the normal build.
add_executable(scene_parser_fuzz scene_parser_fuzz.cpp)
target_link_libraries(scene_parser_fuzz PRIVATE rollsim_app)
add_executable(mesh_loader_fuzz mesh_loader_fuzz.cpp)
target_link_libraries(mesh_loader_fuzz PRIVATE rollsim_dem)
foreach(target scene_parser_fuzz mesh_loader_fuzz)
  target_compile_options(${target} PRIVATE -fsanitize=fuzzer)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
endforeach()
