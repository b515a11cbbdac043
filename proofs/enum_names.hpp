// One name table per closed enum, both directions from one list of pairs (after
// nlohmann/json's NLOHMANN_JSON_SERIALIZE_ENUM, without its fallback: an unknown name is
// nullopt, never the first enumerator, so that a stored file naming nothing is refused).
#pragma once

#include <array>
#include <optional>
#include <string_view>
#include <utility>

namespace stabgeom::proofs {

template <typename E, std::size_t N>
using NameTable = std::array<std::pair<E, std::string_view>, N>;

template <typename E, std::size_t N>
constexpr std::string_view name_in(const NameTable<E, N>& table, E value) {
  for (const auto& [e, name] : table)
    if (e == value) return name;
  return "?";
}

template <typename E, std::size_t N>
constexpr std::optional<E> value_in(const NameTable<E, N>& table, std::string_view name) {
  for (const auto& [e, n] : table)
    if (n == name) return e;
  return std::nullopt;
}

}  // namespace stabgeom::proofs
