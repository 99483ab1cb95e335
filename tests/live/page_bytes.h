// Test helper: the live page's base64 data decoded back to bytes (RFC 4648; padding and anything
// outside the alphabet skipped), for the tests that read the page's captures and reference images.
#pragma once

#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

namespace glassbench::test {

inline std::vector<std::uint8_t> base64_decode(const std::string& text) {
    std::vector<std::uint8_t> out;
    std::uint32_t bits = 0;
    int count = 0;
    for (char c : text) {
        const char* table = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
        const char* at = c ? std::strchr(table, c) : nullptr;
        if (!at) continue;
        bits = (bits << 6) | static_cast<std::uint32_t>(at - table);
        if ((count += 6) >= 8) out.push_back(static_cast<std::uint8_t>(bits >> (count -= 8)));
    }
    return out;
}

}  // namespace glassbench::test
