// Images in and out through OpenImageIO. Writing is atomic: the image goes to a temporary file
// beside the target, which is renamed over it only once complete, so a reader (or a crash)
// never sees half an image. Failures are SceneErrors naming the file.
#pragma once

#include <span>
#include <string>
#include <vector>

namespace aether::rt {

struct Image {
    int width = 0, height = 0, channels = 0;
    std::vector<float> pixels; // row by row from the top, channels interleaved
};

// The format follows the extension: .exr (half floats up to three channels, 32-bit floats
// beyond: AOVs such as sample counts need them), .pfm, .hdr (RGBE), .png (8-bit sRGB, clamped
// to [0, 1]); all but EXR hold 1 or 3 channels. Values are linear in every case.
// `channelNames` names EXR channels; empty for OpenImageIO's defaults (R, G, B, A, ...).
void WriteImage(const std::string& path, const Image& image,
                std::span<const std::string> channelNames = {});

// Float pixels; 8- and 16-bit files are decoded from sRGB to linear unless `raw` is set.
Image ReadImage(const std::string& path, bool raw = false);

} // namespace aether::rt
