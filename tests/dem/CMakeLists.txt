rollsim_test_folder(dem_tests DEPS rollsim_dem)
