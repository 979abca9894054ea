# monoscan_add_tests(camera SOURCES <one test file per source file>)
