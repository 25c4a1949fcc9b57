#include "driver/render_host/sha256.h"

#include <catch2/catch.hpp>

#include <string>

using aether::driver::Sha256;

namespace {

std::string Digest(const std::string& message, size_t pieces = 1) {
    Sha256 hash;
    const size_t step = message.size() / pieces + 1;
    for (size_t i = 0; i < message.size(); i += step) {
        hash.Update(std::string_view(message).substr(i, step));
    }
    return hash.HexDigest();
}

} // namespace

TEST_CASE("SHA-256 digests match FIPS 180-4's and Python's hashlib", "[render_host]") {
    CHECK(Digest("") == "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
    CHECK(Digest("abc") == "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
    // 56 bytes: the padding needs a second block.
    CHECK(Digest("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq")
          == "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
    CHECK(Digest(std::string(55, 'a'))
          == "9f4390f8d30c2dd92ec9f095b65e2b9ae9b0a925a5258e241c9f1e910f734318");
    CHECK(Digest(std::string(64, 'a'))
          == "ffe054fe7ae0cb6dc65c3af9b61d5209f439851db43d0ba5997337df154668eb");
    // The same digest whatever pieces the input arrives in.
    CHECK(Digest(std::string(1000, 'a'), 7)
          == "41edece42d63e8d9bf515a9ba6932e1c20cbc9f5a5d134645adb5db1b9737ea3");
}
