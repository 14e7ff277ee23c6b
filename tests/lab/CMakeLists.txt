rollsim_test_folder(lab_tests DEPS rollsim_lab)
