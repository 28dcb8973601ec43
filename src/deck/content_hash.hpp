#pragma once
// SHA-256 (FIPS 180-4) of deck bytes, so listings, results and figures can name
// exactly the input they came from.
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace imra::deck {

class Sha256 {
 public:
  Sha256();
  void update(std::string_view bytes);
  std::string hex_digest();  // finalises

 private:
  void block(const unsigned char* p);
  uint32_t h_[8];
  std::vector<unsigned char> buf_;
  uint64_t length_ = 0;
};

inline std::string sha256_hex(std::string_view s) {
  Sha256 h;
  h.update(s);
  return h.hex_digest();
}

}  // namespace imra::deck
