# Shared build helpers: one place sets warnings, sanitizers and the module/test layout.

# Warnings for every monoscan target; errors when MONOSCAN_WERROR is on (CI).
function(monoscan_set_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wconversion
                         -Wno-sign-conversion $<$<BOOL:${MONOSCAN_WERROR}>:-Werror>
                         # GCC 12 reports false maybe-uninitialized warnings inside libstdc++
                         # (std::regex, std::function) when the sanitizers instrument the code.
                         $<$<BOOL:${MONOSCAN_SANITIZE}>:-Wno-maybe-uninitialized>
                         # GCC 12 in C++20 mode at -O3 (CMake's Release default; scripts/test
                         # builds -O2) reports false -Wrestrict overlaps inside std::string's
                         # "literal" + std::string, a known false positive of that version.
                         $<$<AND:$<CXX_COMPILER_ID:GNU>,$<VERSION_LESS:$<CXX_COMPILER_VERSION>,13>>:-Wno-restrict>)
endfunction()

if(MONOSCAN_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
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

# monoscan_add_tests(<module> SOURCES <files...> [LIBS <targets...>])
# One GoogleTest executable per module (test_<module>), one test file per source file.
function(monoscan_add_tests module)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(test_${module} ${ARG_SOURCES})
  target_link_libraries(test_${module} PRIVATE monoscan::${module} ${ARG_LIBS}
                        GTest::gtest GTest::gmock GTest::gtest_main)
  target_compile_definitions(test_${module} PRIVATE
      MONOSCAN_SHARED_DATA="${PROJECT_SOURCE_DIR}/../shared/data"
      MONOSCAN_TEST_DATA="${PROJECT_SOURCE_DIR}/tests/data")
  monoscan_set_warnings(test_${module})
  gtest_discover_tests(test_${module} DISCOVERY_TIMEOUT 60
                       PROPERTIES ENVIRONMENT "MONOSCAN_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
endfunction()
