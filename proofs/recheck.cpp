#include "proofs/recheck.hpp"

#include <cstdio>

namespace stabgeom::proofs::recheck {
namespace {

std::string list(std::span<const Q> c, const char* separator) {
  std::string out;
  for (const Q& q : c) out += (out.empty() ? "" : separator) + to_string(q);
  return out;
}

bool plain(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
         std::string_view("_-./,=:+@%").find(c) != std::string_view::npos;
}

// Seconds as a user would type them: "20", "0.5".
std::string seconds_text(double s) {
  char b[32];
  std::snprintf(b, sizeof b, "%.15g", s);
  return b;
}

}  // namespace

std::string shell_word(std::string_view word) {
  bool needs = word.empty() || word.front() == '=';  // zsh expands a leading =
  for (const char c : word) needs = needs || !plain(c);
  if (!needs) return std::string(word);
  std::string out = "'";
  for (const char c : word) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

std::string hurwitz(std::span<const Q> ascending) { return "stabgeom hurwitz -- " + list(ascending, " "); }

std::string hurwitz(std::span<const Q> ascending, std::string_view gamma_spec) {
  if (gamma_spec == "hurwitz") return hurwitz(ascending);
  return "stabgeom hurwitz --gamma " + shell_word(gamma_spec) + " -- " + list(ascending, " ");
}

std::string plane(std::string_view command, std::span<const Q> a, int i, int j) {
  std::string coeffs;
  for (std::size_t k = 0; k < a.size(); ++k) {
    if (!coeffs.empty()) coeffs += ',';
    coeffs += static_cast<int>(k) == i || static_cast<int>(k) == j ? std::string("_") : to_string(a[k]);
  }
  return "stabgeom " + std::string(command) + " --plane a" + std::to_string(i) + ",a" + std::to_string(j) +
         " --coeffs " + coeffs;
}

std::string section(std::string_view command, std::span<const Q> p0, std::span<const Q> p1, std::span<const Q> p2) {
  // Numbers, commas and semicolons only: the double quotes keep the semicolons from the shell.
  auto part = [](std::span<const Q> p) { return p.empty() ? std::string("0") : list(p, ","); };
  return "stabgeom " + std::string(command) + " --section \"" + part(p0) + ";" + part(p1) + ";" + part(p2) + "\"";
}

std::string parametric_curve(std::span<const Q> x, std::span<const Q> y, std::string_view range) {
  return "stabgeom curve --parametric \"" + list(x, ",") + ";" + list(y, ",") + "\" --range " + shell_word(range);
}

std::string check(std::string_view target, std::string_view params) {
  return "stabgeom check " + shell_word(target) + (params.empty() ? "" : " --params " + shell_word(params));
}

std::string rerun(std::string_view id, std::string_view file, const Rerun& how) {
  const std::string target = shell_word(file.empty() ? id : file);
  const std::string sampling = " --seed " + std::to_string(how.seed) + " --budget " + std::to_string(how.budget);
  const std::string effort = how.effort > 0 ? " --prove-effort " + std::to_string(how.effort) : "";
  switch (how.method) {
    case Method::prove:
      return "stabgeom prove " + target + " --timeout " + seconds_text(how.timeout) + sampling +
             (how.backend == "all" ? "" : " --backend " + shell_word(how.backend)) + effort;
    case Method::random:
    case Method::search:
      return "stabgeom verify " + (file.empty() ? target : "--claims " + target) + sampling +
             (how.method == Method::search ? "" : " --method " + std::string(to_string(how.method))) +
             (how.prove ? " --prove --timeout " + seconds_text(how.timeout) : how.no_prove ? " --no-prove" : "") +
             (how.no_prove ? "" : effort);
  }
  return {};
}

}  // namespace stabgeom::proofs::recheck
