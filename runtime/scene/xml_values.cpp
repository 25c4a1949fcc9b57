#include "scene/xml_values.h"

#include <cctype>
#include <charconv>

namespace aether::rt {

namespace {

bool IsSpace(char c) {
    return std::isspace(static_cast<unsigned char>(c)) != 0;
}

// The whole of `text` (surrounding spaces aside) as a T, or false.
template <typename T>
bool ParseWhole(std::string_view text, T& value) {
    const std::string s = Trim(text);
    const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), value);
    return !s.empty() && ec == std::errc() && end == s.data() + s.size();
}

} // namespace

std::string Trim(std::string_view s) {
    while (!s.empty() && IsSpace(s.front())) {
        s.remove_prefix(1);
    }
    while (!s.empty() && IsSpace(s.back())) {
        s.remove_suffix(1);
    }
    return std::string(s);
}

std::vector<std::string> SplitList(std::string_view s) {
    std::vector<std::string> tokens;
    std::string current;
    for (char c : s) {
        if (c == ',' || IsSpace(c)) {
            if (!current.empty()) {
                tokens.push_back(std::move(current));
                current.clear();
            }
        } else {
            current += c;
        }
    }
    if (!current.empty()) {
        tokens.push_back(std::move(current));
    }
    return tokens;
}

std::string CamelToSnake(std::string_view name) {
    std::string s;
    for (size_t i = 0; i < name.size(); ++i) {
        const auto c = static_cast<unsigned char>(name[i]);
        if (std::isupper(c) && i > 0 && std::islower(static_cast<unsigned char>(name[i - 1]))) {
            s += '_';
        }
        s += static_cast<char>(std::tolower(c));
    }
    return s;
}

double ParseNumber(std::string_view text, const SourceLocation& where, const char* what) {
    double v = 0;
    if (!ParseWhole(text, v)) {
        throw SceneError(where,
                         "cannot read \"" + std::string(text) + "\" as a number (" + what + ")");
    }
    return v;
}

std::vector<double> ParseNumbers(std::string_view text, const SourceLocation& where,
                                 const char* what) {
    std::vector<double> values;
    for (const std::string& token : SplitList(text)) {
        values.push_back(ParseNumber(token, where, what));
    }
    return values;
}

int64_t ParseInteger(std::string_view text, const SourceLocation& where) {
    int64_t v = 0;
    if (!ParseWhole(text, v)) {
        throw SceneError(where, "cannot read \"" + std::string(text) + "\" as an integer");
    }
    return v;
}

bool ParseBoolean(std::string_view text, const SourceLocation& where) {
    std::string lower = Trim(text);
    for (char& c : lower) {
        c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    }
    if (lower == "true") {
        return true;
    }
    if (lower == "false") {
        return false;
    }
    throw SceneError(where,
                     "cannot read \"" + std::string(text) + "\" as a boolean (true or false)");
}

int ParseVersionMajor(std::string_view text, const SourceLocation& where) {
    const std::vector<std::string> parts = [&] {
        std::vector<std::string> p(1);
        for (char c : text) {
            if (c == '.') {
                p.emplace_back();
            } else {
                p.back() += c;
            }
        }
        return p;
    }();
    int major = -1;
    bool ok = parts.size() == 3;
    for (size_t i = 0; ok && i < 3; ++i) {
        int v = 0;
        ok = !parts[i].empty() && ParseWhole(parts[i], v) && v >= 0;
        major = i == 0 ? v : major;
    }
    if (!ok) {
        throw SceneError(where, "version \"" + std::string(text)
                                    + "\" is not of the form major.minor.patch");
    }
    return major;
}

} // namespace aether::rt
