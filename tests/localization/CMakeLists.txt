# monoscan_add_tests(localization SOURCES <one test file per source file>)
