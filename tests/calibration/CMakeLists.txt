rollsim_test_folder(calibration_tests DEPS rollsim_calibration)
# ctest -L calibration runs this folder's tests alone.
set_property(DIRECTORY PROPERTY LABELS calibration)
