rollsim_test_folder(app_tests DEPS rollsim_app)
# The command-line tests run the real executable.
if(TARGET app_tests)
  add_dependencies(app_tests rollsim)
endif()
