#pragma once
// Which hypotheses of one texel a scan visits (DESIGN §2, thesis §3.5.1); docs/method.md defines each.
// Every scan works on the indices 0..n-1 of the N evenly spaced hypotheses and returns the lowest cost it
// visited (the first visited on ties). Brute force with saddle and border detection works on the stored
// curve (CostCurve.hpp) and the pyramid is two levels (CpuFocusScan.cpp); this file is the rest. Same
// visits in the same order as Shaders/include/scans.glsl; keep them in step.
#include "Render/FocusSettings.hpp"

#include <glm/glm.hpp>

#include <algorithm>
#include <cstdint>
#include <numeric>

namespace lf {

// Largest step of the variable-step scans, in hypotheses (LF_VARIABLE_MAX_STEP).
inline constexpr int kVariableMaxStep = 4;

// The parameters of a scan (FocusSettings' fields).
struct ScanParameters {
    int hypotheses = 32;
    int earlySteps = 3;
    int gradientStarts = 4;
    int refineSteps = 4;
};

// PCG hash (Jarzynski & Olano 2020), the random scan's per-texel seed.
inline std::uint32_t hashUint(std::uint32_t x) {
    const std::uint32_t state = x * 747796405u + 2891336453u;
    const std::uint32_t word = ((state >> ((state >> 28u) + 4u)) ^ state) * 277803737u;
    return (word >> 22u) ^ word;
}

// The visits of one texel's scan: `cost(k)` is evaluated once per visit (a hypothesis may be visited
// more than once, e.g. by two descent branches; each visit counts).
template <class Cost>
class ScanVisitor {
public:
    explicit ScanVisitor(Cost& cost) : cost_(cost) {}

    float visit(int k) {
        const float cost = cost_(k);
        ++visits_;
        if (cost < bestCost_) {
            bestCost_ = cost;
            best_ = k;
            sinceBest_ = 0;
        } else {
            ++sinceBest_;
        }
        return cost;
    }
    bool improved() const { return sinceBest_ == 0; }
    int sinceBest() const { return sinceBest_; }
    int best() const { return best_; }
    int visits() const { return visits_; }

    // In order from 0; `variable`: the step returns to 1 after a new best and doubles (up to
    // kVariableMaxStep) otherwise; `stopEarly`: ends after `earlySteps` visits without a new best.
    void forward(int n, bool variable, bool stopEarly, int earlySteps) {
        int step = 1;
        for (int k = 0; k < n; k += step) {
            visit(k);
            if (stopEarly && sinceBest_ >= earlySteps) {
                break;
            }
            if (variable) {
                step = improved() ? 1 : std::min(2 * step, kVariableMaxStep);
            }
        }
    }

    // A per-texel pseudo-random permutation k_i = (start + i·stride) mod n (stride coprime to n), ended
    // after `earlySteps` visits without a new best.
    void random(glm::ivec2 texel, int n, int earlySteps) {
        const std::uint32_t h = hashUint(std::uint32_t(texel.x) ^ hashUint(std::uint32_t(texel.y)));
        const int start = int(h % std::uint32_t(n));
        int stride = 1 + int(hashUint(h) % std::uint32_t(n - 1));
        while (std::gcd(stride, n) != 1) {
            stride = stride % (n - 1) + 1;
        }
        for (int i = 0; i < n; ++i) {
            visit((start + i * stride) % n);
            if (sinceBest_ >= earlySteps) {
                break;
            }
        }
    }

    // Coarse to fine: both ends, then the midpoints of every gap for two levels (5 samples, gaps of
    // G/4 where G is the power of two >= n-1), then at each finer level the two midpoints next to the best
    // so far (best ± gap), the gap halving down to 1.
    void topDown(int n) {
        visit(0);
        visit(n - 1);
        int gap = 1;
        while (gap < n - 1) {
            gap *= 2;
        }
        for (int level = 1; gap > 1; ++level) {
            gap /= 2;
            if (level <= 2) {
                for (int k = gap; k < n - 1; k += 2 * gap) {
                    visit(k);
                }
                continue;
            }
            const int centre = best_;
            if (centre - gap > 0) {
                visit(centre - gap);
            }
            if (centre + gap < n - 1) {
                visit(centre + gap);
            }
        }
    }

    // Five samples centre + j·step (j = -2..2, clamped) around the range's centre with step ceil((n-1)/4),
    // then around the best so far with the step halved (rounded up), until a level with step 1.
    void hierarchical(int n) {
        int centre = (n - 1) / 2;
        int step = std::max(1, (n + 2) / 4);
        int previous = -1;
        for (int j = -2; j <= 2; ++j) {
            const int k = std::clamp(centre + j * step, 0, n - 1);
            if (k != previous) {
                visit(k);
                previous = k;
            }
        }
        while (step > 1) {
            step = (step + 1) / 2;
            centre = best_;
            previous = centre;
            for (int j = -2; j <= 2; ++j) {
                const int k = std::clamp(centre + j * step, 0, n - 1);
                if (j != 0 && k != centre && k != previous) {
                    visit(k);
                    previous = k;
                }
            }
        }
    }

    // `starts` descent branches, branch s inside part s of the range, [s·n/starts, (s+1)·n/starts − 1]
    // (the parts tile the range, so no branch repeats another's work), from the part's middle.
    void gradient(int n, int starts) {
        for (int s = 0; s < starts; ++s) {
            descend(s * n / starts, (s + 1) * n / starts - 1);
        }
    }

    // Pyramid refinement: coarse - steps .. coarse + steps, clamped to the range, in order.
    void refine(int n, int coarse, int steps) {
        for (int k = std::max(0, coarse - steps); k <= std::min(n - 1, coarse + steps); ++k) {
            visit(k);
        }
    }

private:
    // From the middle of [low, high], probe k+1, else k-1, for the downhill direction; then steps that double
    // after each improvement and fall back to 1 after an overshoot; when a single step fails the branch turns
    // round once (the minimum may lie behind the last long step), and ends at the next failure.
    void descend(int low, int high) {
        int k = (low + high) / 2;
        float here = visit(k);
        int direction = 0;
        float probe = here;
        if (k + 1 <= high) {
            probe = visit(k + 1);
            direction = probe < here ? 1 : 0;
        }
        if (direction == 0 && k > low) {
            probe = visit(k - 1);
            direction = probe < here ? -1 : 0;
        }
        if (direction == 0) {
            return;
        }
        k += direction;
        here = probe;
        int step = 2;
        bool reversed = false;
        for (int i = 0; i < 2 * (high - low + 1); ++i) {
            const int next = std::clamp(k + direction * step, low, high);
            if (next == k) { // at an end of the part
                if (step == 1) {
                    if (reversed) {
                        break;
                    }
                    reversed = true;
                    direction = -direction;
                }
                step = 1;
                continue;
            }
            const float cost = visit(next);
            if (cost < here) {
                k = next;
                here = cost;
                step *= 2;
            } else if (step > 1) {
                step = 1;
            } else if (!reversed) {
                reversed = true;
                direction = -direction;
            } else {
                break;
            }
        }
    }

    Cost& cost_;
    float bestCost_ = 3.4e38f;
    int best_ = 0;
    int sinceBest_ = 0;
    int visits_ = 0;
};

// Runs one of the single-level scans (not BruteForce, not Pyramid) over `cost`; returns the visitor
// (best index, visit count).
template <class Cost>
ScanVisitor<Cost> runScan(ScanMethod method, const ScanParameters& p, glm::ivec2 texel, Cost& cost) {
    ScanVisitor<Cost> scan(cost);
    const int n = p.hypotheses;
    switch (method) {
    case ScanMethod::EarlyTermination:
        scan.forward(n, false, true, p.earlySteps);
        break;
    case ScanMethod::VariableStep:
        scan.forward(n, true, false, p.earlySteps);
        break;
    case ScanMethod::VariableStepEarly:
        scan.forward(n, true, true, p.earlySteps);
        break;
    case ScanMethod::Random:
        scan.random(texel, n, p.earlySteps);
        break;
    case ScanMethod::TopDown:
        scan.topDown(n);
        break;
    case ScanMethod::Hierarchical:
        scan.hierarchical(n);
        break;
    case ScanMethod::GradientDescent:
        scan.gradient(n, p.gradientStarts);
        break;
    case ScanMethod::BruteForce:
    case ScanMethod::Pyramid:
        scan.forward(n, false, false, p.earlySteps);
        break;
    }
    return scan;
}

} // namespace lf
