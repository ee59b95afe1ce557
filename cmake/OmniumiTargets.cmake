# Helpers shared by every omniumi target.
#
# omniumi_warnings(<target>): strict warnings as errors, on our own targets only (third-party
# headers are included as SYSTEM so they do not trip them). The libFuzzer project, built with
# clang, turns OMNIUMI_WARNINGS_AS_ERRORS off: g++ is the compiler the warnings are held to.
option(OMNIUMI_WARNINGS_AS_ERRORS "Treat warnings as errors on omniumi targets" ON)
function(omniumi_warnings target)
  target_compile_options(${target} PRIVATE
    -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wsign-conversion)
  if(OMNIUMI_WARNINGS_AS_ERRORS)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()

# omniumi_library(<name> SOURCES ... DEPS ...): one static library per module under src/<module>.
function(omniumi_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS;PRIVATE_DEPS" ${ARGN})
  add_library(${name} STATIC ${ARG_SOURCES})
  target_include_directories(${name} PUBLIC ${OMNIUMI_ROOT}/src)
  target_link_libraries(${name} PUBLIC ${ARG_DEPS} PRIVATE ${ARG_PRIVATE_DEPS})
  set_target_properties(${name} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  omniumi_warnings(${name})
endfunction()

# omniumi_test_executable(<name> SOURCES ... DEPS ...): a GoogleTest executable the caller adds
# to ctest itself (e.g. as one test with fixtures).
function(omniumi_test_executable name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_DEPS} GTest::gtest GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  omniumi_warnings(${name})
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tests)
endfunction()

# omniumi_test(<name> SOURCES ... DEPS ... LABEL unit|integration): a GoogleTest executable whose
# cases are registered with ctest one by one.
function(omniumi_test name)
  # NO_LEAK_CHECK: the sanitizer build runs this executable without LeakSanitizer (for tests
  # whose third-party driver threads its exit-time scan cannot survive).
  cmake_parse_arguments(ARG "NO_LEAK_CHECK" "LABEL" "SOURCES;DEPS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_DEPS} GTest::gtest GTest::gmock GTest::gtest_main)
  omniumi_warnings(${name})
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tests)
  set(props LABELS ${ARG_LABEL} ENVIRONMENT "OMNIUMI_DATA_DIR=${PROJECT_SOURCE_DIR}")
  if(ARG_NO_LEAK_CHECK AND OMNIUMI_SANITIZE)
    list(APPEND props ENVIRONMENT_MODIFICATION "ASAN_OPTIONS=set:detect_leaks=0:abort_on_error=1")
  endif()
  gtest_discover_tests(${name} PROPERTIES ${props} DISCOVERY_TIMEOUT 60)
endfunction()
