// Three-valued truth, the one type for "decided true, decided false, or not decided" in
// every layer (after CGAL's Uncertain<bool> and QEPCAD B's TRUE/FALSE/UNDET): a certified
// filter that may not decide, an exact convexity test with undecided corners, a claim's
// hypothesis at a point. Kleene's connectives: a decided false settles "and", a decided
// true settles "or".
#pragma once

#include <optional>

namespace stabgeom {

enum class Truth { yes, no, unknown };

constexpr Truth truth(bool b) { return b ? Truth::yes : Truth::no; }
// Decided true; not decided false.
constexpr bool certainly(Truth t) { return t == Truth::yes; }
constexpr bool possibly(Truth t) { return t != Truth::no; }
constexpr bool is_decided(Truth t) { return t != Truth::unknown; }
// The decided value, or nullopt.
constexpr std::optional<bool> decided(Truth t) {
  return t == Truth::unknown ? std::nullopt : std::optional<bool>(t == Truth::yes);
}

constexpr Truth operator!(Truth t) { return t == Truth::yes ? Truth::no : t == Truth::no ? Truth::yes : Truth::unknown; }
constexpr Truth operator&(Truth a, Truth b) {
  if (a == Truth::no || b == Truth::no) return Truth::no;
  return a == Truth::yes && b == Truth::yes ? Truth::yes : Truth::unknown;
}
constexpr Truth operator|(Truth a, Truth b) { return !((!a) & (!b)); }

}  // namespace stabgeom
