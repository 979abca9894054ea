#include "core/cpu_clones.hpp"

#include <cstdlib>
#include <string_view>

namespace monoscan::core {

bool use_avx2() {
    static const bool avx2 = [] {
#if defined(__x86_64__) && defined(__GNUC__)
        const char* off = std::getenv("MONOSCAN_NO_AVX2");
        if (off && *off && std::string_view(off) != "0") return false;
        __builtin_cpu_init();
        return __builtin_cpu_supports("avx2") != 0;
#else
        return false;
#endif
    }();
    return avx2;
}

}  // namespace monoscan::core
