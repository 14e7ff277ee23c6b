# mbd/: rigid-body dynamics of the machine with Bullet (double precision). Depends on no other rollsim library.
rollsim_library(rollsim_mbd DIRS . DEPS rollsim_bullet Eigen3::Eigen assimp::assimp spdlog::spdlog)
