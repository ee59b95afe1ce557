cmake_minimum_required(VERSION 3.25)
project(omniumi VERSION 0.1.0 LANGUAGES C CXX)

# omniumi: a MuJoCo digital twin of the OmniUMI handheld multimodal interface.
# Module layout and the MuJoCo-free rule for core/hal/sensors/control: see README.md.

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)

option(OMNIUMI_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(OMNIUMI_BUILD_TESTS "Build the tests" ON)
option(OMNIUMI_BUILD_BENCHMARKS "Build the Google Benchmarks" ON)
# `import omniumi` (pybind11) for Debian's /usr/bin/python3. Not with the sanitizers: an ASan
# module cannot be loaded into a plain interpreter.
if(OMNIUMI_SANITIZE)
  set(omniumi_python_default OFF)
else()
  set(omniumi_python_default ON)
endif()
option(OMNIUMI_WITH_PYTHON "Build the Python module (build/python/omniumi*.so)"
       ${omniumi_python_default})

if(OMNIUMI_SANITIZE)
  # -O1 and line tables only (-g1, what the sanitizers' stack traces need), after the build
  # type's -O2 -g: the sanitized build compiles in less than half the time (src/apps/cli.cc:
  # 248 s -> 118 s), which is most of .ci/run's wall time.
  add_compile_options(-O1 -g1 -fsanitize=address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()

include(cmake/OmniumiTargets.cmake)

include(cmake/OmniumiDeps.cmake)

if(OMNIUMI_WITH_PYTHON)
  # pyenv's python may come first on PATH (without numpy): bind to Debian's interpreter.
  if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python_EXECUTABLE /usr/bin/python3)
  endif()
  set(PYBIND11_FINDPYTHON ON)
  find_package(Python 3 REQUIRED COMPONENTS Interpreter Development.Module)
  find_package(pybind11 2.10 REQUIRED CONFIG)
endif()
message(STATUS "omniumi: Python module ${OMNIUMI_WITH_PYTHON}")

add_subdirectory(src)

if(OMNIUMI_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_subdirectory(tests)
endif()

if(OMNIUMI_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_subdirectory(benchmarks)
endif()
