# libFuzzer harnesses for what omniumi reads from outside (scripts/fuzz builds and runs them):
# a project of its own, configured with Debian's clang-14, that compiles just the sources each
# harness needs with -fsanitize=fuzzer,address,undefined. The same harnesses, built by the main
# project with a replay main() instead of libFuzzer (fuzz_replay.cc), run every kept corpus and
# crash input under ctest (tests/CMakeLists.txt).
cmake_minimum_required(VERSION 3.25)
project(omniumi_fuzz LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "libFuzzer needs clang: configure with -DCMAKE_CXX_COMPILER=clang++-14 "
                      "(scripts/fuzz does)")
endif()
get_filename_component(SRC "${CMAKE_CURRENT_SOURCE_DIR}/../src" ABSOLUTE)
include("${CMAKE_CURRENT_SOURCE_DIR}/harnesses.cmake")

foreach(target IN LISTS OMNIUMI_FUZZ_TARGETS)
  add_executable(fuzz_${target} ${target}_fuzz.cc ${OMNIUMI_FUZZ_${target}_SOURCES})
  target_include_directories(fuzz_${target} PRIVATE ${SRC})
  target_include_directories(fuzz_${target} SYSTEM PRIVATE ${OMNIUMI_FUZZ_${target}_INCLUDES})
  target_link_libraries(fuzz_${target} PRIVATE ${OMNIUMI_FUZZ_${target}_DEPS})
  target_compile_definitions(fuzz_${target} PRIVATE MSGPACK_NO_BOOST)
  target_compile_options(fuzz_${target} PRIVATE -g -O1 -fno-omit-frame-pointer
                         -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all)
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer,address,undefined)
endforeach()
