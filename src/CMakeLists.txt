# One target per module. core/hal/sensors/control are the hardware-shared libraries: they must
# never link or include MuJoCo or GL (tests/arch checks the built archives and link graph).
omniumi_library(omniumi_core
  SOURCES core/rotation.cc core/rng.cc core/status.cc core/parallel.cc core/atomic_file.cc
  DEPS Eigen3::Eigen)

omniumi_library(omniumi_hal
  SOURCES hal/clock.cc hal/replay.cc
  DEPS omniumi_core)

omniumi_library(omniumi_sensors
  SOURCES sensors/low_pass_filter.cc sensors/wrench.cc sensors/wrench_monitor.cc sensors/gripper_monitor.cc sensors/grasp_force.cc sensors/tactile.cc
          sensors/tactile_image.cc sensors/observation.cc sensors/fisheye.cc
          sensors/depth_camera.cc sensors/depth_perception.cc
  DEPS omniumi_core omniumi::opencv_core omniumi::opencv_imgproc
  PRIVATE_DEPS omniumi::opencv_calib3d)

omniumi_library(omniumi_control
  SOURCES control/robot_model.cc control/kinematics.cc control/joint_impedance.cc
          control/gripper_position.cc control/gain_checks.cc control/ik.cc
          control/virtual_target.cc control/hybrid_impedance.cc control/cartesian_impedance.cc
          control/admittance.cc control/bilateral_gripper.cc control/execution.cc
  DEPS omniumi_core omniumi_hal omniumi_sensors Eigen3::Eigen
  PRIVATE_DEPS omniumi_urdfdom)

# The robot's runtime: the composition of hal devices, the sensing pipeline, the arm and gripper
# stacks and the policy executor, MuJoCo- and GL-free like the libraries it composes.
omniumi_library(omniumi_runtime
  SOURCES runtime/scheduler.cc runtime/sensing.cc runtime/arm_stack.cc runtime/chain_pose.cc
          runtime/observer.cc
          runtime/gripper_stack.cc
          runtime/executor.cc runtime/control_log.cc runtime/replay.cc
  DEPS omniumi_core omniumi_hal omniumi_sensors omniumi_control
  PRIVATE_DEPS nlohmann_json::nlohmann_json)

omniumi_library(omniumi_sim
  SOURCES sim/mujoco_errors.cc sim/model.cc sim/loop.cc sim/mujoco_hal.cc sim/scene.cc
          sim/scene_config.cc sim/twin.cc sim/sensor_models.cc
          sim/ft_calibration.cc sim/sensing.cc sim/tactile_fit.cc sim/gl_context.cc
          sim/renderer.cc sim/cameras.cc sim/camera_rig.cc sim/video.cc sim/render_state.cc sim/physics_state.cc sim/film.cc sim/gains.cc sim/twin_params.cc sim/contacts.cc sim/pose.cc
          sim/step_rate.cc sim/scene_run.cc
          sim/bilateral_rig.cc
  DEPS omniumi_core omniumi_hal omniumi_sensors omniumi_control omniumi_runtime mujoco::mujoco
  PRIVATE_DEPS yaml-cpp omniumi::opencv_videoio ${CMAKE_DL_LIBS})
target_compile_definitions(omniumi_sim PUBLIC OMNIUMI_SOURCE_DIR="${OMNIUMI_ROOT}")

omniumi_library(omniumi_tasks
  SOURCES tasks/action.cc tasks/action_noise.cc tasks/task.cc tasks/metrics.cc tasks/ink.cc tasks/bottle_task.cc tasks/cup_task.cc tasks/whiteboard_task.cc
          tasks/ref_policies.cc tasks/policy_kit.cc tasks/bottle_policy.cc tasks/whiteboard_policy.cc
          tasks/cup_policy.cc tasks/demo_stats.cc
          tasks/registry.cc tasks/episode_perf.cc
  DEPS omniumi_sim
  PRIVATE_DEPS yaml-cpp)

# Learned policies: the observation/action spec, the policy-server protocol and its client.
omniumi_library(omniumi_policy
  SOURCES policy/wire.cc policy/observation.cc policy/protocol.cc policy/remote_policy.cc
          policy/checkpoint_server.cc policy/episode_setup.cc
  DEPS omniumi_tasks nlohmann_json::nlohmann_json
  PRIVATE_DEPS cppzmq msgpackc-cxx)
target_compile_definitions(omniumi_policy PRIVATE MSGPACK_NO_BOOST)

# The HDF5 layer and the control stacks' log in it: MuJoCo-free, so a robot program (and the
# runtime's replay test) reads recorded episodes with no simulator linked.
omniumi_library(omniumi_datalog
  SOURCES data/hdf5.cc data/control_log_io.cc
  DEPS omniumi_runtime HDF5::HDF5)

# Datasets: robomimic HDF5 recording and the replay of raw device logs (libhdf5).
omniumi_library(omniumi_data
  SOURCES data/dataset.cc
  DEPS omniumi_datalog omniumi_policy omniumi_tasks HDF5::HDF5
  PRIVATE_DEPS nlohmann_json::nlohmann_json)

# The benchmark runner: suites, the worker pool, summaries and the gate; MPI when built with it.
omniumi_library(omniumi_bench
  SOURCES bench/suite.cc bench/stats.cc bench/runner.cc bench/report.cc bench/html_report.cc bench/sweep.cc
          bench/cluster.cc bench/run_dir.cc bench/bench_run.cc
  DEPS omniumi_tasks omniumi_policy nlohmann_json::nlohmann_json
  PRIVATE_DEPS yaml-cpp)
if(OMNIUMI_WITH_MPI)
  target_link_libraries(omniumi_bench PRIVATE MPI::MPI_CXX)
  target_compile_definitions(omniumi_bench PRIVATE OMNIUMI_WITH_MPI=1)
endif()

# Gain tuning: problems, the built-in evaluators and the NLopt driver.
omniumi_library(omniumi_tune
  SOURCES tune/problem.cc tune/evaluators.cc tune/tuner.cc
  DEPS omniumi_tasks
  PRIVATE_DEPS yaml-cpp ${OMNIUMI_NLOPT})

# Demonstration quality: operator models, the handheld eraser demonstrations, signal distances.
omniumi_library(omniumi_demo
  SOURCES demo/signal_distance.cc demo/demonstration.cc demo/study.cc
  DEPS omniumi_sim nlohmann_json::nlohmann_json)

# Fitting the twin to a device: the excitation protocols, protocol logs and the calibration.
omniumi_library(omniumi_calib
  SOURCES calib/protocol.cc calib/calibrate.cc calib/covariance.cc
  DEPS omniumi_sim omniumi_data omniumi_tune
  PRIVATE_DEPS yaml-cpp)

omniumi_library(omniumi_app
  SOURCES apps/cli.cc apps/files.cc apps/render_cmds.cc apps/task_cmds.cc apps/bench_cmds.cc
          apps/data_cmds.cc apps/tune_cmds.cc apps/demo_cmds.cc apps/calib_cmds.cc apps/run_cmds.cc
          apps/tool_cmds.cc
  DEPS omniumi_sim omniumi_tasks omniumi_bench omniumi_data omniumi_tune omniumi_demo omniumi_calib
  PRIVATE_DEPS CLI11::CLI11 nlohmann_json::nlohmann_json omniumi::opencv_imgcodecs)
target_compile_definitions(omniumi_app PRIVATE OMNIUMI_VERSION="${PROJECT_VERSION}")

add_executable(omniumi apps/main.cc)
target_link_libraries(omniumi PRIVATE omniumi_app)
omniumi_warnings(omniumi)

if(OMNIUMI_WITH_PYTHON)
  pybind11_add_module(omniumi_python python/module.cc)
  set_target_properties(omniumi_python PROPERTIES OUTPUT_NAME omniumi
                        LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/python)
  target_link_libraries(omniumi_python PRIVATE omniumi_policy)
  omniumi_warnings(omniumi_python)
endif()
