# The fuzz targets and the omniumi libraries each harness (fuzz/TARGET_fuzz.cc) links, for
# fuzz/CMakeLists.txt (the libFuzzer build) and tests/CMakeLists.txt (the ctest replay of the kept
# inputs). scripts/fuzz reads the target list from here too.
# (one line: scripts/fuzz reads it with sed)
set(OMNIUMI_FUZZ_TARGETS policy_reply urdf suite gains sensor_profile scene_config tune_problem raw_log mjcf)
# Replies a policy server sends: MessagePack decoding, arrays, action chunks, error texts.
set(OMNIUMI_FUZZ_policy_reply_LIBS omniumi_policy msgpackc-cxx)
# URDF text into the kinematic model (urdfdom + our checks and walks).
set(OMNIUMI_FUZZ_urdf_LIBS omniumi_control omniumi_urdfdom)
# The YAML files users write: benchmark suites (with every row's task, policy and params
# checked), controller gains, sensor profiles, scene configs (scene, gripper, bilateral
# loaders) and tuning problems.
set(OMNIUMI_FUZZ_suite_LIBS omniumi_bench)
set(OMNIUMI_FUZZ_gains_LIBS omniumi_sim)
set(OMNIUMI_FUZZ_sensor_profile_LIBS omniumi_sim)
set(OMNIUMI_FUZZ_scene_config_LIBS omniumi_sim)
set(OMNIUMI_FUZZ_tune_problem_LIBS omniumi_tune)
# A recorded dataset's raw device log (HDF5) read and played back, as `omniumi replay` does.
set(OMNIUMI_FUZZ_raw_log_LIBS omniumi_data)
# libhdf5 (Debian's, not instrumented) mallocs whatever size a corrupt header declares and
# handles the NULL it gets back (`omniumi replay` then gives its one-line error, exit 2); under
# ASan that malloc is a crash. So for this target a C malloc over 2 GiB returns NULL as it would
# without ASan, while a C++ allocation over 2 GiB (ours) still stops the run as out-of-memory;
# libFuzzer's own RSS and malloc limits are off for it (one line each, read by scripts/fuzz).
set(OMNIUMI_FUZZ_raw_log_ASAN_OPTIONS allocator_may_return_null=1:max_allocation_size_mb=2048)
set(OMNIUMI_FUZZ_raw_log_FLAGS -rss_limit_mb=0 -malloc_limit_mb=0)
# libhdf5 1.10.8 also reads out of bounds on some corrupt object headers (fuzz/known/raw_log):
# an ASan error whose innermost frame is in it is reported by scripts/fuzz without failing.
set(OMNIUMI_FUZZ_raw_log_THIRD_PARTY libhdf5_serial.so)
# MJCF text through MuJoCo's compiler, our error and warning handlers and model checks, then a
# few steps of the model.
set(OMNIUMI_FUZZ_mjcf_LIBS omniumi_sim)
