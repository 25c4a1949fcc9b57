#include "shapes/serialized_reader.h"

#include "scene/scene_error.h"

#include <zlib.h>

#include <bit>
#include <cstring>
#include <fstream>
#include <iterator>

namespace aether::rt {

namespace {

constexpr uint16_t kMagic = 0x041C;
constexpr uint32_t kHasNormals = 0x0001, kHasUvs = 0x0002, kHasColors = 0x0008,
                   kFaceNormals = 0x0010, kDoublePrecision = 0x2000;

// Little-endian reads from a byte buffer, failing instead of reading past its end.
class ByteReader {
public:
    ByteReader(const std::vector<unsigned char>& bytes, const std::string& path)
        : bytes_(bytes), path_(path) {}

    template <typename T>
    T Read() {
        static_assert(std::endian::native == std::endian::little);
        if (pos_ + sizeof(T) > bytes_.size()) {
            throw SceneError({path_, 0}, "serialized mesh data ends early");
        }
        T v;
        std::memcpy(&v, bytes_.data() + pos_, sizeof v);
        pos_ += sizeof v;
        return v;
    }

    float ReadReal(bool isDouble) {
        return isDouble ? static_cast<float>(Read<double>()) : Read<float>();
    }

    std::string ReadCString() {
        std::string s;
        for (char c = static_cast<char>(Read<uint8_t>()); c != 0;
             c = static_cast<char>(Read<uint8_t>())) {
            s += c;
        }
        return s;
    }

    size_t Remaining() const { return bytes_.size() - pos_; }

private:
    const std::vector<unsigned char>& bytes_;
    const std::string& path_;
    size_t pos_ = 0;
};

std::vector<unsigned char> Inflate(const unsigned char* data, size_t size,
                                   const std::string& path) {
    z_stream stream{};
    if (inflateInit(&stream) != Z_OK) {
        throw SceneError({path, 0}, "cannot initialize zlib");
    }
    stream.next_in = const_cast<unsigned char*>(data);
    stream.avail_in = static_cast<uInt>(size);
    std::vector<unsigned char> out;
    unsigned char chunk[1 << 16];
    int status = Z_OK;
    while (status != Z_STREAM_END) {
        stream.next_out = chunk;
        stream.avail_out = sizeof chunk;
        status = inflate(&stream, Z_NO_FLUSH);
        if (status != Z_OK && status != Z_STREAM_END) {
            inflateEnd(&stream);
            throw SceneError({path, 0}, "corrupt compressed mesh data (zlib: "
                                            + std::string(stream.msg ? stream.msg : "error") + ")");
        }
        out.insert(out.end(), chunk, chunk + (sizeof chunk - stream.avail_out));
        if (status == Z_OK && stream.avail_in == 0 && stream.avail_out != 0) {
            inflateEnd(&stream);
            throw SceneError({path, 0}, "compressed mesh data ends early");
        }
    }
    inflateEnd(&stream);
    return out;
}

} // namespace

TriangleMesh ReadSerialized(const std::string& path, int shapeIndex) {
    std::ifstream in(path, std::ios::binary);
    if (!in) {
        throw SceneError({path, 0}, "cannot open serialized mesh file");
    }
    const std::vector<unsigned char> file((std::istreambuf_iterator<char>(in)),
                                          std::istreambuf_iterator<char>());
    ByteReader header(file, path);
    if (file.size() < 8 || header.Read<uint16_t>() != kMagic) {
        throw SceneError({path, 0}, "not a Mitsuba serialized mesh (bad magic number)");
    }
    const uint16_t version = header.Read<uint16_t>();
    if (version != 3 && version != 4) {
        throw SceneError({path, 0}, "unsupported serialized format version "
                                        + std::to_string(version) + " (expected 3 or 4)");
    }
    // The trailer: one offset per mesh (64-bit from version 4 on), then the mesh count.
    uint32_t count = 0;
    std::memcpy(&count, file.data() + file.size() - 4, 4);
    const size_t entry = version == 4 ? 8 : 4;
    if (count == 0 || static_cast<uint64_t>(count) * entry + 4 > file.size()) {
        throw SceneError({path, 0}, "corrupt serialized mesh file (bad offset table)");
    }
    if (shapeIndex >= static_cast<int>(count)) {
        throw SceneError({path, 0}, "shape_index " + std::to_string(shapeIndex)
                                        + " is out of range: the file holds "
                                        + std::to_string(count) + " meshes");
    }
    const size_t table = file.size() - 4 - count * entry;
    const auto offsetOf = [&](size_t i) {
        uint64_t offset = 0;
        std::memcpy(&offset, file.data() + table + i * entry, entry);
        return offset;
    };
    const uint64_t begin = offsetOf(static_cast<size_t>(shapeIndex));
    const uint64_t end = static_cast<uint32_t>(shapeIndex) + 1 < count
                             ? offsetOf(static_cast<size_t>(shapeIndex) + 1)
                             : table;
    if (begin + 4 > end || end > table) {
        throw SceneError({path, 0}, "corrupt serialized mesh file (bad offset table)");
    }
    uint16_t magic = 0, meshVersion = 0;
    std::memcpy(&magic, file.data() + begin, 2);
    std::memcpy(&meshVersion, file.data() + begin + 2, 2);
    if (magic != kMagic || (meshVersion != 3 && meshVersion != 4)) {
        throw SceneError({path, 0}, "corrupt serialized mesh file (mesh "
                                        + std::to_string(shapeIndex) + " has a bad header)");
    }
    const std::vector<unsigned char> data =
        Inflate(file.data() + begin + 4, static_cast<size_t>(end - begin - 4), path);
    ByteReader r(data, path);
    const uint32_t flags = r.Read<uint32_t>();
    if (meshVersion == 4) {
        r.ReadCString(); // the mesh's name, unused
    }
    const uint64_t vertexCount = r.Read<uint64_t>(), triangleCount = r.Read<uint64_t>();
    const bool isDouble = (flags & kDoublePrecision) != 0;
    const size_t real = isDouble ? 8 : 4;
    const uint64_t perVertex = 3 + ((flags & kHasNormals) ? 3 : 0) + ((flags & kHasUvs) ? 2 : 0)
                               + ((flags & kHasColors) ? 3 : 0);
    const size_t indexSize = vertexCount > 0xffffffffULL ? 8 : 4;
    if (vertexCount == 0 || triangleCount == 0 || vertexCount > (1ULL << 32)
        || vertexCount * perVertex * real + triangleCount * 3 * indexSize > r.Remaining()) {
        throw SceneError({path, 0}, "corrupt serialized mesh (sizes do not match its data)");
    }
    TriangleMesh mesh;
    mesh.positions.resize(vertexCount);
    for (Vec3f& p : mesh.positions) {
        p.x = r.ReadReal(isDouble);
        p.y = r.ReadReal(isDouble);
        p.z = r.ReadReal(isDouble);
    }
    if (flags & kHasNormals) {
        mesh.normals.resize(vertexCount);
        for (Vec3f& n : mesh.normals) {
            n.x = r.ReadReal(isDouble);
            n.y = r.ReadReal(isDouble);
            n.z = r.ReadReal(isDouble);
        }
    }
    if (flags & kHasUvs) {
        mesh.uvs.resize(vertexCount);
        for (Vec2f& uv : mesh.uvs) {
            uv.x = r.ReadReal(isDouble);
            uv.y = r.ReadReal(isDouble);
        }
    }
    if (flags & kHasColors) {
        for (uint64_t i = 0; i < 3 * vertexCount; ++i) {
            r.ReadReal(isDouble);
        }
    }
    mesh.triangles.resize(triangleCount);
    for (Triangle& t : mesh.triangles) {
        uint32_t* v[3] = {&t.v0, &t.v1, &t.v2};
        for (uint32_t* index : v) {
            const uint64_t i = indexSize == 8 ? r.Read<uint64_t>() : r.Read<uint32_t>();
            if (i >= vertexCount) {
                throw SceneError({path, 0}, "corrupt serialized mesh (a triangle refers to vertex "
                                                + std::to_string(i) + " of "
                                                + std::to_string(vertexCount) + ")");
            }
            *index = static_cast<uint32_t>(i);
        }
    }
    // The file asks for flat shading even where it stores vertex normals.
    if (flags & kFaceNormals) {
        mesh.normals.clear();
    }
    return mesh;
}

} // namespace aether::rt
