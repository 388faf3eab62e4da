#include "cpu_features.h"

namespace rrr::detail {

namespace {

struct Features {
    bool avx2 = false, avx512 = false;
    Features() {
#if defined(__x86_64__) && defined(__GNUC__)
        __builtin_cpu_init();
        avx2 = __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
        avx512 = avx2 && __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512dq") &&
                 __builtin_cpu_supports("avx512vl");
#endif
    }
};

const Features& features() {
    static const Features f;
    return f;
}

}  // namespace

bool cpuHasAvx2() { return features().avx2; }
bool cpuHasAvx512() { return features().avx512; }

}  // namespace rrr::detail
