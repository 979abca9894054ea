# Shared build helpers: one place sets warnings, sanitizers and the module/test layout.

# Warnings for every monoscan target; errors when MONOSCAN_WERROR is on (CI).
function(monoscan_set_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wconversion
                         -Wno-sign-conversion $<$<BOOL:${MONOSCAN_WERROR}>:-Werror>
                         # GCC 12 reports false maybe-uninitialized warnings inside libstdc++
                         # (std::regex, std::function) when the sanitizers instrument the
                         # code (clang, of the fuzz build, has no such option).
                         $<$<AND:$<BOOL:${MONOSCAN_SANITIZE}>,$<CXX_COMPILER_ID:GNU>>:-Wno-maybe-uninitialized>
                         # GCC 12 in C++20 mode at -O3 (CMake's Release default; scripts/test
                         # builds -O2) reports false -Wrestrict overlaps inside std::string's
                         # "literal" + std::string, a known false positive of that version.
                         $<$<AND:$<CXX_COMPILER_ID:GNU>,$<VERSION_LESS:$<CXX_COMPILER_VERSION>,13>>:-Wno-restrict>)
endfunction()

if(MONOSCAN_SANITIZE)
  # Four UBSan checks are left out, each costly to compile (together a third of the sanitized
  # build's compile time) and covered otherwise: a null dereference is ASan's SEGV report,
  # out-of-bounds access (object-size) is ASan's own check, x86-64 and ARMv8 load misaligned
  # data (alignment), and pointer-overflow needs a wrap of the address space.
  add_compile_options(-fsanitize=address,undefined
                      -fno-sanitize=null,alignment,object-size,pointer-overflow
                      -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# monoscan_add_module(<name> SOURCES <files...> [PUBLIC_DEPS <targets...>] [PRIVATE_DEPS ...])
# Makes the static library monoscan_<name> with alias monoscan::<name>. Headers are included
# as "<name>/<file>.hpp" from the src/ folder.
function(monoscan_add_module name)
  cmake_parse_arguments(ARG "" "" "SOURCES;PUBLIC_DEPS;PRIVATE_DEPS" ${ARGN})
  if(NOT ARG_SOURCES)  # a module with no code yet: headers and dependencies only
    add_library(monoscan_${name} INTERFACE)
    add_library(monoscan::${name} ALIAS monoscan_${name})
    target_include_directories(monoscan_${name} INTERFACE ${PROJECT_SOURCE_DIR}/src)
    target_link_libraries(monoscan_${name} INTERFACE ${ARG_PUBLIC_DEPS} ${ARG_PRIVATE_DEPS})
    return()
  endif()
  add_library(monoscan_${name} STATIC ${ARG_SOURCES})
  add_library(monoscan::${name} ALIAS monoscan_${name})
  target_include_directories(monoscan_${name} PUBLIC ${PROJECT_SOURCE_DIR}/src)
  target_link_libraries(monoscan_${name} PUBLIC ${ARG_PUBLIC_DEPS} PRIVATE ${ARG_PRIVATE_DEPS})
  monoscan_set_warnings(monoscan_${name})
endfunction()

# monoscan_add_tests(<module> SOURCES <files...> [LIBS <targets...>] [SHARDS <n>]
#                    [WITHOUT_AVX2_TOO])
# One GoogleTest executable per module (test_<module>), one test file per source file,
# registered with CTest by monoscan_register_tests.
function(monoscan_add_tests module)
  cmake_parse_arguments(ARG "WITHOUT_AVX2_TOO" "SHARDS" "SOURCES;LIBS" ${ARGN})
  add_executable(test_${module} ${ARG_SOURCES})
  target_link_libraries(test_${module} PRIVATE monoscan::${module} ${ARG_LIBS}
                        GTest::gtest GTest::gmock GTest::gtest_main)
  target_compile_definitions(test_${module} PRIVATE
      MONOSCAN_SHARED_DATA="${PROJECT_SOURCE_DIR}/../shared/data"
      MONOSCAN_TEST_DATA="${PROJECT_SOURCE_DIR}/tests/data")
  monoscan_set_warnings(test_${module})
  set(without_avx2)
  if(ARG_WITHOUT_AVX2_TOO)
    set(without_avx2 WITHOUT_AVX2_TOO)
  endif()
  monoscan_register_tests(test_${module} SHARDS ${ARG_SHARDS} ${without_avx2})
endfunction()

# monoscan_register_tests(<test executable> [SHARDS <n>] [WITHOUT_AVX2_TOO])
# Registers a GoogleTest executable with CTest as <n> processes (default 1), named <target> or
# <target>/<k>, each running its share of the executable's tests (GoogleTest's sharding: the
# k-th shard runs tests k, k + n, k + 2n, ... of the binary's list), so a slow executable
# spreads over the cores. Why not one CTest entry per test case (gtest_discover_tests, with
# MONOSCAN_TEST_PER_CASE=ON): each process of an executable that links OpenCV's imgcodecs or
# videoio spends 0.2-0.4 s in the dynamic loader before main (Debian's OpenCV pulls in GDAL,
# FFmpeg and GStreamer, 140-250 shared libraries), more than most of the tests take; with one
# process per case that was most of the suite's test time (docs/design-notes.md). A failing
# shard prints every test it ran and names the failures; one case alone runs as
# `build/tests/<module>/test_<module> --gtest_filter=<Suite.Case>`. WITHOUT_AVX2_TOO adds the
# entry <target>/without-avx2, the whole executable again with MONOSCAN_NO_AVX2=1, so that the
# baseline versions of the row kernels (core/cpu_clones.hpp) are tested on an AVX2 machine too.
#
# Under the sanitizers every test runs, except: with SANITIZED_SHARDS <k>, only the first k of
# the SHARDS shards (GoogleTest deals the cases round-robin, so a sample spread over the whole
# table); SANITIZED_EXCLUDE <gtest patterns...> leaves out long end-to-end cases whose code
# the sanitized library tests cover. Each process start of the sanitized binary costs ~0.5 s.
function(monoscan_register_tests target)
  cmake_parse_arguments(ARG "WITHOUT_AVX2_TOO" "SHARDS;SANITIZED_SHARDS" "SANITIZED_EXCLUDE"
                        ${ARGN})
  set(environment "MONOSCAN_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
  set(registered ${ARG_SHARDS})
  if(MONOSCAN_SANITIZE)
    if(ARG_SANITIZED_SHARDS)
      set(registered ${ARG_SANITIZED_SHARDS})
    endif()
    if(ARG_SANITIZED_EXCLUDE)
      list(JOIN ARG_SANITIZED_EXCLUDE ":" excluded)
      list(APPEND environment "GTEST_FILTER=-${excluded}")
    endif()
  endif()
  if(MONOSCAN_TEST_PER_CASE)
    gtest_discover_tests(${target} DISCOVERY_TIMEOUT 60 PROPERTIES ENVIRONMENT "${environment}")
  else()
    if(NOT ARG_SHARDS)
      set(ARG_SHARDS 1)
      set(registered 1)
    endif()
    math(EXPR last "${registered} - 1")
    foreach(k RANGE ${last})
      set(name ${target})
      if(ARG_SHARDS GREATER 1)
        set(name ${target}/${k})
      endif()
      add_test(NAME ${name} COMMAND ${target} WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
      # COST: CTest starts the costlier entries first, so the slow shards do not end the run
      # alone.
      set_tests_properties(${name} PROPERTIES
          ENVIRONMENT "${environment};GTEST_TOTAL_SHARDS=${ARG_SHARDS};GTEST_SHARD_INDEX=${k}"
          COST ${ARG_SHARDS})
    endforeach()
  endif()
  if(ARG_WITHOUT_AVX2_TOO)
    add_test(NAME ${target}/without-avx2 COMMAND ${target}
             WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
    set_tests_properties(${target}/without-avx2 PROPERTIES
        ENVIRONMENT "${environment};MONOSCAN_NO_AVX2=1")
  endif()
endfunction()
