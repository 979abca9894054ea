# monoscan_add_tests(planning SOURCES <one test file per source file>)
