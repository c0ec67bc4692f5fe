// Choosing the focus from one pixel's dispersion curve: saddle (thesis Alg. 2), border (Alg. 3), argmin.
// Mirrors Source/Render/CostCurve.cpp; keep them in step. Expects `float costs[HYPOTHESES]` in scope
// of the caller, passed as inout.
#ifndef LF_COST_CURVE_GLSL
#define LF_COST_CURVE_GLSL

void applySaddleDetection(inout float costs[HYPOTHESES], float sensitivity) {
    float maxCost = costs[0];
    for (int k = 1; k < HYPOTHESES; ++k) {
        maxCost = max(maxCost, costs[k]);
    }
    if (!(maxCost > 0.0)) {
        return;
    }
    float previous = costs[0];
    for (int k = 1; k + 1 < HYPOTHESES; ++k) {
        float current = costs[k];
        float next = costs[k + 1];
        if (current < previous && current < next) {
            float saddle = (abs(current - previous) + abs(current - next)) / maxCost;
            costs[k] = current - saddle * sensitivity * maxCost;
        }
        previous = current;
    }
}

void applyBorderDetection(inout float costs[HYPOTHESES], int checkCount, float threshold, float tolerance) {
    if (checkCount < 2 || checkCount > HYPOTHESES) {
        return;
    }
    bool atEnd = costs[0] > costs[HYPOTHESES - 1];
    int first = atEnd ? HYPOTHESES - checkCount : 0;
    int extreme = atEnd ? HYPOTHESES - 1 : 0;
    if (!(costs[extreme] < threshold)) {
        return;
    }
    for (int i = 0; i + 1 < checkCount; ++i) {
        if (abs(costs[first + i] - costs[first + i + 1]) > tolerance) {
            return;
        }
    }
    costs[extreme] = -1.0;
}

int argminIndex(float costs[HYPOTHESES]) {
    int best = 0;
    for (int k = 1; k < HYPOTHESES; ++k) {
        if (costs[k] < costs[best]) {
            best = k;
        }
    }
    return best;
}

#endif
