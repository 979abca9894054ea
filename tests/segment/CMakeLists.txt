# monoscan_add_tests(segment SOURCES <one test file per source file>)
