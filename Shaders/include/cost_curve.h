// Choosing the focus from one texel's dispersion curve (one value per hypothesis, in order) while it is
// being computed: saddle (thesis Alg. 2), border (Alg. 3) and argmin in one streaming pass, without storing
// the curve (a per-texel array indexed dynamically is slow to compile and to run on many drivers).
// docs/method.md "Focus scan" defines the choice. Shared GLSL/C++ (lf_shared.h); include after lf_shared.h.
#ifndef LF_COST_CURVE_H
#define LF_COST_CURVE_H

#ifdef __cplusplus
namespace lf::shader {
#endif

struct CurveChoice {
    int count;        // values seen
    float previous;   // raw value k - 2
    float current;    // raw value k - 1, its edited value is decided by the next one
    float first;      // raw value 0
    float lastEdited; // edited value of k - 1 once decided (for the flatness runs)
    float bestValue;  // lowest edited value decided so far
    float highest;    // highest edited value decided so far (with bestValue: the curve's contrast)
    int bestIndex;
    float headStep; // largest step between edited values 0 .. checkCount-1
    float tailStep; // largest step between edited values N-checkCount .. N-1
    // Raw values of the best so far and of its neighbours (-1: none), for sub-step refinement.
    float bestRaw;
    float bestLeft;
    float bestRight;
};

LF_INLINE CurveChoice curveBegin() {
    CurveChoice c;
    c.count = 0;
    c.previous = 0.0f;
    c.current = 0.0f;
    c.first = 0.0f;
    c.lastEdited = 0.0f;
    c.bestValue = LF_HUGE;
    c.highest = -LF_HUGE;
    c.bestIndex = 0;
    c.headStep = 0.0f;
    c.tailStep = 0.0f;
    c.bestRaw = LF_HUGE;
    c.bestLeft = -1.0f;
    c.bestRight = -1.0f;
    return c;
}

// Records the final (edited) value of hypothesis k, whose raw value is `raw` between raw neighbours `left`
// and `right` (-1 where there is none).
LF_INLINE void curveDecide(LF_INOUT(CurveChoice) c, int k, float edited, float left, float raw, float right,
                           int n, int checkCount) {
    if (k > 0) {
        float step = abs(edited - c.lastEdited);
        if (k < checkCount) {
            c.headStep = max(c.headStep, step);
        }
        if (k > n - checkCount) {
            c.tailStep = max(c.tailStep, step);
        }
    }
    c.lastEdited = edited;
    c.highest = max(c.highest, edited);
    if (edited < c.bestValue) {
        c.bestValue = edited;
        c.bestIndex = k;
        c.bestRaw = raw;
        c.bestLeft = left;
        c.bestRight = right;
    }
}

// The next value of the curve. Saddle (Alg. 2): a strict interior local minimum k is lowered by
// sensitivity × (|c_k − c_{k−1}| + |c_k − c_{k+1}|), decided once value k + 1 is known.
LF_INLINE void curveAdd(LF_INOUT(CurveChoice) c, float value, int n, bool saddle, float sensitivity,
                        int checkCount) {
    int k = c.count;
    if (k == 0) {
        c.first = value;
    } else {
        float edited = c.current;
        if (saddle && k >= 2 && c.current < c.previous && c.current < value) {
            edited = c.current - sensitivity * (abs(c.current - c.previous) + abs(c.current - value));
        }
        curveDecide(c, k - 1, edited, k >= 2 ? c.previous : -1.0f, c.current, value, n, checkCount);
    }
    c.previous = c.current;
    c.current = value;
    c.count = k + 1;
}

// The chosen index once all n values are in. Border (Alg. 3): the end of the curve with the lower value wins
// where it ties with the minimum and lies on a flat tail, both relative to the curve's contrast C (highest
// minus lowest edited value): its value is at most threshold·C above the minimum, and its last `checkCount`
// values step by at most tolerance·C. So a distant, textureless background whose tail is as low as anything
// goes to the end of the range, and a texel whose minimum stands out of its curve keeps it (docs/method.md
// "Border detection": the thesis' absolute units fired on most texels of real captures).
LF_INLINE int curveFinish(LF_INOUT(CurveChoice) c, int n, bool border, int checkCount, float threshold,
                          float tolerance) {
    // The last value is never a saddle.
    curveDecide(c, n - 1, c.current, n >= 2 ? c.previous : -1.0f, c.current, -1.0f, n, checkCount);
    if (border && checkCount >= 2 && checkCount <= n) {
        bool atEnd = c.first > c.current;
        float extreme = atEnd ? c.current : c.first;
        float contrast = c.highest - c.bestValue;
        float step = atEnd ? c.tailStep : c.headStep;
        if (extreme - c.bestValue <= threshold * contrast && step <= tolerance * contrast) {
            return atEnd ? n - 1 : 0;
        }
    }
    return c.bestIndex;
}

// Sub-step refinement: the offset, in hypothesis steps, of the vertex of the parabola through a minimum's
// cost `centre` and its neighbours' `left` and `right`, within half a step; 0 where the three do not bend
// upwards (or a neighbour is unknown, -1).
LF_INLINE float parabolaVertex(float left, float centre, float right) {
    float curvature = left - 2.0f * centre + right;
    if (left < 0.0f || right < 0.0f || !(curvature > 0.0f)) {
        return 0.0f;
    }
    return clamp(0.5f * (left - right) / curvature, -0.5f, 0.5f);
}

#ifdef __cplusplus
} // namespace lf::shader
#endif

#endif
