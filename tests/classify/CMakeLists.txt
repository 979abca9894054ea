# monoscan_add_tests(classify SOURCES <one test file per source file>)
