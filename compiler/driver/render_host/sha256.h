// SHA-256 (FIPS 180-4): the content hash that keys the cache of compiled integrators. A
// cryptographic hash, so that two different inputs never share a cached object in practice.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <string_view>

namespace aether::driver {

class Sha256 {
public:
    Sha256();
    void Update(std::string_view bytes);
    // The digest as 64 lowercase hexadecimal digits; the hash takes no more input afterwards.
    std::string HexDigest();

private:
    void Compress(const uint8_t* block);

    std::array<uint32_t, 8> state_;
    std::array<uint8_t, 64> buffer_{};
    size_t buffered_ = 0;
    uint64_t length_ = 0; // bytes hashed so far
};

} // namespace aether::driver
