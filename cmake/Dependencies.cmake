# Every dependency is a Debian 12 package; tools/setup.sh installs them.
find_package(OpenMP REQUIRED COMPONENTS CXX)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(HDF5 REQUIRED COMPONENTS C CXX)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Boost 1.74 REQUIRED)
find_package(spdlog REQUIRED)
find_package(fmt REQUIRED)
find_package(assimp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)

# Bullet: the double-precision build only. Mixing it with the float build links and then gives
# silently wrong answers, so the libraries are named one by one (the config file's list also names
# BulletInverseDynamics, which needs libbullet-extras-dev and which we do not use).
find_package(Bullet CONFIG REQUIRED CONFIGS BulletConfig-float64.cmake)
add_library(rollsim_bullet INTERFACE)
target_include_directories(rollsim_bullet SYSTEM INTERFACE ${BULLET_ROOT_DIR}/${BULLET_INCLUDE_DIR})
target_compile_definitions(rollsim_bullet INTERFACE BT_USE_DOUBLE_PRECISION)
target_link_directories(rollsim_bullet INTERFACE ${BULLET_ROOT_DIR}/${BULLET_LIBRARY_DIRS})
target_link_libraries(rollsim_bullet INTERFACE BulletDynamics-float64 BulletCollision-float64 LinearMath-float64)

if(ROLLSIM_BUILD_TESTS)
  find_package(GTest REQUIRED)
  include(GoogleTest)
endif()

# One library per source folder. Sources are globbed (CONFIGURE_DEPENDS) so that adding a file to a
# folder is all it takes; a folder with no sources yet becomes an interface library.
function(rollsim_library name)
  cmake_parse_arguments(ARG "" "" "DIRS;DEPS" ${ARGN})
  set(sources "")
  foreach(dir IN LISTS ARG_DIRS)
    file(GLOB found CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/*.cpp)
    list(APPEND sources ${found})
  endforeach()
  if(sources)
    add_library(${name} STATIC ${sources})
    target_include_directories(${name} PUBLIC ${ROLLSIM_INCLUDE_ROOT} ${CMAKE_BINARY_DIR}/generated)
    target_link_libraries(${name} PUBLIC ${ARG_DEPS})
    rollsim_warnings(${name})
  else()
    add_library(${name} INTERFACE)
    target_include_directories(${name} INTERFACE ${ROLLSIM_INCLUDE_ROOT} ${CMAKE_BINARY_DIR}/generated)
    target_link_libraries(${name} INTERFACE ${ARG_DEPS})
  endif()
endfunction()

# One GoogleTest executable per test folder (tests/<lib>/*_test.cpp), each test registered with ctest.
function(rollsim_test_folder name)
  cmake_parse_arguments(ARG "" "" "DEPS" ${ARGN})
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
  if(NOT sources)
    return()
  endif()
  add_executable(${name} ${sources})
  target_link_libraries(${name} PRIVATE ${ARG_DEPS} GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    ROLLSIM_SOURCE_DIR="${CMAKE_SOURCE_DIR}" ROLLSIM_BINARY_DIR="${CMAKE_BINARY_DIR}")
  rollsim_warnings(${name})
  # the tests named in ROLLSIM_SLOW_TESTS (tests/CMakeLists.txt) labelled slow, the others fast
  string(JOIN ":" slow_filter ${ROLLSIM_SLOW_TESTS})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 TEST_FILTER "-${slow_filter}"
                       PROPERTIES ENVIRONMENT "OMP_NUM_THREADS=2" LABELS fast)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 TEST_FILTER "${slow_filter}"
                       PROPERTIES ENVIRONMENT "OMP_NUM_THREADS=2" LABELS slow)
endfunction()
