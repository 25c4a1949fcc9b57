#include "shapes/obj_reader.h"

#include "scene/scene_error.h"

#include <charconv>
#include <fstream>
#include <map>
#include <string_view>
#include <tuple>

namespace aether::rt {

namespace {

class ObjParser {
public:
    ObjParser(const std::string& path, bool flipTexCoords)
        : path_(path), flipTexCoords_(flipTexCoords) {}

    TriangleMesh Parse() {
        std::ifstream in(path_, std::ios::binary);
        if (!in) {
            throw SceneError({path_, 0}, "cannot open OBJ file");
        }
        std::string line;
        while (std::getline(in, line)) {
            ++line_;
            ParseLine(line);
        }
        if (mesh_.triangles.empty()) {
            throw SceneError({path_, 0}, "OBJ file has no faces");
        }
        // A mesh is either fully shaded by normals or not at all (likewise for uvs).
        if (missingNormal_) {
            mesh_.normals.clear();
        }
        if (missingUv_) {
            mesh_.uvs.clear();
        }
        return std::move(mesh_);
    }

private:
    [[noreturn]] void Fail(const std::string& message) const {
        throw SceneError({path_, line_}, message);
    }

    static std::string_view NextToken(std::string_view& s) {
        size_t begin = s.find_first_not_of(" \t\r");
        if (begin == std::string_view::npos) {
            s = {};
            return {};
        }
        size_t end = s.find_first_of(" \t\r", begin);
        end = end == std::string_view::npos ? s.size() : end;
        const std::string_view token = s.substr(begin, end - begin);
        s.remove_prefix(end);
        return token;
    }

    float Number(std::string_view& s) {
        const std::string_view token = NextToken(s);
        float v = 0;
        const auto [end, ec] = std::from_chars(token.data(), token.data() + token.size(), v);
        if (token.empty() || ec != std::errc() || end != token.data() + token.size()) {
            Fail("expected a number, found \"" + std::string(token) + "\"");
        }
        return v;
    }

    // A 1-based (or negative, relative) OBJ index into a list of `count` entries.
    uint32_t Index(std::string_view token, size_t count, const char* what) {
        long long i = 0;
        const auto [end, ec] = std::from_chars(token.data(), token.data() + token.size(), i);
        if (token.empty() || ec != std::errc() || end != token.data() + token.size()) {
            Fail("malformed face vertex index \"" + std::string(token) + "\"");
        }
        const long long resolved = i < 0 ? static_cast<long long>(count) + i : i - 1;
        if (i == 0 || resolved < 0 || resolved >= static_cast<long long>(count)) {
            Fail(std::string("face refers to ") + what + " " + std::to_string(i) + " but only "
                 + std::to_string(count) + " are defined before it");
        }
        return static_cast<uint32_t>(resolved);
    }

    uint32_t FaceVertex(std::string_view token) {
        const size_t slash1 = token.find('/');
        const std::string_view vText = token.substr(0, slash1);
        std::string_view vtText, vnText;
        if (slash1 != std::string_view::npos) {
            const std::string_view rest = token.substr(slash1 + 1);
            const size_t slash2 = rest.find('/');
            vtText = rest.substr(0, slash2);
            if (slash2 != std::string_view::npos) {
                vnText = rest.substr(slash2 + 1);
            }
        }
        const uint32_t v = Index(vText, positions_.size(), "vertex");
        const int vt = vtText.empty() ? -1 : static_cast<int>(Index(vtText, uvs_.size(), "uv"));
        const int vn =
            vnText.empty() ? -1 : static_cast<int>(Index(vnText, normals_.size(), "normal"));
        const auto key = std::make_tuple(v, vt, vn);
        if (const auto it = vertexIds_.find(key); it != vertexIds_.end()) {
            return it->second;
        }
        const auto id = static_cast<uint32_t>(mesh_.positions.size());
        mesh_.positions.push_back(positions_[v]);
        mesh_.normals.push_back(vn >= 0 ? normals_[static_cast<size_t>(vn)] : Vec3f{});
        mesh_.uvs.push_back(vt >= 0 ? uvs_[static_cast<size_t>(vt)] : Vec2f{});
        missingNormal_ |= vn < 0;
        missingUv_ |= vt < 0;
        vertexIds_.emplace(key, id);
        return id;
    }

    void ParseLine(std::string_view s) {
        const std::string_view keyword = NextToken(s);
        if (keyword.empty() || keyword[0] == '#') {
            return;
        }
        if (keyword == "v") {
            const float x = Number(s), y = Number(s), z = Number(s);
            positions_.push_back({x, y, z});
        } else if (keyword == "vn") {
            const float x = Number(s), y = Number(s), z = Number(s);
            normals_.push_back({x, y, z});
        } else if (keyword == "vt") {
            // The v and w components are optional in OBJ; w has no use here.
            const float u = Number(s);
            const float v = s.find_first_not_of(" \t\r") == std::string_view::npos ? 0 : Number(s);
            uvs_.push_back({u, flipTexCoords_ ? 1 - v : v});
        } else if (keyword == "f") {
            uint32_t first = 0, previous = 0;
            int count = 0;
            for (std::string_view token = NextToken(s); !token.empty(); token = NextToken(s)) {
                const uint32_t id = FaceVertex(token);
                if (count >= 2) {
                    mesh_.triangles.push_back({first, previous, id});
                }
                first = count == 0 ? id : first;
                previous = id;
                ++count;
            }
            if (count < 3) {
                Fail("a face needs at least 3 vertices, found " + std::to_string(count));
            }
        } else if (keyword != "o" && keyword != "g" && keyword != "s" && keyword != "usemtl"
                   && keyword != "mtllib" && keyword != "l" && keyword != "p") {
            Fail("unknown OBJ record \"" + std::string(keyword) + "\"");
        }
    }

    std::string path_;
    bool flipTexCoords_;
    int line_ = 0;
    std::vector<Vec3f> positions_, normals_;
    std::vector<Vec2f> uvs_;
    std::map<std::tuple<uint32_t, int, int>, uint32_t> vertexIds_;
    bool missingNormal_ = false, missingUv_ = false;
    TriangleMesh mesh_;
};

} // namespace

TriangleMesh ReadObj(const std::string& path, bool flipTexCoords) {
    return ObjParser(path, flipTexCoords).Parse();
}

} // namespace aether::rt
