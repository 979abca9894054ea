# monoscan_add_tests(features SOURCES <one test file per source file>)
