#include "proofs/digest.hpp"

#include <openssl/evp.h>

#include <cstdio>

#include "geom/error.hpp"

namespace stabgeom::proofs {

std::string sha256_digest(std::string_view content) {
  unsigned char d[EVP_MAX_MD_SIZE];
  unsigned int size = 0;
  STABGEOM_CHECK(EVP_Digest(content.data(), content.size(), d, &size, EVP_sha256(), nullptr) == 1, "SHA-256 of a text");
  std::string hex = "sha256:";
  char b[3];
  for (unsigned int k = 0; k < size; ++k) std::snprintf(b, sizeof b, "%02x", d[k]), hex += b;
  return hex;
}

}  // namespace stabgeom::proofs
