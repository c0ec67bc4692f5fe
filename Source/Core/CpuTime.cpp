#include "Core/CpuTime.hpp"

#include <cmath>

#if defined(__unix__) || defined(__APPLE__)
#include <time.h>
#endif

namespace lf {

double processCpuMilliseconds() {
#if defined(CLOCK_PROCESS_CPUTIME_ID)
    timespec now{};
    if (clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &now) == 0) {
        return double(now.tv_sec) * 1e3 + double(now.tv_nsec) * 1e-6;
    }
#endif
    return std::nan("");
}

} // namespace lf
