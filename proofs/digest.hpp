// Content digests: "sha256:" and the hex of SHA-256 (OpenSSL's libcrypto). What names a
// solver input in the proof store, so that a stored answer is used only for the very
// question it answered.
#pragma once

#include <string>
#include <string_view>

namespace stabgeom::proofs {

std::string sha256_digest(std::string_view content);

}  // namespace stabgeom::proofs
