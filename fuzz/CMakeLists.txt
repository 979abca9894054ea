# Fuzz targets for every reader (docs/robustness.md). With MONOSCAN_BUILD_FUZZ (clang only,
# see scripts/fuzz) they are libFuzzer programs; otherwise each is built with replay_main.cpp
# and ctest replays its committed corpus (and the crashes found, kept there) once: seconds.
set(MONOSCAN_FUZZ_TARGETS carmen map_server dataset column_truth model_file world_yaml
    camera_yaml scans_jsonl tum_trajectory kitti_calib)
foreach(t ${MONOSCAN_FUZZ_TARGETS})
  if(MONOSCAN_BUILD_FUZZ)
    add_executable(fuzz_${t} fuzz_${t}.cpp)
    target_compile_options(fuzz_${t} PRIVATE -fsanitize=fuzzer)
    target_link_options(fuzz_${t} PRIVATE -fsanitize=fuzzer)
  else()
    add_executable(fuzz_${t} fuzz_${t}.cpp replay_main.cpp)
    add_test(NAME fuzz_corpus/${t} COMMAND fuzz_${t} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${t})
  endif()
  target_link_libraries(fuzz_${t} PRIVATE monoscan::io)
  target_include_directories(fuzz_${t} PRIVATE ${PROJECT_SOURCE_DIR}/src)
  monoscan_set_warnings(fuzz_${t})
endforeach()
