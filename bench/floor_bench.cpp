// The floor benchmark on its own (bench/floor.hpp).

#include "floor.hpp"

BENCHMARK_MAIN();
