#pragma once
// Runs body(i) for i in [0, count) on all hardware threads, in contiguous chunks.
#include <algorithm>
#include <thread>
#include <vector>

namespace lf {

template <typename Body>
void parallelFor(int count, Body&& body) {
    const int threads = std::max(1, std::min<int>(count, int(std::thread::hardware_concurrency())));
    if (threads == 1) {
        for (int i = 0; i < count; ++i) {
            body(i);
        }
        return;
    }
    std::vector<std::jthread> workers;
    workers.reserve(std::size_t(threads));
    for (int t = 0; t < threads; ++t) {
        workers.emplace_back([&, t] {
            for (int i = t; i < count; i += threads) {
                body(i);
            }
        });
    }
}

} // namespace lf
