#include "shapes/ply_reader.h"

#include "scene/scene_error.h"

#include <bit>
#include <cstring>
#include <fstream>
#include <sstream>

namespace aether::rt {

namespace {

enum class Scalar { Int8, UInt8, Int16, UInt16, Int32, UInt32, Float32, Float64 };

struct PlyProperty {
    std::string name;
    Scalar type = Scalar::Float32;
    bool isList = false;
    Scalar countType = Scalar::UInt8;
};

struct PlyElement {
    std::string name;
    size_t count = 0;
    std::vector<PlyProperty> properties;
};

size_t ScalarSize(Scalar s) {
    switch (s) {
    case Scalar::Int8:
    case Scalar::UInt8:
        return 1;
    case Scalar::Int16:
    case Scalar::UInt16:
        return 2;
    case Scalar::Int32:
    case Scalar::UInt32:
    case Scalar::Float32:
        return 4;
    case Scalar::Float64:
        return 8;
    }
    return 0;
}

class PlyParser {
public:
    explicit PlyParser(const std::string& path) : path_(path) {}

    TriangleMesh Parse(bool flipTexCoords) {
        in_.open(path_, std::ios::binary);
        if (!in_) {
            throw SceneError({path_, 0}, "cannot open PLY file");
        }
        ParseHeader();
        // Every entry takes at least one byte, so a count beyond the file's size is corrupt (and
        // must not become an allocation that size).
        const std::streampos dataBegin = in_.tellg();
        in_.seekg(0, std::ios::end);
        const auto dataSize = static_cast<size_t>(in_.tellg() - dataBegin);
        in_.seekg(dataBegin);
        for (const PlyElement& element : elements_) {
            if (element.count > dataSize) {
                Fail("element \"" + element.name + "\" claims " + std::to_string(element.count)
                     + " entries, more than the file holds");
            }
        }
        TriangleMesh mesh;
        for (const PlyElement& element : elements_) {
            if (element.name == "vertex") {
                ReadVertices(element, mesh, flipTexCoords);
            } else if (element.name == "face") {
                ReadFaces(element, mesh);
            } else {
                for (size_t i = 0; i < element.count; ++i) {
                    for (const PlyProperty& p : element.properties) {
                        ReadProperty(p, [](double) {});
                    }
                }
            }
        }
        if (mesh.triangles.empty()) {
            throw SceneError({path_, 0}, "PLY file has no faces");
        }
        return mesh;
    }

private:
    [[noreturn]] void Fail(const std::string& message, int line = 0) const {
        throw SceneError({path_, line}, message);
    }

    Scalar ParseScalar(const std::string& name, int line) const {
        const std::pair<const char*, Scalar> names[] = {
            {"char", Scalar::Int8},      {"int8", Scalar::Int8},       {"uchar", Scalar::UInt8},
            {"uint8", Scalar::UInt8},    {"short", Scalar::Int16},     {"int16", Scalar::Int16},
            {"ushort", Scalar::UInt16},  {"uint16", Scalar::UInt16},   {"int", Scalar::Int32},
            {"int32", Scalar::Int32},    {"uint", Scalar::UInt32},     {"uint32", Scalar::UInt32},
            {"float", Scalar::Float32},  {"float32", Scalar::Float32}, {"double", Scalar::Float64},
            {"float64", Scalar::Float64}};
        for (const auto& [n, s] : names) {
            if (name == n) {
                return s;
            }
        }
        Fail("unknown PLY property type \"" + name + "\"", line);
    }

    void ParseHeader() {
        std::string line;
        int lineNumber = 0;
        const auto next = [&]() {
            if (!std::getline(in_, line)) {
                Fail("PLY header ends before end_header", lineNumber);
            }
            ++lineNumber;
            if (!line.empty() && line.back() == '\r') {
                line.pop_back();
            }
        };
        next();
        if (line != "ply") {
            Fail("not a PLY file (the first line must be \"ply\")", 1);
        }
        bool haveFormat = false;
        for (next(); line != "end_header"; next()) {
            std::istringstream words(line);
            std::string keyword;
            words >> keyword;
            if (keyword == "format") {
                std::string format, version;
                words >> format >> version;
                if (format == "ascii") {
                    format_ = Format::Ascii;
                } else if (format == "binary_little_endian") {
                    format_ = Format::LittleEndian;
                } else if (format == "binary_big_endian") {
                    format_ = Format::BigEndian;
                } else {
                    Fail("unknown PLY format \"" + format + "\"", lineNumber);
                }
                haveFormat = true;
            } else if (keyword == "element") {
                PlyElement e;
                long long count = -1;
                if (!(words >> e.name >> count) || count < 0) {
                    Fail("malformed element line", lineNumber);
                }
                e.count = static_cast<size_t>(count);
                elements_.push_back(std::move(e));
            } else if (keyword == "property") {
                if (elements_.empty()) {
                    Fail("property before any element", lineNumber);
                }
                PlyProperty p;
                std::string type;
                words >> type;
                if (type == "list") {
                    std::string countType, itemType;
                    words >> countType >> itemType;
                    p.isList = true;
                    p.countType = ParseScalar(countType, lineNumber);
                    p.type = ParseScalar(itemType, lineNumber);
                } else {
                    p.type = ParseScalar(type, lineNumber);
                }
                if (!(words >> p.name)) {
                    Fail("property without a name", lineNumber);
                }
                elements_.back().properties.push_back(std::move(p));
            } else if (keyword != "comment" && keyword != "obj_info" && !keyword.empty()) {
                Fail("unknown PLY header line \"" + line + "\"", lineNumber);
            }
        }
        if (!haveFormat) {
            Fail("PLY header has no format line", lineNumber);
        }
    }

    double ReadScalar(Scalar type) {
        if (format_ == Format::Ascii) {
            double v = 0;
            if (!(in_ >> v)) {
                Fail("PLY data ends early or holds a non-number");
            }
            return v;
        }
        unsigned char bytes[8] = {};
        const size_t size = ScalarSize(type);
        if (!in_.read(reinterpret_cast<char*>(bytes), static_cast<std::streamsize>(size))) {
            Fail("PLY data ends early");
        }
        const bool fileLittle = format_ == Format::LittleEndian;
        if (fileLittle != (std::endian::native == std::endian::little)) {
            for (size_t i = 0; i < size / 2; ++i) {
                std::swap(bytes[i], bytes[size - 1 - i]);
            }
        }
        const auto as = [&]<typename T>(T) {
            T v;
            std::memcpy(&v, bytes, sizeof v);
            return static_cast<double>(v);
        };
        switch (type) {
        case Scalar::Int8:
            return as(int8_t{});
        case Scalar::UInt8:
            return as(uint8_t{});
        case Scalar::Int16:
            return as(int16_t{});
        case Scalar::UInt16:
            return as(uint16_t{});
        case Scalar::Int32:
            return as(int32_t{});
        case Scalar::UInt32:
            return as(uint32_t{});
        case Scalar::Float32:
            return as(float{});
        case Scalar::Float64:
            return as(double{});
        }
        return 0;
    }

    template <typename Sink>
    void ReadProperty(const PlyProperty& p, Sink&& sink) {
        if (!p.isList) {
            sink(ReadScalar(p.type));
            return;
        }
        const double count = ReadScalar(p.countType);
        if (count < 0 || count > 1e6) {
            Fail("PLY list of invalid length " + std::to_string(count));
        }
        for (int i = 0; i < static_cast<int>(count); ++i) {
            sink(ReadScalar(p.type));
        }
    }

    void ReadVertices(const PlyElement& e, TriangleMesh& mesh, bool flipTexCoords) {
        bool hasNormal = false, hasUv = false;
        for (const PlyProperty& p : e.properties) {
            hasNormal |= p.name == "nx";
            hasUv |= p.name == "u" || p.name == "s" || p.name == "texture_u";
        }
        mesh.positions.resize(e.count);
        mesh.normals.resize(hasNormal ? e.count : 0);
        mesh.uvs.resize(hasUv ? e.count : 0);
        for (size_t i = 0; i < e.count; ++i) {
            for (const PlyProperty& p : e.properties) {
                ReadProperty(p, [&](double value) {
                    const auto v = static_cast<float>(value);
                    const std::string& n = p.name;
                    if (n == "x" || n == "y" || n == "z") {
                        mesh.positions[i][n[0] - 'x'] = v;
                    } else if (n == "nx" || n == "ny" || n == "nz") {
                        mesh.normals[i][n[1] - 'x'] = v;
                    } else if (n == "u" || n == "s" || n == "texture_u") {
                        mesh.uvs[i].x = v;
                    } else if (n == "v" || n == "t" || n == "texture_v") {
                        mesh.uvs[i].y = flipTexCoords ? 1 - v : v;
                    }
                });
            }
        }
    }

    void ReadFaces(const PlyElement& e, TriangleMesh& mesh) {
        std::vector<uint32_t> polygon;
        for (size_t i = 0; i < e.count; ++i) {
            for (const PlyProperty& p : e.properties) {
                const bool indices = p.name == "vertex_indices" || p.name == "vertex_index";
                polygon.clear();
                ReadProperty(p, [&](double value) {
                    if (!indices) {
                        return;
                    }
                    if (value < 0 || value >= static_cast<double>(mesh.positions.size())) {
                        Fail("face " + std::to_string(i) + " refers to vertex "
                             + std::to_string(static_cast<long long>(value)) + " of "
                             + std::to_string(mesh.positions.size()));
                    }
                    polygon.push_back(static_cast<uint32_t>(value));
                });
                if (!indices) {
                    continue;
                }
                if (polygon.size() < 3) {
                    Fail("face " + std::to_string(i) + " has fewer than 3 vertices");
                }
                for (size_t k = 2; k < polygon.size(); ++k) {
                    mesh.triangles.push_back({polygon[0], polygon[k - 1], polygon[k]});
                }
            }
        }
    }

    enum class Format { Ascii, LittleEndian, BigEndian };

    std::string path_;
    std::ifstream in_;
    Format format_ = Format::Ascii;
    std::vector<PlyElement> elements_;
};

} // namespace

TriangleMesh ReadPly(const std::string& path, bool flipTexCoords) {
    return PlyParser(path).Parse(flipTexCoords);
}

} // namespace aether::rt
