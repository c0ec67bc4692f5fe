#pragma once
// A lenticular display's calibration (DESIGN §7): the JSON file a Looking Glass device reports, and the
// constants of thesis Eq. 4.3 derived from it.
//
// Fields (each a number, or an object {"value": number} as the device writes them):
//   pitch       lenticules per inch along the slant            required
//   slope       slant of the lenticules (screen rows per lens  required, not 0
//               column step)
//   center      phase of the lens array, in lens periods       required
//   DPI         pixels per inch of the panel                   required, > 0
//   screenW     panel width, px                                required, whole, 1..16384
//   screenH     panel height, px                               required, whole, 1..16384
//   flipImageX  1: the panel is mirrored horizontally          optional, 0 or 1 (default 0)
//   viewCone    degrees the views span                         optional, > 0 (default 40)
//   subpixelOrder  "RGB" or "BGR" (left to right on the panel) optional (default "RGB"); the vendor's
//   flipSubp    1 = BGR, the same thing as a number            optional, 0 or 1
// Other fields (serial, configVersion, ...) are ignored.
#include <filesystem>
#include <string>
#include <string_view>

namespace lf::display {

struct Calibration {
    double pitch = 0.0;
    double slope = 0.0;
    double center = 0.0;
    double dpi = 0.0;
    int screenWidth = 0;
    int screenHeight = 0;
    bool flipX = false;
    bool bgr = false; // subpixels B, G, R from left to right
    double viewConeDegrees = 40.0;
};

// Parses calibration JSON. lf::Error names `source` and the field that is missing, not a number or out of
// range ("calibration lkg.json: field 'pitch' is missing").
Calibration parseCalibration(std::string_view json, const std::string& source);
Calibration loadCalibration(const std::filesystem::path& path);
// The JSON text of a calibration (numbers as plain values), which parseCalibration reads back.
std::string calibrationJson(const Calibration& calibration);

// The constants of Eq. 4.3 for x, y normalised to [0, 1] over the panel (DESIGN §7):
//   p = pitch · screenW / DPI · cos(atan(1 / slope))   lens periods across the panel's width
//   t = screenH / (screenW · slope)                    tilt: the lens phase's change per unit of y
//   s = 1 / (3 · screenW)                              one subpixel
//   c = center
// A horizontally flipped panel negates t and s and adds ½ to c.
struct LenticularConstants {
    double pitch = 0.0;    // p
    double tilt = 0.0;     // t
    double subpixel = 0.0; // s
    double centre = 0.0;   // c
};
LenticularConstants lenticularConstants(const Calibration& calibration);

} // namespace lf::display
