rollsim_test_folder(dem_tests DEPS rollsim_dem)

# ThreadSanitizer runs (tools/sanitize.sh tsan) need only the tests that drive the OpenMP loops on several
# threads: a small executable, so that the TSan build does not compile the whole folder.
if(ROLLSIM_SANITIZE STREQUAL "thread")
  add_executable(dem_thread_tests conservation_test.cpp checkpoint_continuation_test.cpp)
  target_link_libraries(dem_thread_tests PRIVATE rollsim_dem GTest::gtest_main)
  target_compile_definitions(dem_thread_tests PRIVATE
    ROLLSIM_SOURCE_DIR="${CMAKE_SOURCE_DIR}" ROLLSIM_BINARY_DIR="${CMAKE_BINARY_DIR}")
endif()
