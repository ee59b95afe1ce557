# Google Benchmarks: speed targets are measured here against a baseline in the same run
# (raw MuJoCo stepping), never as timed unit tests.
add_executable(omniumi_benchmarks step_benchmark.cc control_benchmark.cc sensing_benchmark.cc
                                  policy_benchmark.cc film_benchmark.cc)
target_link_libraries(omniumi_benchmarks PRIVATE omniumi_sim omniumi_policy cppzmq benchmark::benchmark benchmark::benchmark_main)
omniumi_warnings(omniumi_benchmarks)
target_compile_definitions(omniumi_benchmarks PRIVATE MSGPACK_NO_BOOST)
