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
    add_executable(${target} ${target}.cpp)
    target_compile_options(${target} PRIVATE -fsanitize=fuzzer)
    target_link_options(${target} PRIVATE -fsanitize=fuzzer)
  else()
    add_executable(${target}_replay ${target}.cpp replay_main.cpp)
    set(target ${target}_replay)
  endif()
  string(REGEX REPLACE "_replay$" "" source_name ${target})
  target_link_libraries(${target} PRIVATE ${${source_name}_DEPS})
  rollsim_warnings(${target})
  if(NOT ROLLSIM_FUZZ)
    add_test(NAME FuzzCorpus.${source_name} COMMAND ${target} ${${source_name}_CORPUS})
    set_tests_properties(FuzzCorpus.${source_name} PROPERTIES LABELS fast)
  endif()
endforeach()
