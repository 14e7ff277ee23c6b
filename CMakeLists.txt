# rollsim: DEM of tilled clay soil coupled to Bullet rigid-body dynamics of seedbed finishing rollers.
cmake_minimum_required(VERSION 3.25)
project(rollsim VERSION 0.1.0 LANGUAGES C CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(ROLLSIM_NATIVE "Tune for the build machine's CPU (-march=native)" ON)
option(ROLLSIM_BUILD_TESTS "Build the GoogleTest suite" ON)
option(ROLLSIM_FUZZ "Build the libFuzzer targets of tests/fuzz (clang only; tools/fuzz.sh)" OFF)
set(ROLLSIM_SANITIZE "" CACHE STRING "Sanitizers to build with: address,undefined or thread (empty: none)")

include(cmake/Dependencies.cmake)

# Warnings for our own code only (targets call rollsim_warnings()).
function(rollsim_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion)
endfunction()

# sqrt and friends without errno: lets the compiler emit the bare instruction in the force loop
# (IEEE results are unchanged; we never read errno).
add_compile_options(-fno-math-errno)
# No floating-point operation traps here (rollsim never enables FP exceptions): this lets the vectoriser turn the
# batched contact lanes' branches (a division or square root on one side) into selects on AVX2, which has no masked
# forms of them; without it GCC 12 left every lane loop of dem/contact/hertz_mindlin_batch.h scalar on AVX2 (IEEE
# results are unchanged: only the assumption that an operation may trap is dropped).
add_compile_options(-fno-trapping-math)
set(ROLLSIM_ARCH "" CACHE STRING
    "With ROLLSIM_NATIVE=OFF: the instruction set to build for (-march=), e.g. x86-64-v3 (AVX2) or x86-64-v4 (AVX-512)")
if(ROLLSIM_NATIVE)
  add_compile_options($<$<CONFIG:Release,RelWithDebInfo>:-march=native>)
elseif(ROLLSIM_ARCH)
  add_compile_options(-march=${ROLLSIM_ARCH})
endif()
if(ROLLSIM_SANITIZE)
  add_compile_options(-fsanitize=${ROLLSIM_SANITIZE} -fno-omit-frame-pointer -g)
  add_link_options(-fsanitize=${ROLLSIM_SANITIZE})
endif()

# The project root is the include root: #include "dem/model.h".
set(ROLLSIM_INCLUDE_ROOT ${CMAKE_CURRENT_SOURCE_DIR})
configure_file(cmake/version.h.in ${CMAKE_CURRENT_BINARY_DIR}/generated/rollsim_version.h @ONLY)

add_subdirectory(support)
add_subdirectory(dem)
add_subdirectory(mbd)
add_subdirectory(coupling)
add_subdirectory(calibration)
add_subdirectory(lab)
add_subdirectory(discrepancy)
add_subdirectory(app)

if(ROLLSIM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(ROLLSIM_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
