// A scene as plain data, every plugin's parameters read, typed and checked: what the loader
// makes of a Mitsuba XML file. Meshes are still references to files here; shapes/ turns them
// into triangles. Indices refer into the vectors of SceneDescription; -1 means none.
#pragma once

#include "math/rgb.h"
#include "math/transform.h"
#include "math/vector.h"
#include "scene/scene_error.h"
#include "scene/scene_node.h"

#include <memory>
#include <string>
#include <vector>

namespace aether::rt {

struct TextureDesc {
    enum class Type { Bitmap, Checkerboard };
    Type type = Type::Bitmap;
    std::string filename; // bitmap, resolved against the scene file's directory
    bool raw = false;     // bitmap: values are linear already (no sRGB decoding)
    bool nearestFilter = false;
    std::string wrapMode = "repeat"; // repeat, mirror, clamp
    Rgb color0{0.4f}, color1{0.2f};  // checkerboard
    Transform toUv;
    SourceLocation where;
};

// A colour parameter: a constant or a texture (then `texture` >= 0 and `value` is unused).
struct ColorParam {
    Rgb value;
    int texture = -1;
};

enum class MicrofacetType { Beckmann, Ggx };

struct BsdfDesc {
    enum class Type {
        Diffuse,
        TwoSided,
        Conductor,
        RoughConductor,
        Dielectric,
        RoughDielectric,
        Plastic,
        RoughPlastic
    };
    Type type = Type::Diffuse;
    std::string id;
    ColorParam reflectance{Rgb(0.5f)};         // diffuse
    ColorParam diffuseReflectance{Rgb(0.5f)};  // plastic, roughplastic
    ColorParam specularReflectance{Rgb(1.0f)}; // conductors, dielectrics, plastics
    ColorParam specularTransmittance{Rgb(1.0f)};
    Rgb eta{0.0f}, k{1.0f};                     // conductors
    float intIor = 1.5046f, extIor = 1.000277f; // dielectrics, plastics
    MicrofacetType distribution = MicrofacetType::Beckmann;
    float alphaU = 0.1f, alphaV = 0.1f;
    bool sampleVisible = true;
    bool nonlinear = false;    // plastics
    int front = -1, back = -1; // twosided: nested BSDFs (back == front when only one is given)
    SourceLocation where;
};

struct EmitterDesc {
    enum class Type { Area, Point, Constant, Envmap };
    Type type = Type::Area;
    Rgb radiance{1.0f};   // area, constant
    Rgb intensity{1.0f};  // point
    Vec3f position;       // point
    std::string filename; // envmap
    float scale = 1.0f;   // envmap
    Transform toWorld;    // envmap, point
    float samplingWeight = 1.0f;
    int shape = -1; // area: the shape it is attached to
    SourceLocation where;
};

struct ShapeDesc {
    enum class Type { Obj, Ply, Serialized, Rectangle, Cube, Disk, Sphere };
    Type type = Type::Obj;
    std::string id;
    std::string filename; // obj, ply, serialized: resolved against the scene file's directory
    Transform toWorld;
    bool faceNormals = false;
    bool flipNormals = false;
    bool flipTexCoords = true; // obj only
    int shapeIndex = 0;        // serialized
    Vec3f center;              // sphere (folded into toWorld for the others)
    float radius = 1.0f;
    int bsdf = -1;
    int emitter = -1; // area emitter
    SourceLocation where;
};

struct FilmDesc {
    enum class Type { HdrFilm, LdrFilm };
    enum class Filter { Box, Gaussian };
    Type type = Type::HdrFilm;
    int width = 768, height = 576;
    std::string fileFormat = "openexr";
    std::string pixelFormat = "rgb";
    std::string componentFormat = "float16";
    Filter filter = Filter::Gaussian;
    float filterRadius = 0.5f; // box: half-width in pixels
    float filterStddev = 0.5f; // gaussian
    SourceLocation where;
};

struct SamplerDesc {
    std::string type = "independent";
    int sampleCount = 4;
    int seed = 0;
};

enum class FovAxis { X, Y, Diagonal, Smaller, Larger };

struct SensorDesc {
    enum class Type { Perspective, ThinLens };
    Type type = Type::Perspective;
    Transform toWorld;
    float fov = 90.0f; // degrees, along fovAxis
    FovAxis fovAxis = FovAxis::X;
    float nearClip = 0.01f, farClip = 10000.0f;
    float apertureRadius = 0.0f;    // thinlens
    float focusDistance = 10000.0f; // defaults to farClip, as in Mitsuba
    FilmDesc film;
    SamplerDesc sampler;
    SourceLocation where;
};

// The integrator's type and parameters are the integrator's business (it is written in the
// language); they are handed through unread. The integrator reads what it declares and then
// reports the rest with ReportUnused(), so a misspelt parameter is still an error.
struct IntegratorDesc {
    std::string type = "path";
    std::shared_ptr<const SceneNode> node; // null when the scene names no integrator
};

struct SceneDescription {
    std::string file;
    IntegratorDesc integrator;
    std::vector<SensorDesc> sensors;
    std::vector<ShapeDesc> shapes;
    std::vector<BsdfDesc> bsdfs;
    std::vector<TextureDesc> textures;
    std::vector<EmitterDesc> emitters;
    std::vector<std::string> warnings; // "file:line: warning: ..."
};

} // namespace aether::rt
