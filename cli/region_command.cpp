// stabgeom region --plane ai,aj --coeffs c0,...,cn | --section "p0;p1;p2"
//                 [--gamma hurwitz|shift:SIGMA|sector:MU|disc:C,R] [--json] [--svg FILE] [--png FILE] [--grid N] [--seed S]
#include <nlohmann/json.hpp>

#include <ostream>

#include "cli/commands.hpp"
#include "reports/output.hpp"
#include "cli/section_options.hpp"
#include "geom/error.hpp"
#include "geom/region_summary.hpp"
#include "reports/region_report.hpp"
#include "reports/svg.hpp"

namespace stabgeom::cli {
namespace {

struct RegionOptions : SectionOptions {
  std::string svg, png;
  bool json = false;
  int grid = 64;
  std::uint64_t seed = 1;
};

int run_region(const RegionOptions& o, std::ostream& out) {
  if (o.grid < 4 || o.grid > 1024) fail("bad-usage", "--grid", std::to_string(o.grid), "out of range", "4 <= N <= 1024");
  const geom::Section s = section_from(o, "region");
  geom::SummaryOptions so;
  so.grid = o.grid;
  so.seed = o.seed;
  const geom::RegionSummary r = geom::summarise_region(s, so);
  if (!o.svg.empty() || !o.png.empty()) {
    // With a Γ other than the imaginary axis, the Hurwitz region is drawn beside it.
    const auto outline = reports::hurwitz_outline(s);
    const std::string svg = reports::region_svg(s, r, {}, "plot", {}, outline ? &*outline : nullptr);
    if (!o.svg.empty()) reports::write_file_atomically(o.svg, svg, "--svg");
    if (!o.png.empty()) reports::write_png(o.png, svg, "--png");
  }
  if (o.json) out << reports::region_json(s, r, o.seed).dump(2) << '\n';
  else out << reports::region_text(s, r);
  return 0;
}
}  // namespace

void add_region_command(CLI::App& app, Action& action) {
  auto o = std::make_shared<RegionOptions>();
  CLI::App* sub = app.add_subcommand("region", "The stability region in a plane of two coefficients or a 2-D section");
  add_section_options(*sub, *o);
  sub->add_flag("--json", o->json, "Print JSON: empty, components, convex, certificate, bbox, unbounded, ...");
  sub->add_option("--svg", o->svg, "Write an SVG plot of the region to FILE");
  sub->add_option("--png", o->png, "Write the plot as PNG to FILE (rendered by rsvg-convert, Debian's librsvg2-bin)");
  sub->add_option("--grid", o->grid, "Exact grid resolution of the sampled picture, bbox and convexity pool")->capture_default_str();
  sub->add_option("--seed", o->seed, "Seed of the convexity search")->check(seed_validator())->capture_default_str();
  sub->callback([o, &action] { action = [o](std::ostream& out) { return run_region(*o, out); }; });
}

}  // namespace stabgeom::cli
