#include "film/image_io.h"

#include "scene/scene_error.h"

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>
#include <OpenImageIO/imageio.h>
#include <unistd.h>

#include <atomic>
#include <bit>
#include <cctype>
#include <filesystem>
#include <fstream>

namespace aether::rt {

namespace {

namespace fs = std::filesystem;

std::string Extension(const std::string& path) {
    std::string ext = fs::path(path).extension().string();
    for (char& c : ext) {
        c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    }
    return ext;
}

// A name beside `path`, unique to this process and call, with the same extension (which is how
// OpenImageIO picks the format).
std::string TemporaryName(const std::string& path) {
    static std::atomic<unsigned> counter{0};
    const fs::path p(path);
    return (p.parent_path()
            / ("." + p.stem().string() + ".tmp" + std::to_string(getpid()) + "-"
               + std::to_string(counter++) + p.extension().string()))
        .string();
}

// OpenImageIO 2.4 reads PFM but writes .pfm files as 8-bit PPM, so PFM is written here:
// "PF" (three channels), the size, a negative scale for little-endian floats, then rows from
// the bottom up.
void WritePfm(const std::string& path, const Image& image) {
    static_assert(std::endian::native == std::endian::little);
    std::ofstream out(path, std::ios::binary);
    out << (image.channels == 1 ? "Pf" : "PF") << '\n'
        << image.width << ' ' << image.height << "\n-1\n";
    const auto rowFloats = static_cast<size_t>(image.width) * static_cast<size_t>(image.channels);
    for (int y = image.height - 1; y >= 0; --y) {
        out.write(
            reinterpret_cast<const char*>(image.pixels.data() + static_cast<size_t>(y) * rowFloats),
            static_cast<std::streamsize>(rowFloats * sizeof(float)));
    }
    if (!out.flush()) {
        throw SceneError({path, 0}, "cannot write the image");
    }
}

void MoveIntoPlace(const std::string& temporary, const std::string& path) {
    std::error_code ec;
    fs::rename(temporary, path, ec);
    if (ec) {
        std::error_code ignored;
        fs::remove(temporary, ignored);
        throw SceneError({path, 0}, "cannot move the finished image into place: " + ec.message());
    }
}

} // namespace

void WriteImage(const std::string& path, const Image& image,
                std::span<const std::string> channelNames) {
    const std::string ext = Extension(path);
    if (ext != ".exr" && ext != ".png" && ext != ".pfm" && ext != ".hdr") {
        throw SceneError({path, 0}, "unsupported image format \"" + ext
                                        + "\" (expected .exr, .png, .pfm or .hdr)");
    }
    if (image.width <= 0 || image.height <= 0 || image.channels <= 0
        || image.pixels.size()
               != static_cast<size_t>(image.width) * static_cast<size_t>(image.height)
                      * static_cast<size_t>(image.channels)) {
        throw SceneError({path, 0}, "image dimensions do not match its pixel data");
    }
    if (!channelNames.empty() && channelNames.size() != static_cast<size_t>(image.channels)) {
        throw SceneError({path, 0}, "image channel names do not match its channel count");
    }
    if (ext != ".exr" && image.channels != 1 && image.channels != 3) {
        throw SceneError({path, 0}, ext.substr(1) + " images hold 1 or 3 channels, not "
                                        + std::to_string(image.channels));
    }
    if (ext == ".pfm") {
        const std::string temporary = TemporaryName(path);
        try {
            WritePfm(temporary, image);
        } catch (const SceneError&) {
            std::error_code ignored;
            fs::remove(temporary, ignored);
            throw SceneError({path, 0}, "cannot write the image");
        }
        MoveIntoPlace(temporary, path);
        return;
    }
    OIIO::ImageSpec spec(image.width, image.height, image.channels, OIIO::TypeDesc::FLOAT);
    if (!channelNames.empty()) {
        spec.channelnames.assign(channelNames.begin(), channelNames.end());
    }
    OIIO::ImageBuf buffer(spec);
    buffer.set_pixels(OIIO::ROI::All(), OIIO::TypeDesc::FLOAT, image.pixels.data());
    OIIO::ImageBuf out;
    OIIO::TypeDesc format = OIIO::TypeDesc::FLOAT;
    if (ext == ".png") {
        // Linear to sRGB, clamped: what 8 bits can hold.
        OIIO::ImageBuf clamped = OIIO::ImageBufAlgo::clamp(buffer, 0.0f, 1.0f);
        out = OIIO::ImageBufAlgo::colorconvert(clamped, "linear", "sRGB");
        format = OIIO::TypeDesc::UINT8;
    } else {
        out.copy(buffer);
        const bool half = ext == ".exr" && image.channels <= 3;
        format = half ? OIIO::TypeDesc::HALF : OIIO::TypeDesc::FLOAT; // .hdr: RGBE
    }
    if (out.has_error()) {
        throw SceneError({path, 0}, "cannot prepare the image: " + out.geterror());
    }
    const std::string temporary = TemporaryName(path);
    if (!out.write(temporary, format)) {
        std::error_code ignored;
        fs::remove(temporary, ignored);
        throw SceneError({path, 0}, "cannot write the image: " + out.geterror());
    }
    MoveIntoPlace(temporary, path);
}

Image ReadImage(const std::string& path, bool raw) {
    OIIO::ImageBuf buffer(path);
    if (!buffer.read(0, 0, true, OIIO::TypeDesc::FLOAT)) {
        throw SceneError({path, 0}, "cannot read image: " + buffer.geterror());
    }
    const OIIO::ImageSpec spec = buffer.spec();
    const OIIO::TypeDesc stored = buffer.nativespec().format;
    const bool integer =
        stored.basetype == OIIO::TypeDesc::UINT8 || stored.basetype == OIIO::TypeDesc::UINT16;
    if (integer && !raw) {
        buffer = OIIO::ImageBufAlgo::colorconvert(buffer, "sRGB", "linear");
        if (buffer.has_error()) {
            throw SceneError({path, 0}, "cannot decode sRGB: " + buffer.geterror());
        }
    }
    Image image;
    image.width = spec.width;
    image.height = spec.height;
    image.channels = spec.nchannels;
    image.pixels.resize(static_cast<size_t>(spec.width) * static_cast<size_t>(spec.height)
                        * static_cast<size_t>(spec.nchannels));
    if (!buffer.get_pixels(OIIO::ROI::All(), OIIO::TypeDesc::FLOAT, image.pixels.data())) {
        throw SceneError({path, 0}, "cannot read image pixels: " + buffer.geterror());
    }
    return image;
}

} // namespace aether::rt
