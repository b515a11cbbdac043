#include "cli/command_lines.hpp"

#include <cctype>

namespace stabgeom::cli::command_lines {
namespace {

std::string list(std::span<const Q> c, const char* separator) {
  std::string out;
  for (const Q& q : c) out += (out.empty() ? "" : separator) + to_string(q);
  return out;
}

}  // namespace

std::string hurwitz(std::span<const Q> ascending) { return "stabgeom hurwitz -- " + list(ascending, " "); }

std::string hurwitz(std::span<const Q> ascending, std::string_view gamma_spec) {
  if (gamma_spec == "hurwitz") return hurwitz(ascending);
  return "stabgeom hurwitz --gamma " + std::string(gamma_spec) + " -- " + list(ascending, " ");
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
  auto part = [](std::span<const Q> p) { return p.empty() ? std::string("0") : list(p, ","); };
  return "stabgeom " + std::string(command) + " --section \"" + part(p0) + ";" + part(p1) + ";" + part(p2) + "\"";
}

std::string parametric_curve(std::span<const Q> x, std::span<const Q> y, std::string_view range) {
  return "stabgeom curve --parametric \"" + list(x, ",") + ";" + list(y, ",") + "\" --range " + std::string(range);
}

std::string check(std::string_view target, std::string_view params) {
  std::string p(params);
  if (p.find_first_of("[]*?") != std::string::npos) p = "'" + p + "'";
  return "stabgeom check " + std::string(target) + (p.empty() ? "" : " --params " + p);
}

std::string verify(std::string_view id, std::string_view file, std::uint64_t seed, long budget, std::string_view method) {
  return "stabgeom verify " + (file.empty() ? std::string(id) : "--claims " + std::string(file)) + " --seed " +
         std::to_string(seed) + " --budget " + std::to_string(budget) +
         (method == "search" ? "" : " --method " + std::string(method));
}

std::string solver_input_stem(std::string_view id, std::string_view label) {
  std::string piece;
  for (std::size_t i = 0; i < label.size(); ++i) {
    const char ch = label[i];
    if (label.compare(i, 2, "=>") == 0) piece += "forward", ++i;
    else if (label.compare(i, 2, "<=") == 0) piece += "backward", ++i;
    else if (std::isalnum(static_cast<unsigned char>(ch)) || ch == '-') piece += ch;
    else if (ch == ',') piece += '.';
  }
  return std::string(id) + (piece.empty() ? "" : "." + piece);
}

}  // namespace stabgeom::cli::command_lines
