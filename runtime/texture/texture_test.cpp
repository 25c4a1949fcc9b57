#include "film/image_io.h"
#include "scene/scene_error.h"
#include "texture/texture.h"

#include <catch2/catch.hpp>

#include <filesystem>

using namespace aether::rt;
namespace fs = std::filesystem;

namespace {

// A 2 x 2 image, written where a test can read it back; PFM keeps floats exact.
TextureDesc Bitmap(const std::string& name, const std::string& ext = ".pfm") {
    const fs::path dir = fs::temp_directory_path() / "aether_texture_test";
    fs::create_directories(dir);
    TextureDesc desc;
    desc.filename = (dir / (name + ext)).string();
    // Top row: 0 and 1; bottom row: 2 and 3 (red); green and blue constant.
    WriteImage(desc.filename,
               {2, 2, 3, {0, 0.5f, 0.25f, 1, 0.5f, 0.25f, 2, 0.5f, 0.25f, 3, 0.5f, 0.25f}});
    return desc;
}

} // namespace

TEST_CASE("bitmaps interpolate bilinearly between texel centres", "[texture]") {
    const BitmapTexture texture(Bitmap("bilinear"));
    // uv (0, 0) is the top-left corner; texel centres at 1/4 and 3/4.
    CHECK(texture.Eval({0.25f, 0.25f}) == Rgb(0, 0.5f, 0.25f));
    CHECK(texture.Eval({0.75f, 0.75f}).r == 3);
    CHECK(texture.Eval({0.5f, 0.25f}).r == Approx(0.5f));
    CHECK(texture.Eval({0.5f, 0.5f}).r == Approx(1.5f));
    CHECK(texture.Eval({0.5f, 0.5f}).g == Approx(0.5f));
    // Repeat (the default): the left edge blends the first and last columns.
    CHECK(texture.Eval({0, 0.25f}).r == Approx(0.5f));
    CHECK(texture.Eval({1.25f, -0.75f}).r == Approx(0.0f).margin(1e-6));
}

TEST_CASE("bitmap wrap modes and the nearest filter", "[texture]") {
    TextureDesc desc = Bitmap("wrap");
    desc.wrapMode = "clamp";
    CHECK(BitmapTexture(desc).Eval({-3, 0.25f}).r == 0);
    CHECK(BitmapTexture(desc).Eval({0, 0.25f}).r == 0);
    desc.wrapMode = "mirror";
    // Texel -1 mirrors to 0 and texel 2 to 1, so the edges are flat.
    CHECK(BitmapTexture(desc).Eval({0, 0.25f}).r == 0);
    CHECK(BitmapTexture(desc).Eval({1, 0.75f}).r == 3);
    CHECK(BitmapTexture(desc).Eval({1.25f, 0.25f}).r == Approx(1.0f));
    desc.wrapMode = "repeat";
    desc.nearestFilter = true;
    CHECK(BitmapTexture(desc).Eval({0.49f, 0.51f}).r == 2);
    CHECK(BitmapTexture(desc).Eval({0.51f, 0.49f}).r == 1);
}

TEST_CASE("8-bit bitmaps are decoded from sRGB unless raw", "[texture]") {
    TextureDesc desc;
    desc.filename = (fs::temp_directory_path() / "aether_texture_test" / "srgb.png").string();
    fs::create_directories(fs::path(desc.filename).parent_path());
    // Linear 0.5 is stored as the sRGB byte 188 (0.7373).
    WriteImage(desc.filename, {1, 1, 3, {0.5f, 0.5f, 0.5f}});
    // One 8-bit step near 188 is ~0.0045 in linear terms.
    CHECK(BitmapTexture(desc).Eval({0.3f, 0.3f}).r == Approx(0.5f).margin(0.003));
    desc.raw = true;
    CHECK(BitmapTexture(desc).Eval({0.3f, 0.3f}).r == Approx(188.0f / 255).margin(1e-6));
    desc.filename += ".missing.png";
    CHECK_THROWS_AS(BitmapTexture(desc), SceneError);
}

TEST_CASE("the checkerboard alternates per half unit after to_uv", "[texture]") {
    TextureDesc desc;
    desc.type = TextureDesc::Type::Checkerboard;
    desc.color0 = Rgb(1, 0, 0);
    desc.color1 = Rgb(0, 0, 1);
    const Texture plain(desc);
    CHECK(plain.Eval({0.25f, 0.25f}) == Rgb(1, 0, 0));
    CHECK(plain.Eval({0.75f, 0.25f}) == Rgb(0, 0, 1));
    CHECK(plain.Eval({0.75f, 0.75f}) == Rgb(1, 0, 0));
    CHECK(plain.Eval({-0.25f, 0.25f}) == Rgb(0, 0, 1)); // fractional part 0.75
    desc.toUv = Transform::Scale({4, 4, 1});
    const Texture scaled(desc);
    CHECK(scaled.Eval({0.1f, 0.05f}) == Rgb(1, 0, 0));  // (0.4, 0.2): both below 1/2
    CHECK(scaled.Eval({0.15f, 0.05f}) == Rgb(0, 0, 1)); // (0.6, 0.2)
}
