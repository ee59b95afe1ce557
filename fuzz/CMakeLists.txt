# libFuzzer harnesses for what omniumi reads from outside (scripts/fuzz builds and runs them):
# a project of its own, configured with Debian's clang-14, that builds the src/ libraries with
# coverage instrumentation (-fsanitize=fuzzer-no-link) and ASan + UBSan and links each harness
# (fuzz/TARGET_fuzz.cc) with libFuzzer. The same harnesses, built by the main project with a
# replay main() instead of libFuzzer (fuzz_replay.cc), run every kept corpus and crash input
# under ctest (tests/CMakeLists.txt).
cmake_minimum_required(VERSION 3.25)
project(omniumi_fuzz LANGUAGES C CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "libFuzzer needs clang: configure with -DCMAKE_CXX_COMPILER=clang++-14 "
                      "(scripts/fuzz does)")
endif()
# The warnings are held to g++ (the main build); MPI and the Python module are not fuzzed.
set(OMNIUMI_WARNINGS_AS_ERRORS OFF CACHE BOOL "" FORCE)
set(OMNIUMI_WITH_MPI OFF CACHE BOOL "" FORCE)
set(OMNIUMI_WITH_PYTHON OFF)
# Line tables only: stack traces name the line at a fraction of full -g's compile time.
add_compile_options(-O1 -gline-tables-only -fno-omit-frame-pointer
                    -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all)
add_link_options(-fsanitize=address,undefined)
include(../cmake/OmniumiTargets.cmake)
include(../cmake/OmniumiDeps.cmake)
add_subdirectory(${OMNIUMI_ROOT}/src src)
include(harnesses.cmake)

foreach(target IN LISTS OMNIUMI_FUZZ_TARGETS)
  add_executable(fuzz_${target} ${target}_fuzz.cc)
  target_link_libraries(fuzz_${target} PRIVATE ${OMNIUMI_FUZZ_${target}_LIBS})
  target_compile_definitions(fuzz_${target} PRIVATE MSGPACK_NO_BOOST)
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
endforeach()
