// The SVG plots: a Γ-region shaded in its own colour beside the Hurwitz region, and a
// legend that lists every element drawn, wrapped, never cut.
#include <catch2/catch.hpp>

#include <regex>
#include <sstream>

#include "geom/region_summary.hpp"
#include "reports/svg.hpp"

namespace geom = stabgeom::geom;
namespace reports = stabgeom::reports;
using stabgeom::Q;

namespace {

geom::Section quadratic(const geom::Gamma& gamma) {
  const std::vector<Q> c{Q(0), Q(0), Q(1)};
  geom::Section s = geom::Section::coefficient_plane(c, 0, 1);
  s.gamma = gamma;
  return s;
}

// The text of every <text> element inside the legend group, in order.
std::vector<std::string> legend_lines(const std::string& svg) {
  const auto start = svg.find("<g class=\"legend\">");
  REQUIRE(start != std::string::npos);
  const std::string legend = svg.substr(start, svg.find("</g>", start) - start);
  std::vector<std::string> out;
  const std::regex text("<text[^>]*>([^<]*)</text>");
  for (auto it = std::sregex_iterator(legend.begin(), legend.end(), text); it != std::sregex_iterator(); ++it)
    out.push_back((*it)[1]);
  return out;
}

}  // namespace

TEST_CASE("a Γ-region is shaded in its own colour with the Hurwitz region beside it", "[reports][svg]") {
  const geom::Section s = quadratic(geom::Gamma::sector(Q(1)));
  geom::SummaryOptions o;
  o.grid = 16, o.segments = 50;
  const geom::RegionSummary summary = geom::summarise_region(s, o);
  const auto outline = reports::hurwitz_outline(s);
  REQUIRE(outline);
  CHECK(outline->section.gamma.is_hurwitz());
  CHECK(outline->section.p0 == s.p0);
  CHECK_FALSE(reports::hurwitz_outline(quadratic(geom::Gamma::hurwitz())));
  const std::string svg = reports::region_svg(s, summary, {}, "p", {}, &*outline);
  CHECK(svg.find("class=\"region gamma-region\"") != std::string::npos);
  CHECK(svg.find("class=\"hurwitz-region\"") != std::string::npos);
  CHECK(svg.find("class=\"hurwitz-dcurve\"") != std::string::npos);
  CHECK(svg == reports::region_svg(s, summary, {}, "p", {}, &*outline));  // deterministic
  const auto lines = legend_lines(svg);
  std::string all;
  for (const auto& l : lines) all += l + " ";
  CHECK(all.find("Re s &lt; 0 and |Im s| &lt; 1 |Re s| (sector:1)") != std::string::npos);
  CHECK(all.find("Hurwitz stable set") != std::string::npos);
  // The Hurwitz plot of the same plane has neither the outline nor the Γ colour.
  const geom::Section h = quadratic(geom::Gamma::hurwitz());
  const std::string plain = reports::region_svg(h, geom::summarise_region(h, o));
  CHECK(plain.find("gamma-region") == std::string::npos);
  CHECK(plain.find("hurwitz-region") == std::string::npos);
}

TEST_CASE("the legend wraps long entries and never cuts them", "[reports][svg]") {
  const geom::Section s = quadratic(geom::Gamma::hurwitz());
  geom::SummaryOptions o;
  o.grid = 16, o.segments = 50;
  const geom::RegionSummary summary = geom::summarise_region(s, o);
  std::string what;
  for (int k = 0; k < 40; ++k) what += "word" + std::to_string(k) + " ";
  what += "end";
  const std::string few = reports::region_svg(s, summary);
  const std::string more = reports::region_svg(s, summary, {{reports::SvgMark::Kind::point, what, 1, 1}, {reports::SvgMark::Kind::point, "a second mark", 2, 2}});
  const auto lines = legend_lines(more);
  std::string all;
  for (const auto& l : lines) {
    CHECK(l.size() <= 86);
    all += l + " ";
  }
  CHECK(all.find("1: " + what + " ") != std::string::npos);  // every word, in order, numbered
  CHECK(all.find("2: a second mark") != std::string::npos);
  CHECK(more.find("class=\"mark-label\"") != std::string::npos);
  // A mark outside the window is listed with where it is.
  const auto far = legend_lines(reports::region_svg(s, summary, {{reports::SvgMark::Kind::point, "far away", 1e6, -2}}));
  std::string far_text;
  for (const auto& l : far) far_text += l + " ";
  CHECK(far_text.find("far away (outside the plotted window, at (1e+06, -2))") != std::string::npos);
  // The picture grows to hold the legend.
  const std::regex height("height=\"([0-9]+)\"");
  std::smatch a, b;
  REQUIRE(std::regex_search(few, a, height));
  REQUIRE(std::regex_search(more, b, height));
  CHECK(std::stoi(b[1]) >= std::stoi(a[1]) + 15 * 4);
}
