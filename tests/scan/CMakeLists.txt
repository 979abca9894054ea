# monoscan_add_tests(scan SOURCES <one test file per source file>)
