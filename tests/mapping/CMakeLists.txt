# monoscan_add_tests(mapping SOURCES <one test file per source file>)
