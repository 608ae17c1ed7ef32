# Build helpers shared by every ShockBench folder.

# Warnings are errors of taste, not of the build: on everywhere, and the tree builds without any.
function(shockbench_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic)
endfunction()

# Flags for the targets whose inner loops are the product (pair loops, exact-solution sampling).
# -fno-math-errno: without it GCC must keep sqrt/pow as library calls that may set errno, which
#   blocks vectorising the kernel loop (measured 7x slower); no ShockBench code reads errno.
# -march=native (SHOCKBENCH_NATIVE) is set for every target in the top-level CMakeLists: Eigen's
#   alignment of fixed-size types depends on the instruction set, so code built with and without
#   it must never share a struct. SHOCKBENCH_HOT_FLAGS, with it, is written into every
#   performance record (shockbench perf record).
set(SHOCKBENCH_HOT_FLAGS -fno-math-errno)
if(SHOCKBENCH_NATIVE)
  list(APPEND SHOCKBENCH_HOT_FLAGS -march=native)
endif()
function(shockbench_hot_target target)
  target_compile_options(${target} PRIVATE -fno-math-errno)
endfunction()

# A library folder: include/ is public, every src/<module>/*.cpp is part of it, and the headers
# beside the sources are private to it (included as "<module>/name.hpp"). Files are globbed
# (CONFIGURE_DEPENDS re-checks at each build) so that adding a one-idea file needs no CMake edit.
function(shockbench_library name dir)
  file(GLOB_RECURSE sources CONFIGURE_DEPENDS ${dir}/src/*.cpp)
  add_library(${name} STATIC ${sources})
  # The installed package points at its own include/ instead (cmake/ShockBenchInstall.cmake).
  target_include_directories(${name} PUBLIC $<BUILD_INTERFACE:${dir}/include> PRIVATE ${dir}/src)
  shockbench_warnings(${name})
  shockbench_hot_target(${name})
endfunction()

# Test executables of a folder, one per label, by file-name suffix (tests/<module>/ mirrors
# src/<module>/; helpers live in tests/support/):
#   tests/*_test.cpp -> unit, tests/*_accuracy.cpp -> accuracy,
#   tests/*_regression.cpp -> regression, tests/*_slow.cpp -> slow.
# Each GoogleTest case becomes its own ctest test carrying the label.
function(shockbench_tests prefix dir)
  if(NOT SHOCKBENCH_BUILD_TESTS)
    return()
  endif()
  set(libs ${ARGN})
  foreach(kind IN ITEMS test:unit accuracy:accuracy regression:regression slow:slow)
    string(REPLACE ":" ";" pair ${kind})
    list(GET pair 0 suffix)
    list(GET pair 1 label)
    file(GLOB_RECURSE sources CONFIGURE_DEPENDS ${dir}/tests/*_${suffix}.cpp)
    if(sources)
      set(exe ${prefix}_${label}_tests)
      add_executable(${exe} ${sources})
      target_include_directories(${exe} PRIVATE ${dir}/tests ${dir}/src ${PROJECT_SOURCE_DIR}/testing)
      target_link_libraries(${exe} PRIVATE ${libs} GTest::gtest GTest::gmock GTest::gtest_main)
      shockbench_warnings(${exe})
      set_target_properties(${exe} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
      # One OpenMP thread per test: ctest runs tests side by side, and OpenMP's spinning
      # barriers on an oversubscribed machine made small tests 100x slower. Tests of threading
      # set their thread counts themselves.
      gtest_discover_tests(${exe} PROPERTIES LABELS ${label} ENVIRONMENT OMP_NUM_THREADS=1
                           DISCOVERY_TIMEOUT 120 WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
    endif()
  endforeach()
endfunction()
