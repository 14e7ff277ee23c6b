# The fuzz targets: each is one LLVMFuzzerTestOneInput. Two builds of them:
# - ROLLSIM_FUZZ=ON (tools/fuzz.sh, clang into build-fuzz/, the whole build instrumented by
#   -fsanitize=fuzzer-no-link,address,undefined): libFuzzer executables that fuzz from the committed corpora;
# - the normal build with tests (CI): the same sources with replay_main.cpp as their main, and a test per target
#   that replays its committed corpus, so every target is compiled and linked on every change (a source list
#   kept by hand here once stopped linking unnoticed) and the corpus keeps passing.
# The scene parser's target links rollsim_app, as the executable does, so no list of its sources is kept here.
set(ROLLSIM_FUZZ_TARGETS scene_parser_fuzz mesh_loader_fuzz)
set(scene_parser_fuzz_DEPS rollsim_app)
set(scene_parser_fuzz_CORPUS ${CMAKE_SOURCE_DIR}/tests/hostile/scenes)
set(mesh_loader_fuzz_DEPS rollsim_dem)
set(mesh_loader_fuzz_CORPUS ${CMAKE_SOURCE_DIR}/tests/hostile/meshes)

foreach(target ${ROLLSIM_FUZZ_TARGETS})
  if(ROLLSIM_FUZZ)
    set(exe ${target})
    add_executable(${exe} ${target}.cpp)
    target_compile_options(${exe} PRIVATE -fsanitize=fuzzer)
    target_link_options(${exe} PRIVATE -fsanitize=fuzzer)
  else()
    set(exe ${target}_replay)
    add_executable(${exe} ${target}.cpp replay_main.cpp)
    add_test(NAME FuzzCorpus.${target} COMMAND ${exe} ${${target}_CORPUS})
    set_tests_properties(FuzzCorpus.${target} PROPERTIES LABELS fast)
  endif()
  target_link_libraries(${exe} PRIVATE ${${target}_DEPS})
  rollsim_warnings(${exe})
endforeach()
