# lab/: the measurements of the virtual lab and field tests (pile angle, penetrometer firmness) and their
# comparison with the source paper's tables. Depends on dem for particle data and on calibration for its CSV reader.
rollsim_library(rollsim_lab DIRS . DEPS rollsim_dem rollsim_calibration Eigen3::Eigen fmt::fmt)
