// stabgeom region --plane ai,aj --coeffs c0,...,cn | --section "p0;p1;p2"
//                 [--gamma hurwitz|shift:SIGMA|sector:MU|disc:C,R] [--json] [--svg FILE] [--png FILE] [--pdf FILE]
//                 [--window K1MIN,K1MAX,K2MIN,K2MAX] [--grid N] [--seed S]
#include <nlohmann/json.hpp>

#include <ostream>

#include "cli/commands.hpp"
#include "cli/hard_limit.hpp"
#include "cli/section_options.hpp"
#include "geom/error.hpp"
#include "geom/region_summary.hpp"
#include "reports/output.hpp"
#include "reports/region_report.hpp"
#include "reports/svg.hpp"

namespace stabgeom::cli {
namespace {

struct RegionOptions : SectionOptions {
  std::string svg, png, pdf;
  std::string window;  // --window k1min,k1max,k2min,k2max
  bool json = false;
  bool boundary_points = false;  // --boundary-points
  int grid = 64;
  std::uint64_t seed = 1;
};

// --window k1min,k1max,k2min,k2max: four exact rationals, each range non-empty.
geom::Box parse_window(const std::string& text) {
  std::vector<std::string> parts(1);
  for (char c : text) {
    if (c == ',') parts.emplace_back();
    else parts.back().push_back(c);
  }
  if (parts.size() != 4)
    fail("bad-usage", "--window", text, "a window has four numbers", "k1min,k1max,k2min,k2max such as -1,4,0,10");
  const char* names[] = {"--window k1min", "--window k1max", "--window k2min", "--window k2max"};
  Q v[4];
  for (int k = 0; k < 4; ++k) v[k] = parse_rational(parts[static_cast<std::size_t>(k)], names[k]);
  if (!(v[0] < v[1]) || !(v[2] < v[3]))
    fail("bad-range", "--window", text, "a range of the window is empty or inverted", "k1min < k1max and k2min < k2max");
  return {v[0], v[1], v[2], v[3]};
}

int run_region(const RegionOptions& o, std::ostream& out) {
  const auto limit = time_limit(o);  // the exact work below, bounded by --seconds
  const HardLimit hard(o.seconds);    // also where the work polls nothing (inside CGAL)
  if (o.grid < 4 || o.grid > 1024) fail("bad-usage", "--grid", std::to_string(o.grid), "out of range", "4 <= N <= 1024");
  const geom::Section s = section_from(o, "region");
  geom::SummaryOptions so;
  so.grid = o.grid;
  so.seed = o.seed;
  if (!o.window.empty()) so.window = parse_window(o.window);
  const geom::RegionSummary r = geom::summarise_region(s, so);
  if (!o.svg.empty() || !o.png.empty() || !o.pdf.empty()) {
    // With a Γ other than the imaginary axis, the Hurwitz region is drawn beside it.
    const auto outline = reports::hurwitz_outline(s);
    const std::string svg = reports::region_svg(s, r, {}, "plot", {}, outline ? &*outline : nullptr);
    if (!o.svg.empty()) reports::write_file_atomically(o.svg, svg, "--svg");
    if (!o.png.empty()) reports::write_png(o.png, svg, "--png");
    if (!o.pdf.empty()) reports::write_pdf(o.pdf, svg, "--pdf");
  }
  if (o.json) out << reports::region_json(s, r, o.seed, o.boundary_points).dump(2) << '\n';
  else out << reports::region_text(s, r);
  return 0;
}
}  // namespace

void add_region_command(CLI::App& app, Action& action) {
  auto o = std::make_shared<RegionOptions>();
  CLI::App* sub = app.add_subcommand("region", "The stability region in a plane of two coefficients or a 2-D section");
  add_section_options(*sub, *o);
  sub->add_flag("--json", o->json, "Print JSON: empty, components, convex, certificate, bbox, unbounded, ...");
  sub->add_flag("--boundary-points", o->boundary_points,
                "With --json: each bounded component's polygon vertices as doubles (boundary_approx), for plotting");
  sub->add_option("--svg", o->svg, "Write an SVG plot of the region to FILE");
  sub->add_option("--png", o->png, "Write the plot as PNG to FILE (rendered by rsvg-convert, Debian's librsvg2-bin)");
  sub->add_option("--pdf", o->pdf, "Write the plot as PDF to FILE (rendered by rsvg-convert)");
  sub->add_option("--window", o->window,
                  "The plotted window k1min,k1max,k2min,k2max (exact rationals); default: framed around the "
                  "region's finite features");
  sub->add_option("--grid", o->grid, "Exact grid resolution of the sampled picture, bbox and convexity pool")->capture_default_str();
  sub->add_option("--seed", o->seed, "Seed of the convexity search")->check(seed_validator())->capture_default_str();
  sub->callback([o, &action] { action = [o](std::ostream& out) { return run_region(*o, out); }; });
}

}  // namespace stabgeom::cli
