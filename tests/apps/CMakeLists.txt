# End-to-end tests of the monoscan command line: they run the built binary (sim -> train -> scan
# -> eval on a tiny dataset, --help, bad input) and check exit codes, outputs and messages.
add_executable(test_apps cli_test.cpp)
target_link_libraries(test_apps PRIVATE nlohmann_json::nlohmann_json ${OpenCV_LIBS}
                      GTest::gtest GTest::gtest_main)
target_include_directories(test_apps PRIVATE ${OpenCV_INCLUDE_DIRS})
target_compile_definitions(test_apps PRIVATE MONOSCAN_BIN="$<TARGET_FILE:monoscan>"
    MONOSCAN_SHARED_DATA="${PROJECT_SOURCE_DIR}/../shared/data"
    MONOSCAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    MONOSCAN_CLI_FIXTURE_DIR="${CMAKE_CURRENT_BINARY_DIR}/cli_fixture")
add_dependencies(test_apps monoscan)
monoscan_set_warnings(test_apps)
# The slowest executable (each case runs the binary several times): four shards. Under the
# sanitizers the three cases that run the feature study end to end (20 s each there) are left
# out: test_pipeline runs the study itself under them.
monoscan_register_tests(test_apps SHARDS 4 SANITIZED_EXCLUDE Cli.FeatureStudyPrintsATable
                        Cli.SearchRulesAreRecordedInTheModel
                        Cli.TrainByDefaultTrainsTheFeatureStudysChoice)

# The spatial commands (map, localize, plan) end to end, on a tiny hand-made CARMEN log.
add_executable(test_apps_spatial spatial_cli_test.cpp)
target_link_libraries(test_apps_spatial PRIVATE ${OpenCV_LIBS} GTest::gtest GTest::gtest_main)
target_include_directories(test_apps_spatial PRIVATE ${OpenCV_INCLUDE_DIRS})
target_compile_definitions(test_apps_spatial PRIVATE MONOSCAN_BIN="$<TARGET_FILE:monoscan>")
add_dependencies(test_apps_spatial monoscan)
monoscan_set_warnings(test_apps_spatial)
# The motion check's case renders, trains and scans a 30-frame run (11 s in Release); under the
# sanitizers test_pipeline's MotionAgreement cases cover the check itself.
monoscan_register_tests(test_apps_spatial SANITIZED_EXCLUDE
                        SpatialCliMotion.ScansOfAWronglyPitchedCameraAreRefused)

# `monoscan sim` end to end: byte-identical output for equal arguments, seeds, bad input.
add_executable(test_apps_sim sim_cli_test.cpp)
target_link_libraries(test_apps_sim PRIVATE GTest::gtest GTest::gtest_main)
target_compile_definitions(test_apps_sim PRIVATE MONOSCAN_BIN="$<TARGET_FILE:monoscan>")
add_dependencies(test_apps_sim monoscan)
monoscan_set_warnings(test_apps_sim)
monoscan_register_tests(test_apps_sim)

# `monoscan import rgbd` and `import kitti` end to end on the real frames of ../shared/data.
add_executable(test_apps_import import_cli_test.cpp)
target_link_libraries(test_apps_import PRIVATE monoscan::io nlohmann_json::nlohmann_json ${OpenCV_LIBS}
                      GTest::gtest GTest::gtest_main)
target_include_directories(test_apps_import PRIVATE ${OpenCV_INCLUDE_DIRS})
target_compile_definitions(test_apps_import PRIVATE MONOSCAN_BIN="$<TARGET_FILE:monoscan>"
    MONOSCAN_SHARED_DATA="${PROJECT_SOURCE_DIR}/../shared/data"
    MONOSCAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(test_apps_import monoscan)
monoscan_set_warnings(test_apps_import)
monoscan_register_tests(test_apps_import SHARDS 2)

# `monoscan slam` end to end: the trajectory contract, determinism, bad input.
add_executable(test_apps_slam slam_cli_test.cpp)
target_link_libraries(test_apps_slam PRIVATE GTest::gtest GTest::gtest_main)
target_compile_definitions(test_apps_slam PRIVATE MONOSCAN_BIN="$<TARGET_FILE:monoscan>")
add_dependencies(test_apps_slam monoscan)
monoscan_set_warnings(test_apps_slam)
monoscan_register_tests(test_apps_slam)

# `monoscan selfsup` end to end on a tiny simulated run (docs/selfsup.md).
add_executable(test_apps_selfsup selfsup_cli_test.cpp)
target_link_libraries(test_apps_selfsup PRIVATE nlohmann_json::nlohmann_json GTest::gtest GTest::gtest_main)
target_compile_definitions(test_apps_selfsup PRIVATE MONOSCAN_BIN="$<TARGET_FILE:monoscan>")
add_dependencies(test_apps_selfsup monoscan)
monoscan_set_warnings(test_apps_selfsup)
monoscan_register_tests(test_apps_selfsup)

# `monoscan report` (and label's refusals before it serves) end to end on a tiny simulated
# dataset.
add_executable(test_apps_report report_cli_test.cpp)
target_link_libraries(test_apps_report PRIVATE nlohmann_json::nlohmann_json GTest::gtest
                      GTest::gtest_main)
target_compile_definitions(test_apps_report PRIVATE MONOSCAN_BIN="$<TARGET_FILE:monoscan>")
add_dependencies(test_apps_report monoscan)
monoscan_set_warnings(test_apps_report)
monoscan_register_tests(test_apps_report)

# `monoscan flood` and `monoscan walls` end to end (the real TUM frames of ../shared/data).
add_executable(test_apps_flood flood_cli_test.cpp)
target_link_libraries(test_apps_flood PRIVATE GTest::gtest GTest::gtest_main)
target_compile_definitions(test_apps_flood PRIVATE MONOSCAN_BIN="$<TARGET_FILE:monoscan>"
    MONOSCAN_SHARED_DATA="${PROJECT_SOURCE_DIR}/../shared/data"
    MONOSCAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(test_apps_flood monoscan)
monoscan_set_warnings(test_apps_flood)
monoscan_register_tests(test_apps_flood)

# The bad-input catalogue (docs/robustness.md): >= 150 hostile inputs over every format and
# flag, each refused with one line, the right exit code and nothing written.
add_executable(test_apps_catalogue bad_input_catalogue_test.cpp catalogue_fixture.cpp
               catalogue_files.cpp catalogue_files2.cpp catalogue_flags.cpp)
target_link_libraries(test_apps_catalogue PRIVATE GTest::gtest GTest::gtest_main)
target_compile_definitions(test_apps_catalogue PRIVATE MONOSCAN_BIN="$<TARGET_FILE:monoscan>"
    MONOSCAN_CATALOGUE_FIXTURE_DIR="${CMAKE_CURRENT_BINARY_DIR}/catalogue_fixture")
add_dependencies(test_apps_catalogue monoscan)
monoscan_set_warnings(test_apps_catalogue)
# Under the sanitizers a quarter of the cases (every fourth, so every format is sampled): the
# cases differ in their input, not in the code path that refuses it, and each costs two
# sanitized process starts.
monoscan_register_tests(test_apps_catalogue SHARDS 4 SANITIZED_SHARDS 1)

# `monoscan train --method autoencoder` end to end (docs/autoencoder.md); without libtorch it
# checks the refusal.
add_executable(test_apps_autoencoder autoencoder_cli_test.cpp)
target_link_libraries(test_apps_autoencoder PRIVATE GTest::gtest GTest::gtest_main)
target_compile_definitions(test_apps_autoencoder PRIVATE MONOSCAN_BIN="$<TARGET_FILE:monoscan>"
    MONOSCAN_CLI_WITH_TORCH=$<BOOL:${MONOSCAN_WITH_TORCH}>)
add_dependencies(test_apps_autoencoder monoscan)
monoscan_set_warnings(test_apps_autoencoder)
monoscan_register_tests(test_apps_autoencoder)

# `monoscan cluster` and `monoscan fan-test` end to end on a tiny garden run (docs/cluster.md).
add_executable(test_apps_cluster cluster_cli_test.cpp)
target_link_libraries(test_apps_cluster PRIVATE nlohmann_json::nlohmann_json ${OpenCV_LIBS}
                      GTest::gtest GTest::gtest_main)
target_include_directories(test_apps_cluster PRIVATE ${OpenCV_INCLUDE_DIRS})
target_compile_definitions(test_apps_cluster PRIVATE MONOSCAN_BIN="$<TARGET_FILE:monoscan>"
    MONOSCAN_CLI_WITH_TORCH=$<BOOL:${MONOSCAN_WITH_TORCH}>)
add_dependencies(test_apps_cluster monoscan)
monoscan_set_warnings(test_apps_cluster)
monoscan_register_tests(test_apps_cluster)

# The CARMEN logs of `sim` and `scan` read by GMapping's rules map the lab (issue 39).
add_executable(test_apps_gmapping gmapping_rules_test.cpp)
target_link_libraries(test_apps_gmapping PRIVATE monoscan::drive monoscan::io GTest::gtest
                      GTest::gtest_main)
target_compile_definitions(test_apps_gmapping PRIVATE MONOSCAN_BIN="$<TARGET_FILE:monoscan>")
add_dependencies(test_apps_gmapping monoscan)
monoscan_set_warnings(test_apps_gmapping)
monoscan_register_tests(test_apps_gmapping)

# train --method gp, scan with a GP model or --method flood, and eval's range keys end to end.
add_executable(test_apps_dispatch dispatch_cli_test.cpp)
target_link_libraries(test_apps_dispatch PRIVATE nlohmann_json::nlohmann_json GTest::gtest
                      GTest::gtest_main)
target_compile_definitions(test_apps_dispatch PRIVATE MONOSCAN_BIN="$<TARGET_FILE:monoscan>")
add_dependencies(test_apps_dispatch monoscan)
monoscan_set_warnings(test_apps_dispatch)
monoscan_register_tests(test_apps_dispatch)

# `monoscan train --config` and `--print-config` end to end: config file and flags train the
# same bytes, bad config files are refused by line and key (docs/cli.md, "train --config").
add_executable(test_apps_config train_config_cli_test.cpp)
target_link_libraries(test_apps_config PRIVATE GTest::gtest GTest::gtest_main)
target_compile_definitions(test_apps_config PRIVATE MONOSCAN_BIN="$<TARGET_FILE:monoscan>")
add_dependencies(test_apps_config monoscan)
monoscan_set_warnings(test_apps_config)
monoscan_register_tests(test_apps_config)
