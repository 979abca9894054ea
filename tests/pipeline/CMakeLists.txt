# monoscan_add_tests(pipeline SOURCES <one test file per source file>)
