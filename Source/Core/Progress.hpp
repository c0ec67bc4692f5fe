#pragma once
// Progress reporting for long CPU jobs (loading, cooking): a plain callback, called from the thread
// that does the work with the number of finished steps and the total. Empty means "nobody listens".
#include <functional>

namespace lf {

using ProgressCallback = std::function<void(int done, int total)>;

// Calls `progress` when it is set; keeps call sites free of the emptiness check.
inline void reportProgress(const ProgressCallback& progress, int done, int total) {
    if (progress) {
        progress(done, total);
    }
}

} // namespace lf
