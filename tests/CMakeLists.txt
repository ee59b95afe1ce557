# Tests mirror src/: tests/<module>/<name>_test.cc. Labels: "unit" (no MuJoCo, fast) and
# "integration" (MuJoCo scenes, the CLI, the built archives).
# Third-party URDFs (unmodified copies of ../shared/fixtures, licences in SOURCES.md) so that a
# clone is self-contained.
set(OMNIUMI_FIXTURES_DIR "${CMAKE_CURRENT_SOURCE_DIR}/fixtures")

omniumi_test(core_test SOURCES core/rotation_test.cc core/rng_test.cc core/status_test.cc
                       core/parallel_test.cc core/atomic_file_test.cc
             DEPS omniumi_core LABEL unit)
omniumi_test(sensors_test SOURCES sensors/low_pass_filter_test.cc sensors/wrench_test.cc
                          sensors/wrench_monitor_test.cc sensors/gripper_monitor_test.cc
                          sensors/observation_test.cc
                          sensors/tactile_test.cc sensors/fisheye_test.cc
                          sensors/depth_camera_test.cc sensors/depth_perception_test.cc
                          common/alloc_counter.cc
             DEPS omniumi_sensors omniumi::opencv_calib3d LABEL unit)
target_include_directories(sensors_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
omniumi_test(control_test
             SOURCES control/robot_model_test.cc control/kinematics_test.cc
                     control/joint_impedance_test.cc control/gripper_position_test.cc
                     control/control_laws_test.cc common/alloc_counter.cc
             DEPS omniumi_control omniumi_urdfdom LABEL unit)
target_include_directories(control_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(control_test PRIVATE
  OMNIUMI_FIXTURES_DIR="${OMNIUMI_FIXTURES_DIR}" OMNIUMI_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
omniumi_test(hal_test SOURCES hal/clock_test.cc hal/replay_test.cc DEPS omniumi_hal LABEL unit)
omniumi_test(runtime_test
             SOURCES runtime/scheduler_test.cc runtime/sensing_test.cc runtime/arm_stack_test.cc
                     runtime/gripper_stack_test.cc runtime/executor_test.cc runtime/observer_test.cc
                     runtime/chain_pose_test.cc
             DEPS omniumi_runtime omniumi_urdfdom LABEL unit)
target_include_directories(runtime_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(runtime_test PRIVATE OMNIUMI_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
omniumi_test(sim_test
             SOURCES sim/mujoco_errors_test.cc sim/model_test.cc sim/loop_test.cc
                     sim/arm_model_test.cc sim/twin_test.cc sim/scene_config_test.cc
                     sim/control_sim_test.cc sim/sensing_sim_test.cc sim/camera_test.cc
                     sim/gains_test.cc sim/twin_params_test.cc sim/film_test.cc sim/contacts_test.cc
                     sim/step_rate_test.cc sim/scene_run_test.cc
             DEPS omniumi_sim omniumi_urdfdom omniumi::opencv_imgcodecs LABEL integration)
target_compile_definitions(sim_test PRIVATE OMNIUMI_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_include_directories(sim_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
omniumi_test(gl_context_test SOURCES sim/gl_context_test.cc DEPS omniumi_sim LABEL integration
             NO_LEAK_CHECK)
omniumi_test(film_video_test SOURCES sim/film_video_test.cc DEPS omniumi_sim LABEL integration
             NO_LEAK_CHECK)
target_include_directories(gl_context_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_include_directories(film_video_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
omniumi_test(tasks_unit_test SOURCES tasks/metrics_test.cc tasks/ink_test.cc tasks/action_noise_test.cc
             tasks/ref_policies_test.cc tasks/policy_kit_test.cc DEPS omniumi_tasks
             LABEL unit)
omniumi_test(tasks_test SOURCES tasks/task_test.cc tasks/device_fault_test.cc tasks/demo_stats_test.cc
             DEPS omniumi_tasks
             LABEL integration)

omniumi_test(bench_unit_test SOURCES bench/stats_test.cc bench/report_test.cc
                             bench/html_report_test.cc bench/sweep_test.cc bench/run_dir_test.cc
             DEPS omniumi_bench LABEL unit)
target_include_directories(bench_unit_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
omniumi_test(bench_test SOURCES bench/suite_test.cc bench/bench_run_test.cc DEPS omniumi_bench
             LABEL integration)
target_include_directories(bench_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})

omniumi_test(tune_test SOURCES tune/tune_test.cc DEPS omniumi_tune LABEL integration)
if(NOT OMNIUMI_SANITIZE)
  omniumi_test(tune_whiteboard_test SOURCES tune/tune_whiteboard_test.cc DEPS omniumi_tune
               LABEL integration)
endif()

omniumi_test(demo_unit_test SOURCES demo/signal_distance_test.cc DEPS omniumi_demo LABEL unit)
omniumi_test(demo_test SOURCES demo/demo_quality_test.cc DEPS omniumi_demo LABEL integration)

omniumi_test(policy_test SOURCES policy/policy_test.cc DEPS omniumi_policy cppzmq
             LABEL integration)
target_compile_definitions(policy_test PRIVATE MSGPACK_NO_BOOST)

omniumi_test(cli_test SOURCES apps/cli_test.cc apps/kinematics_cli_test.cc apps/render_cli_test.cc
                      apps/task_cli_test.cc apps/bench_cli_test.cc apps/tune_cli_test.cc
                      apps/demo_cli_test.cc apps/calib_cli_test.cc
             DEPS omniumi_app omniumi_urdfdom nlohmann_json::nlohmann_json
                  omniumi::opencv_imgcodecs omniumi::opencv_videoio LABEL integration)
target_include_directories(cli_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(cli_test PRIVATE OMNIUMI_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# The hardware-shared libraries must not use MuJoCo or GL: no such undefined symbols in the
# archives, no such headers in the compilers' dependency files, no such link dependencies.
set(nm_tool ${CMAKE_NM})
foreach(mod core hal sensors control runtime datalog)
  add_test(NAME arch.mujoco_free.${mod}
    COMMAND ${CMAKE_COMMAND} -DNM=${nm_tool} -DLIB=$<TARGET_FILE:omniumi_${mod}>
            -DOBJDIR=${PROJECT_BINARY_DIR}/src/CMakeFiles/omniumi_${mod}.dir
            "-DLINKS=$<TARGET_PROPERTY:omniumi_${mod},LINK_LIBRARIES>"
            -P ${CMAKE_CURRENT_SOURCE_DIR}/arch/check_mujoco_free.cmake)
  set_tests_properties(arch.mujoco_free.${mod} PROPERTIES LABELS integration)
endforeach()
# Positive control: the same check must reject omniumi_sim, or it could never fail.
add_test(NAME arch.mujoco_free.detects_sim
  COMMAND ${CMAKE_COMMAND} -DNM=${nm_tool} -DLIB=$<TARGET_FILE:omniumi_sim>
          -DOBJDIR=${PROJECT_BINARY_DIR}/src/CMakeFiles/omniumi_sim.dir
          "-DLINKS=$<TARGET_PROPERTY:omniumi_sim,LINK_LIBRARIES>"
          -P ${CMAKE_CURRENT_SOURCE_DIR}/arch/check_mujoco_free.cmake)
set_tests_properties(arch.mujoco_free.detects_sim PROPERTIES LABELS integration WILL_FAIL TRUE)

# The libFuzzer harnesses (fuzz/, scripts/fuzz) with a replay main(): every seed and every kept
# crash input, under this build's compiler and sanitizers.
set(OMNIUMI_FUZZ_DIR ${PROJECT_SOURCE_DIR}/fuzz)
include(${OMNIUMI_FUZZ_DIR}/harnesses.cmake)
foreach(t IN LISTS OMNIUMI_FUZZ_TARGETS)
  add_executable(fuzz_replay_${t} ${OMNIUMI_FUZZ_DIR}/${t}_fuzz.cc ${OMNIUMI_FUZZ_DIR}/fuzz_replay.cc)
  target_link_libraries(fuzz_replay_${t} PRIVATE ${OMNIUMI_FUZZ_${t}_LIBS})
  target_compile_definitions(fuzz_replay_${t} PRIVATE MSGPACK_NO_BOOST)
  omniumi_warnings(fuzz_replay_${t})
  set_target_properties(fuzz_replay_${t} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tests)
  add_test(NAME fuzz.replay.${t}
           COMMAND fuzz_replay_${t} ${OMNIUMI_FUZZ_DIR}/corpus/${t} ${OMNIUMI_FUZZ_DIR}/regressions/${t})
  set_tests_properties(fuzz.replay.${t} PROPERTIES LABELS unit PASS_REGULAR_EXPRESSION "inputs ok"
                       ENVIRONMENT "OMNIUMI_DATA_DIR=${PROJECT_SOURCE_DIR}")
  # Inputs that crash a third-party library under ASan (fuzz/known/TARGET/README): replayed
  # by the plain build only, where they must end in a one-line error like any other.
  if(NOT OMNIUMI_SANITIZE AND EXISTS ${OMNIUMI_FUZZ_DIR}/known/${t})
    add_test(NAME fuzz.replay_known.${t} COMMAND fuzz_replay_${t} ${OMNIUMI_FUZZ_DIR}/known/${t})
    set_tests_properties(fuzz.replay_known.${t} PROPERTIES LABELS unit
                         PASS_REGULAR_EXPRESSION "inputs ok"
                         ENVIRONMENT "OMNIUMI_DATA_DIR=${PROJECT_SOURCE_DIR}")
  endif()
  if(OMNIUMI_SANITIZE AND DEFINED OMNIUMI_FUZZ_${t}_ASAN_OPTIONS)
    set_tests_properties(fuzz.replay.${t} PROPERTIES ENVIRONMENT_MODIFICATION
                         "ASAN_OPTIONS=string_append::${OMNIUMI_FUZZ_${t}_ASAN_OPTIONS}")
  endif()
endforeach()

# The benchmark runner across processes: killed and resumed; under mpirun.
add_test(NAME bench.resume_after_kill
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/apps/bench_resume_test.sh $<TARGET_FILE:omniumi>
          ${CMAKE_CURRENT_SOURCE_DIR}/fixtures/suites/cups_small.yaml ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(bench.resume_after_kill PROPERTIES LABELS integration
  ENVIRONMENT "OMNIUMI_DATA_DIR=${PROJECT_SOURCE_DIR}" PASS_REGULAR_EXPRESSION "resume: ok")
add_test(NAME bench.random_kills
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/apps/bench_random_kill_test.py
          $<TARGET_FILE:omniumi> ${CMAKE_CURRENT_SOURCE_DIR}/fixtures/suites/cups_small.yaml
          ${CMAKE_CURRENT_BINARY_DIR} --kills 10 --seed 1 --episodes 2)
set_tests_properties(bench.random_kills PROPERTIES LABELS integration
  ENVIRONMENT "OMNIUMI_DATA_DIR=${PROJECT_SOURCE_DIR}" PASS_REGULAR_EXPRESSION "random kills: ok")
if(OMNIUMI_WITH_MPI)
  add_test(NAME bench.mpirun_2_ranks
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/apps/bench_mpi_test.sh ${MPIEXEC_EXECUTABLE}
            $<TARGET_FILE:omniumi> ${CMAKE_CURRENT_SOURCE_DIR}/fixtures/suites/cups_small.yaml
            ${CMAKE_CURRENT_BINARY_DIR})
  # OpenMPI's start-up allocations outlive MPI_Finalize: no leak check on this one.
  set_tests_properties(bench.mpirun_2_ranks PROPERTIES LABELS integration
    ENVIRONMENT "OMNIUMI_DATA_DIR=${PROJECT_SOURCE_DIR};ASAN_OPTIONS=detect_leaks=0:abort_on_error=1"
    PASS_REGULAR_EXPRESSION "mpi: ok")
endif()

# Policy servers over the protocol (scripts/policy_server.py, Debian's python3-zmq/-msgpack).
set(omniumi_py /usr/bin/python3)
add_test(NAME policy.server_killed_mid_episode
  COMMAND ${omniumi_py} ${CMAKE_CURRENT_SOURCE_DIR}/policy/server_test.py kill
          $<TARGET_FILE:omniumi> ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/policy_kill)
set_tests_properties(policy.server_killed_mid_episode PROPERTIES LABELS integration
  ENVIRONMENT "OMNIUMI_DATA_DIR=${PROJECT_SOURCE_DIR}" PASS_REGULAR_EXPRESSION "kill: ok")
# Datasets: record -> h5py, the zarr export, the replay of the raw log (no bindings needed).
add_test(NAME data.record_export_replay
  COMMAND ${omniumi_py} ${CMAKE_CURRENT_SOURCE_DIR}/data/dataset_test.py $<TARGET_FILE:omniumi>
          ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/datasets)
set_tests_properties(data.record_export_replay PROPERTIES LABELS integration
  ENVIRONMENT "OMNIUMI_DATA_DIR=${PROJECT_SOURCE_DIR}" PASS_REGULAR_EXPRESSION "datasets: ok")
# Under the sanitizers, LeakSanitizer's tracer crashes (signal 11, at exit, every time in the
# Debian 12 chroot) on `omniumi record --noise-pos ...` here: a crash of the sanitizer runtime,
# not a report. ASan and UBSan still check this test; the leak check of the same code paths runs
# in tasks_test and the record tests of cli_test.
if(OMNIUMI_SANITIZE)
  set_property(TEST data.record_export_replay APPEND PROPERTY ENVIRONMENT_MODIFICATION
               "ASAN_OPTIONS=set:detect_leaks=0:abort_on_error=1")
endif()
# Learned policies (src/learn/omniumi_learn on Debian's python3-torch): the unit tests through
# pytest, and record -> train -> serve -> run end to end. Python is the subject, not our C++: both
# tests are left out of the sanitizer build (they run no code of ours that it instruments).
# ctest runs them beside other tests: OpenMP threads that sleep rather than spin while they
# wait share the cores (a training step under contention: 29 samples/s spinning, 232 passive).
if(NOT OMNIUMI_SANITIZE)
  add_test(NAME learn.unit
    COMMAND ${omniumi_py} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/learn)
  set_tests_properties(learn.unit PROPERTIES LABELS unit
    ENVIRONMENT "PYTHONPATH=${PROJECT_SOURCE_DIR}/src/learn;PYTHONDONTWRITEBYTECODE=1;OMP_WAIT_POLICY=PASSIVE"
    PASS_REGULAR_EXPRESSION "[0-9]+ passed" FAIL_REGULAR_EXPRESSION "[0-9]+ (failed|error)")
  add_test(NAME learn.smoke
    COMMAND ${omniumi_py} ${CMAKE_CURRENT_SOURCE_DIR}/learn/smoke_test.py $<TARGET_FILE:omniumi>
            ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/learn_smoke)
  set_tests_properties(learn.smoke PROPERTIES LABELS integration TIMEOUT 300
    ENVIRONMENT "OMNIUMI_DATA_DIR=${PROJECT_SOURCE_DIR};PYTHONDONTWRITEBYTECODE=1;PYTHONPATH=${PROJECT_BINARY_DIR}/python;OMP_WAIT_POLICY=PASSIVE"
    PASS_REGULAR_EXPRESSION "learn.smoke: ok")
endif()
if(OMNIUMI_WITH_PYTHON)
  set(omniumi_pyenv "OMNIUMI_DATA_DIR=${PROJECT_SOURCE_DIR};PYTHONPATH=${PROJECT_BINARY_DIR}/python")
  add_test(NAME policy.server_same_outcome_as_builtin
    COMMAND ${omniumi_py} ${CMAKE_CURRENT_SOURCE_DIR}/policy/server_test.py same_outcome
            $<TARGET_FILE:omniumi> ${PROJECT_SOURCE_DIR})
  set_tests_properties(policy.server_same_outcome_as_builtin PROPERTIES LABELS integration
    ENVIRONMENT "${omniumi_pyenv}" PASS_REGULAR_EXPRESSION "same_outcome: ok")
  # The policy client against a server that misbehaves at random and is killed once
  # (scripts/soak; the 1000-episode run is its default).
  add_test(NAME policy.soak_smoke
    COMMAND ${omniumi_py} ${PROJECT_SOURCE_DIR}/scripts/soak --episodes 24 --kills 1
            --fault-rate 0.01 --threads 2 --omniumi $<TARGET_FILE:omniumi>
            --module-path ${PROJECT_BINARY_DIR}/python --out ${CMAKE_CURRENT_BINARY_DIR}/soak_smoke
            --replace)
  set_tests_properties(policy.soak_smoke PROPERTIES LABELS integration
    ENVIRONMENT "${omniumi_pyenv}" PASS_REGULAR_EXPRESSION "soak: ok" TIMEOUT 600)
  add_test(NAME python.env COMMAND ${omniumi_py} ${CMAKE_CURRENT_SOURCE_DIR}/python/env_test.py)
  set_tests_properties(python.env PROPERTIES LABELS integration
    ENVIRONMENT "${omniumi_pyenv}" PASS_REGULAR_EXPRESSION "python.env: ok")
endif()

# scripts/check_constants.py (what scripts/bench --constants runs on the training sweeps):
# passes on the sweep's choice, fails on another value, overlapping seeds or a missing row.
add_test(NAME bench.check_constants
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/bench/check_constants_test.py)
set_tests_properties(bench.check_constants PROPERTIES LABELS integration
  PASS_REGULAR_EXPRESSION "check_constants test: 6/6 cases hold")
# scripts/perf_table.py (what scripts/bench --perf-only prints) on real perf episode runs of one
# short episode, six ways.
add_test(NAME bench.perf_table
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/bench/perf_table_test.py
          $<TARGET_FILE:omniumi>)
set_tests_properties(bench.perf_table PROPERTIES LABELS integration
  PASS_REGULAR_EXPRESSION "perf_table test: 3/3 cases hold")

# report.html in headless Chromium (Debian's chromium + chromium-driver + python3-selenium):
# renders without console errors, holds summary.json's numbers, a failure video plays. The
# screenshot stays in test-artifacts/report.png. Skipped (77) where the browser is missing; not
# in the sanitizer build (the browser is the subject, not our code).
if(NOT OMNIUMI_SANITIZE)
  add_test(NAME bench.report_in_chromium
    COMMAND ${omniumi_py} ${CMAKE_CURRENT_SOURCE_DIR}/bench/report_browser_test.py
            $<TARGET_FILE:omniumi> ${CMAKE_CURRENT_SOURCE_DIR}/fixtures/suites/cups_small.yaml
            ${PROJECT_BINARY_DIR}/test-artifacts)
  set_tests_properties(bench.report_in_chromium PROPERTIES LABELS integration
    ENVIRONMENT "OMNIUMI_DATA_DIR=${PROJECT_SOURCE_DIR}" SKIP_RETURN_CODE 77
    PASS_REGULAR_EXPRESSION "report browser test: [0-9]+ rows checked, 0 problems")
endif()

# The runtime is the robot's code: an episode recorded in the twin (omniumi record) replays from
# its raw/ log through the runtime's stacks in an executable that links no MuJoCo, and every
# torque and current command comes out bit for bit.
omniumi_test(datalog_test SOURCES data/control_log_io_test.cc DEPS omniumi_datalog LABEL unit)
target_include_directories(datalog_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
omniumi_test_executable(runtime_replay_test SOURCES runtime/replay_test.cc
                        DEPS omniumi_datalog omniumi_runtime omniumi_urdfdom)
add_test(NAME runtime.record_control_log
  COMMAND omniumi record --task bottle_pick_place --policy ref-grasp-force --seed 800100
          --episodes 1 --no-rgb --no-depth --out ${CMAKE_CURRENT_BINARY_DIR}/control_log.hdf5)
set_tests_properties(runtime.record_control_log PROPERTIES LABELS integration
  ENVIRONMENT "OMNIUMI_DATA_DIR=${PROJECT_SOURCE_DIR}" FIXTURES_SETUP control_log)
add_test(NAME runtime.replay_reproduces_the_commands COMMAND runtime_replay_test)
set_tests_properties(runtime.replay_reproduces_the_commands PROPERTIES LABELS integration
  ENVIRONMENT "OMNIUMI_CONTROL_LOG=${CMAKE_CURRENT_BINARY_DIR}/control_log.hdf5"
  FIXTURES_REQUIRED control_log FAIL_REGULAR_EXPRESSION "SKIPPED")
# The same episode with encoder glitches and current spikes (20 events/s): the monitors reject
# readings, and the replay must judge every one as the recording did, in the control stacks and
# in the grasp-force estimate (a difference prints as a non-zero max |diff|).
add_test(NAME runtime.record_control_log_gripper_faults
  COMMAND omniumi record --task bottle_pick_place --policy ref-grasp-force --seed 800100
          --episodes 1 --no-rgb --no-depth --param gripper_fault_rate_hz=20
          --out ${CMAKE_CURRENT_BINARY_DIR}/control_log_faults.hdf5)
set_tests_properties(runtime.record_control_log_gripper_faults PROPERTIES LABELS integration
  ENVIRONMENT "OMNIUMI_DATA_DIR=${PROJECT_SOURCE_DIR}" FIXTURES_SETUP control_log_faults)
add_test(NAME runtime.replay_under_gripper_faults
  COMMAND omniumi replay --log ${CMAKE_CURRENT_BINARY_DIR}/control_log_faults.hdf5 --demo 0)
set_tests_properties(runtime.replay_under_gripper_faults PROPERTIES LABELS integration
  ENVIRONMENT "OMNIUMI_DATA_DIR=${PROJECT_SOURCE_DIR}" FIXTURES_REQUIRED control_log_faults
  FAIL_REGULAR_EXPRESSION "no control log;commands differ;max [|]diff[|] to the recording [1-9];grasp force [(]max [|]diff[|] [1-9]")
# The CLI calls no MuJoCo function itself (and the check does find them where they are).
add_test(NAME arch.apps_call_no_mujoco
  COMMAND ${CMAKE_COMMAND} -DDIR=${PROJECT_SOURCE_DIR}/src/apps
          -P ${CMAKE_CURRENT_SOURCE_DIR}/arch/check_no_mj_calls.cmake)
add_test(NAME arch.apps_call_no_mujoco.detects_sim
  COMMAND ${CMAKE_COMMAND} -DDIR=${PROJECT_SOURCE_DIR}/src/sim
          -P ${CMAKE_CURRENT_SOURCE_DIR}/arch/check_no_mj_calls.cmake)
set_tests_properties(arch.apps_call_no_mujoco PROPERTIES LABELS unit)
set_tests_properties(arch.apps_call_no_mujoco.detects_sim PROPERTIES LABELS unit WILL_FAIL TRUE)
add_test(NAME arch.mujoco_free.runtime_replay_test
  COMMAND ${CMAKE_COMMAND} -DNM=${nm_tool} -DLIB=$<TARGET_FILE:runtime_replay_test>
          -DOBJDIR=${PROJECT_BINARY_DIR}/tests/CMakeFiles/runtime_replay_test.dir
          "-DLINKS=$<TARGET_PROPERTY:runtime_replay_test,LINK_LIBRARIES>"
          -P ${CMAKE_CURRENT_SOURCE_DIR}/arch/check_mujoco_free.cmake)
set_tests_properties(arch.mujoco_free.runtime_replay_test PROPERTIES LABELS integration)

# The CLI binary itself: help, version, and exit code 2 on a bad flag.
add_test(NAME cli.binary.version COMMAND omniumi --version)
set_tests_properties(cli.binary.version PROPERTIES LABELS integration
  PASS_REGULAR_EXPRESSION "omniumi [0-9.]+ \\(MuJoCo 2\\.2\\.")
add_test(NAME cli.binary.bad_flag_exit_2 COMMAND ${CMAKE_COMMAND}
  -DBIN=$<TARGET_FILE:omniumi> -P ${CMAKE_CURRENT_SOURCE_DIR}/apps/expect_exit_2.cmake)
set_tests_properties(cli.binary.bad_flag_exit_2 PROPERTIES LABELS integration)
add_test(NAME cli.binary.arm_home_5s COMMAND omniumi run --scene arm_home --seconds 5)
set_tests_properties(cli.binary.arm_home_5s PROPERTIES LABELS integration
  ENVIRONMENT "OMNIUMI_DATA_DIR=${PROJECT_SOURCE_DIR}"
  PASS_REGULAR_EXPRESSION "real-time factor [0-9.]+x.*MuJoCo warnings: 0")

omniumi_test(calib_test SOURCES calib/protocol_test.cc calib/calibrate_test.cc
                         calib/covariance_test.cc
             DEPS omniumi_calib LABEL integration)
target_include_directories(calib_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
if(NOT OMNIUMI_SANITIZE)
  omniumi_test(calib_recovery_test SOURCES calib/recovery_test.cc DEPS omniumi_calib
               LABEL integration)
  target_include_directories(calib_recovery_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
endif()
