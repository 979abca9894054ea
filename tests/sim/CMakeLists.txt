# monoscan_add_tests(sim SOURCES <one test file per source file>)
