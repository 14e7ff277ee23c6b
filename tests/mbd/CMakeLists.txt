rollsim_test_folder(mbd_tests DEPS rollsim_mbd)
