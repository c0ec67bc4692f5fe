#pragma once
// The values the shaders switch on (Shaders/include/lf_shared.h, written once for GLSL and C++) are the
// C++ enumerators', checked here at compile time for every enumerator: reordering an enum on either side
// fails the build. Tests/Render/ShaderEnumMismatch.cpp swaps two values and CTest expects that compile to
// fail with these messages.
#include "Render/FocusSettings.hpp"
#include "lf_shared.h"

#define LF_CHECK_SHADER_ENUM(cpp, glsl)                                                                      \
    static_assert(int(cpp) == (glsl), #cpp " is not " #glsl ": the C++ and GLSL enum orders differ")

LF_CHECK_SHADER_ENUM(lf::ScanMethod::BruteForce, LF_SCAN_BRUTE);
LF_CHECK_SHADER_ENUM(lf::ScanMethod::EarlyTermination, LF_SCAN_EARLY);
LF_CHECK_SHADER_ENUM(lf::ScanMethod::VariableStep, LF_SCAN_VARIABLE);
LF_CHECK_SHADER_ENUM(lf::ScanMethod::VariableStepEarly, LF_SCAN_VARIABLE_EARLY);
LF_CHECK_SHADER_ENUM(lf::ScanMethod::Random, LF_SCAN_RANDOM);
LF_CHECK_SHADER_ENUM(lf::ScanMethod::TopDown, LF_SCAN_TOP_DOWN);
LF_CHECK_SHADER_ENUM(lf::ScanMethod::Hierarchical, LF_SCAN_HIERARCHICAL);
LF_CHECK_SHADER_ENUM(lf::ScanMethod::GradientDescent, LF_SCAN_GRADIENT);
LF_CHECK_SHADER_ENUM(lf::ScanMethod::Pyramid, LF_SCAN_PYRAMID);

LF_CHECK_SHADER_ENUM(lf::DispersionMetric::Variance, LF_METRIC_VARIANCE);
LF_CHECK_SHADER_ENUM(lf::DispersionMetric::TotalRange, LF_METRIC_RANGE);
LF_CHECK_SHADER_ENUM(lf::DispersionMetric::ElementRange, LF_METRIC_ELEMENT_RANGE);
LF_CHECK_SHADER_ENUM(lf::DispersionMetric::MeanAbsoluteDifference, LF_METRIC_MAD);

LF_CHECK_SHADER_ENUM(lf::EdgeSampling::Clamp, LF_EDGE_CLAMP);
LF_CHECK_SHADER_ENUM(lf::EdgeSampling::Mirror, LF_EDGE_MIRROR);
LF_CHECK_SHADER_ENUM(lf::EdgeSampling::Blend, LF_EDGE_BLEND);
LF_CHECK_SHADER_ENUM(lf::EdgeSampling::Alternate, LF_EDGE_ALTERNATE);

LF_CHECK_SHADER_ENUM(lf::Resampling::Bilinear, LF_RESAMPLING_BILINEAR);
LF_CHECK_SHADER_ENUM(lf::Resampling::CatmullRom, LF_RESAMPLING_CUBIC);
