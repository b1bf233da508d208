# trajectories: reference signals, the task-space circle, two-link inverse kinematics.
lpctl_add_library(trajectories trajectories PUBLIC_LINK Eigen3::Eigen)
