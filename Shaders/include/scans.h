// Which hypotheses of one texel a scan visits (DESIGN §2, thesis §3.5.1; docs/method.md "Scan variants"
// defines each), and the one dispatch over them that the renderer, the node and the CPU reference run.
// Every scan works on the indices 0..n-1 of the N evenly spaced hypotheses and returns the lowest cost it
// visited (the first visited on ties). Hosted (lf_shared.h), no include guard. The includer includes
// cost_curve.h first and defines ScanConstants gScan and `float hypothesisCost(int k)` (scan_cost.h does).

#ifndef __cplusplus
float hypothesisCost(int k);
#endif

struct ScanBest {
    float cost;
    int index;
    int sinceBest; // visits since the latest new best (0 right after one)
    int visits;    // hypotheses costed (the CPU reference reports them; the GPU drops the count)
    // Sub-step refinement: the costs of index - 1 and index + 1 where visited (-1 where not), and the
    // latest visit.
    float left;
    float right;
    int lastIndex;
    float lastCost;
};
ScanBest gBest;

void scanBegin() {
    gBest.cost = LF_HUGE;
    gBest.index = 0;
    gBest.sinceBest = 0;
    gBest.visits = 0;
    gBest.left = -1.0f;
    gBest.right = -1.0f;
    gBest.lastIndex = -2;
    gBest.lastCost = 0.0f;
}

float visit(int k) {
    float cost = hypothesisCost(k);
    gBest.visits += 1;
    if (cost < gBest.cost) {
        bool hadBest = gBest.cost < LF_HUGE;
        // The new best's neighbours: the previous best where it is one, else the latest visit.
        float left = gBest.lastIndex == k - 1 ? gBest.lastCost : -1.0f;
        gBest.left = hadBest && gBest.index == k - 1 ? gBest.cost : left;
        gBest.right = hadBest && gBest.index == k + 1 ? gBest.cost : -1.0f;
        gBest.cost = cost;
        gBest.index = k;
        gBest.sinceBest = 0;
    } else {
        if (k == gBest.index - 1) {
            gBest.left = cost;
        }
        if (k == gBest.index + 1) {
            gBest.right = cost;
        }
        gBest.sinceBest += 1;
    }
    gBest.lastIndex = k;
    gBest.lastCost = cost;
    return cost;
}

bool improved() {
    return gBest.sinceBest == 0;
}

// Brute force: every hypothesis into the streaming curve (saddle, border, argmin).
int scanBruteForce() {
    bool saddle = (gScan.flags & LF_FLAG_SADDLE) != 0u;
    bool border = (gScan.flags & LF_FLAG_BORDER) != 0u;
    int n = gScan.hypotheses;
    CurveChoice curve = curveBegin();
    for (int k = 0; k < n; ++k) {
        curveAdd(curve, hypothesisCost(k), n, saddle, gScan.saddleSensitivity, gScan.borderCheckCount);
    }
    gBest.visits += n;
    int chosen =
        curveFinish(curve, n, border, gScan.borderCheckCount, gScan.borderThreshold, gScan.borderTolerance);
    gBest.index = chosen;
    gBest.cost = curve.bestRaw;
    // Border detection may choose an end that is not the curve's best: no neighbours to refine with.
    gBest.left = chosen == curve.bestIndex ? curve.bestLeft : -1.0f;
    gBest.right = chosen == curve.bestIndex ? curve.bestRight : -1.0f;
    return chosen;
}

// In order from 0; `variable`: the step returns to 1 after a new best and doubles (up to
// LF_VARIABLE_MAX_STEP) otherwise; `stopEarly`: ends after `earlySteps` visits without a new best.
void scanForward(int n, bool variable, bool stopEarly, int earlySteps) {
    int step = 1;
    for (int k = 0; k < n; k += step) {
        visit(k);
        if (stopEarly && gBest.sinceBest >= earlySteps) {
            break;
        }
        if (variable) {
            step = improved() ? 1 : min(2 * step, LF_VARIABLE_MAX_STEP);
        }
    }
}

uint hashUint(uint x) { // PCG hash (Jarzynski & Olano 2020)
    uint state = x * 747796405u + 2891336453u;
    uint word = ((state >> ((state >> 28u) + 4u)) ^ state) * 277803737u;
    return (word >> 22u) ^ word;
}

int greatestCommonDivisor(int a, int b) {
    while (b != 0) {
        int t = a % b;
        a = b;
        b = t;
    }
    return a;
}

// A per-texel pseudo-random permutation k_i = (start + i·stride) mod n (stride coprime to n), ended
// after `earlySteps` visits without a new best.
void scanRandom(ivec2 texel, int n, int earlySteps) {
    uint h = hashUint(uint(texel.x) ^ hashUint(uint(texel.y)));
    int start = int(h % uint(n));
    int stride = 1 + int(hashUint(h) % uint(n - 1));
    while (greatestCommonDivisor(stride, n) != 1) {
        stride = stride % (n - 1) + 1;
    }
    for (int i = 0; i < n; ++i) {
        visit((start + i * stride) % n);
        if (gBest.sinceBest >= earlySteps) {
            break;
        }
    }
}

// Coarse to fine: both ends, then the midpoints of every gap for two levels (5 samples, gaps of G/4
// where G is the power of two >= n-1), then at each finer level the two midpoints next to the best so far
// (best ± gap), the gap halving down to 1.
void scanTopDown(int n) {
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
        int centre = gBest.index;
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
void scanHierarchical(int n) {
    int centre = (n - 1) / 2;
    int step = max(1, (n + 2) / 4);
    int previous = -1;
    for (int j = -2; j <= 2; ++j) {
        int k = clamp(centre + j * step, 0, n - 1);
        if (k != previous) {
            visit(k);
            previous = k;
        }
    }
    while (step > 1) {
        step = (step + 1) / 2;
        centre = gBest.index;
        previous = centre;
        for (int j = -2; j <= 2; ++j) {
            int k = clamp(centre + j * step, 0, n - 1);
            if (j != 0 && k != centre && k != previous) {
                visit(k);
                previous = k;
            }
        }
    }
}

// One descent branch inside [low, high] from its middle: probe k+1, else k-1, for the downhill direction;
// then steps that double after each improvement and fall back to 1 after an overshoot; when a single step
// fails the branch turns round once (the minimum may lie behind the last long step), and ends at the next
// failure.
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
        int next = clamp(k + direction * step, low, high);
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
        float cost = visit(next);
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

// `starts` descent branches, branch s inside part s of the range, [s·n/starts, (s+1)·n/starts − 1] (the
// parts tile the range, so no branch repeats another's work), from the part's middle.
void scanGradient(int n, int starts) {
    for (int s = 0; s < starts; ++s) {
        descend(s * n / starts, (s + 1) * n / starts - 1);
    }
}

// Pyramid refinement: coarse - steps .. coarse + steps, clamped to the range, in order.
void scanRefine(int n, int coarse, int steps) {
    for (int k = max(0, coarse - steps); k <= min(n - 1, coarse + steps); ++k) {
        visit(k);
    }
}

// The scan `scan` (LF_SCAN_*) of one texel over the gScan.hypotheses hypotheses: the chosen index.
// `texel` seeds the random scan; `coarse` is the pyramid's coarse index for LF_SCAN_PYRAMID_REFINE.
int scanHypotheses(int scan, ivec2 texel, int coarse) {
    int n = gScan.hypotheses;
    scanBegin();
    if (scan == LF_SCAN_BRUTE || scan == LF_SCAN_PYRAMID_COARSE) {
        return scanBruteForce();
    }
    if (scan == LF_SCAN_EARLY) {
        scanForward(n, false, true, gScan.earlySteps);
    } else if (scan == LF_SCAN_VARIABLE) {
        scanForward(n, true, false, gScan.earlySteps);
    } else if (scan == LF_SCAN_VARIABLE_EARLY) {
        scanForward(n, true, true, gScan.earlySteps);
    } else if (scan == LF_SCAN_RANDOM) {
        scanRandom(texel, n, gScan.earlySteps);
    } else if (scan == LF_SCAN_TOP_DOWN) {
        scanTopDown(n);
    } else if (scan == LF_SCAN_HIERARCHICAL) {
        scanHierarchical(n);
    } else if (scan == LF_SCAN_GRADIENT) {
        scanGradient(n, gScan.gradientStarts);
    } else {
        scanRefine(n, coarse, gScan.refineSteps);
    }
    return gBest.index;
}

// The chosen index `best` (scanHypotheses' result) as a fractional index. With sub-step refinement
// (LF_FLAG_SUB_STEP) it moves to the vertex of the parabola through the cost of `best` and its neighbours',
// within half a step (docs/method.md "Sub-step refinement"); a neighbour the scan did not visit is costed
// now. The range's ends stay where they are.
float chosenIndex(int best) {
    float k = float(best);
    bool refine = (gScan.flags & LF_FLAG_SUB_STEP) != 0u;
    if (refine && best > 0 && best < gScan.hypotheses - 1 && best == gBest.index) {
        float centre = gBest.cost;
        float left = gBest.left >= 0.0f ? gBest.left : hypothesisCost(best - 1);
        float right = gBest.right >= 0.0f ? gBest.right : hypothesisCost(best + 1);
        gBest.visits += (gBest.left >= 0.0f ? 0 : 1) + (gBest.right >= 0.0f ? 0 : 1);
        k += parabolaVertex(left, centre, right);
    }
    return k;
}
