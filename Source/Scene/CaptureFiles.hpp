#pragma once
// capture.json: what a capture did (distance, overlap, spacing, the asset frame and every ground-truth
// pose), so an evaluation can render the same poses through a proxy placed where the grid was.
#include <filesystem>

namespace lf::scene {

struct CaptureSettings;
struct CaptureReport;

void writeCaptureJson(const std::filesystem::path& file, const CaptureSettings& settings,
                      const CaptureReport& report);

} // namespace lf::scene
