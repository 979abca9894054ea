# Google Benchmark programs, one per hot path: bench/<name>_bench.cpp becomes bench_<name>.
# Each links the whole library, so a new benchmark needs no change here.
file(GLOB MONOSCAN_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cpp)
if(NOT MONOSCAN_WITH_TORCH)  # the autoencoder's benchmark needs libtorch
  list(FILTER MONOSCAN_BENCH_SOURCES EXCLUDE REGEX "autoencoder_bench\\.cpp$")
endif()
foreach(source ${MONOSCAN_BENCH_SOURCES})
  get_filename_component(name ${source} NAME_WE)
  string(REGEX REPLACE "_bench$" "" name ${name})
  add_executable(bench_${name} ${source})
  target_link_libraries(bench_${name} PRIVATE monoscan::pipeline monoscan::localization
                        monoscan::planning monoscan::slam monoscan::io benchmark::benchmark)
  target_compile_definitions(bench_${name} PRIVATE
      MONOSCAN_SHARED_DATA="${PROJECT_SOURCE_DIR}/../shared/data")
  monoscan_set_warnings(bench_${name})
endforeach()
if(TARGET bench_autoencoder)
  target_link_libraries(bench_autoencoder PRIVATE monoscan::autoencoder)
endif()
