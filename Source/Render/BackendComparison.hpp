#pragma once
// How closely the GPU renderer must follow the CPU reference, and the measures it is held to: the
// stated GPU-vs-CPU tolerance of Tests/Render/GpuRendererTests.cpp (also `lightfield compare`,
// docs/cli.md). Near-ties between focus hypotheses may flip with ~1/255 sampling differences (lavapipe
// filters 8-bit textures with fixed-point weights), so the focus maps are compared by the fraction of
// texels that land more than one or three hypothesis steps apart, not texel by texel.
#include "Core/Image.hpp"
#include "Render/Renderer.hpp"

namespace lf {

struct BackendTolerance {
    double maxBeyondOneStep = 0.03;     // at most 3 % of focus-map texels more than one step apart
    double maxBeyondThreeSteps = 0.005; // at most 0.5 % more than three steps apart
    double minPsnrDb = 50.0;            // the two novel views more than 50 dB PSNR from each other
};
inline constexpr BackendTolerance kBackendTolerance{};

// A texel is "beyond N steps" when the maps differ by more than (N + kStepSlack) hypothesis steps; the
// slack keeps texels exactly N hypotheses apart (up to float rounding of the step) out of the count.
inline constexpr float kStepSlack = 0.01f;

struct BackendDifference {
    double maxAbsColour = 0.0;     // largest |a - b| over every colour sample (RGBA), in [0, 1] units
    double psnrDb = 0.0;           // PSNR between the two novel views (RGB); +infinity when identical
    double beyondOneStep = 0.0;    // fraction of focus-map texels more than one step apart
    double beyondThreeSteps = 0.0; // fraction more than three steps apart
};

// Largest absolute difference of any sample. Throws lf::Error unless both have the same size and
// channel count.
double maxAbsDifference(const ImageF& a, const ImageF& b);

// Fraction of samples whose values differ by more than `tolerance`; 0 for empty images. Throws
// lf::Error unless both have the same size and channel count.
double disagreement(const ImageF& a, const ImageF& b, float tolerance);

// The spacing of `hypotheses` evenly spaced disparities over `range` (end points included).
float hypothesisStep(const FocusRange& range, int hypotheses);

// `test` (the GPU render) against `reference` (the CPU render) of the same view with the same settings;
// the hypothesis step is the reference's scan range over settings.hypotheses. Throws lf::Error when the
// colour or focus-map sizes differ.
BackendDifference compareRenders(const RenderResult& test, const RenderResult& reference,
                                 const FocusSettings& settings);

bool withinTolerance(const BackendDifference& difference,
                     const BackendTolerance& tolerance = kBackendTolerance);

} // namespace lf
