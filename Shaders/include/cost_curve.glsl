// Choosing the focus from one pixel's dispersion curve while it is being computed: saddle (thesis
// Alg. 2), border (Alg. 3) and argmin in one streaming pass, without storing the curve (a per-pixel
// array indexed dynamically is slow to compile and to run on many drivers). Gives exactly the choice of
// chooseHypothesis in Source/Render/CostCurve.cpp, which works on the stored curve; keep them in step.
#ifndef LF_COST_CURVE_GLSL
#define LF_COST_CURVE_GLSL

struct CurveChoice {
    int count;          // values seen
    float previous;     // raw value k - 2
    float current;      // raw value k - 1, its edited value is decided by the next one
    float first;        // raw value 0
    float lastEdited;   // edited value of k - 1 once decided (for the flatness runs)
    float bestValue;    // lowest edited value decided so far
    int bestIndex;
    bool headFlat;      // edited values 0 .. checkCount-1 step by at most the tolerance
    bool tailFlat;      // edited values N-checkCount .. N-1 likewise
};

CurveChoice curveBegin() { return CurveChoice(0, 0.0, 0.0, 0.0, 0.0, 3.4e38, 0, true, true); }

// Records the final (edited) value of hypothesis k.
void curveDecide(inout CurveChoice c, int k, float edited, int n, int checkCount, float tolerance) {
    if (k > 0) {
        float step = abs(edited - c.lastEdited);
        if (k < checkCount && step > tolerance) {
            c.headFlat = false;
        }
        if (k > n - checkCount && step > tolerance) {
            c.tailFlat = false;
        }
    }
    c.lastEdited = edited;
    if (edited < c.bestValue) {
        c.bestValue = edited;
        c.bestIndex = k;
    }
}

void curveAdd(inout CurveChoice c, float value, int n, bool saddle, float sensitivity, int checkCount,
              float tolerance) {
    int k = c.count;
    if (k == 0) {
        c.first = value;
    } else {
        // Value k - 1 is now final: a strict interior local minimum is lowered by its saddle depth.
        float edited = c.current;
        if (saddle && k >= 2 && c.current < c.previous && c.current < value) {
            edited = c.current - sensitivity * (abs(c.current - c.previous) + abs(c.current - value));
        }
        curveDecide(c, k - 1, edited, n, checkCount, tolerance);
    }
    c.previous = c.current;
    c.current = value;
    c.count = k + 1;
}

int curveFinish(inout CurveChoice c, int n, bool border, int checkCount, float threshold, float tolerance) {
    curveDecide(c, n - 1, c.current, n, checkCount, tolerance); // the last value is never a saddle
    if (border && checkCount >= 2 && checkCount <= n) {
        bool atEnd = c.first > c.current;
        float extreme = atEnd ? c.current : c.first;
        bool isFlat = atEnd ? c.tailFlat : c.headFlat;
        if (extreme < threshold && isFlat) {
            // The stored-curve version sets the extreme value to -1 and takes the first minimum.
            if (atEnd ? (-1.0 < c.bestValue) : (-1.0 <= c.bestValue)) {
                return atEnd ? n - 1 : 0;
            }
        }
    }
    return c.bestIndex;
}

#endif
