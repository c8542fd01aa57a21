#pragma once
// Turning an equirectangular HDR environment into the mirror-ball light probe
// the environment-map shader reads (see render/probe_mapping.h for both
// mappings), and tone-mapping it for 8-bit files.
#include "base/result.h"
#include "base/image.h"

#include <filesystem>

namespace ps::io {

struct ProbeSettings {
  int size = 512;          // output width and height in pixels, 1..16384
  float exposure = 0.0f;   // stops: colours are multiplied by 2^exposure
  int samplesPerAxis = 4;  // stratified samples per pixel per axis, 1..16
};

// Resamples `equirect` (1 or 2 channels are grey, 3 or 4 are RGB; alpha is
// ignored) into a size x size RGB probe of linear floats. Outside the disc is
// black; pixels on the rim are partly covered and so partly black.
//
// Filtering: the probe squeezes the whole hemisphere behind the ball into
// its rim, and the equirect stretches the poles across its full width, so a
// probe pixel can cover many source texels along one axis and few along the
// other. The source is therefore pre-filtered into a rip-map (box-filtered
// levels halving width and height independently; u wraps, v clamps). Each
// output pixel is split into samplesPerAxis^2 stratified sub-pixels; each
// sub-pixel's footprint in the source is measured from finite differences of
// the mapping to its neighbouring sub-pixels (longitude differences taken
// the short way round) and selects a rip-map level per axis, interpolated
// between levels and bilinearly within them. Averaging the sub-pixels
// box-filters the pixel and antialiases the disc's edge.
Result<ps::Image> equirectToProbe(const ps::Image& equirect, const ProbeSettings& settings);

// For 8-bit display files: the ACES filmic curve fitted by Narkowicz (2015),
// f(x) = x(2.51x + 0.03) / (x(2.43x + 0.59) + 0.14), per colour channel on
// linear input, then the sRGB transfer function; results lie in [0,1]. It
// keeps mid-tones near linear and rolls bright sky off to white rather than
// clipping. The grey channel of a 1- or 2-channel image is treated like a
// colour; alpha (the 2nd of two or 4th of four channels) is only clamped.
ps::Image toneMapToDisplay(const ps::Image& linear);

// Loads `in`, converts it, and writes `out`: linear floats for float formats
// (.exr, .hdr), otherwise tone-mapped sRGB at the format's default depth.
Status convertProbeFile(const std::filesystem::path& in, const std::filesystem::path& out,
                        const ProbeSettings& settings);

}  // namespace ps::io
