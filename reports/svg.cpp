#include "reports/svg.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "geom/roots.hpp"
#include "reports/escape.hpp"

namespace stabgeom::reports {
namespace {

constexpr double kWidth = 640, kPlotHeight = 470, kLeft = 70, kRight = 20, kTop = 16, kBottom = 50;

struct Frame {
  double x0, x1, y0, y1;
  double px(double x) const { return kLeft + (x - x0) / (x1 - x0) * (kWidth - kLeft - kRight); }
  double py(double y) const { return kPlotHeight - kBottom - (y - y0) / (y1 - y0) * (kPlotHeight - kTop - kBottom); }
};

// 1, 2 or 5 times a power of ten, about `count` ticks over [lo, hi].
double tick_step(double lo, double hi, int count) {
  const double raw = (hi - lo) / count;
  const double p = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0, 10.0})
    if (m * p >= raw) return m * p;
  return 10 * p;
}

std::string number(double v) {
  if (v == 0) return "0";
  const double a = std::fabs(v);
  if (a >= 1e5 || a < 1e-3) return fmt::format("{:.3g}", v);
  return fmt::format("{:.4g}", v);
}

std::string escape(const std::string& s) { return escape_markup(s); }

// The segment of a k1 + b k2 + c = 0 inside the frame, if any.
bool clip_line(double a, double b, double c, const Frame& f, double out[4]) {
  std::vector<std::pair<double, double>> pts;
  auto add = [&](double x, double y) {
    if (x >= f.x0 - 1e-12 && x <= f.x1 + 1e-12 && y >= f.y0 - 1e-12 && y <= f.y1 + 1e-12) pts.push_back({x, y});
  };
  if (b != 0) {
    add(f.x0, -(a * f.x0 + c) / b);
    add(f.x1, -(a * f.x1 + c) / b);
  }
  if (a != 0) {
    add(-(b * f.y0 + c) / a, f.y0);
    add(-(b * f.y1 + c) / a, f.y1);
  }
  if (pts.size() < 2) return false;
  out[0] = pts[0].first, out[1] = pts[0].second, out[2] = pts.back().first, out[3] = pts.back().second;
  for (const auto& p : pts)
    if (std::hypot(p.first - pts[0].first, p.second - pts[0].second) >
        std::hypot(out[2] - out[0], out[3] - out[1]))
      out[2] = p.first, out[3] = p.second;
  return true;
}


// Where the horizontal line k2 = y meets the drawn boundary: the D-curve samples, the
// zero-root, infinite-root and degree-drop lines and the singular lines; sorted.
std::vector<double> boundary_crossings(const std::vector<geom::CurveBranch>& curve, const std::vector<geom::Line>& lines,
                                       double y) {
  std::vector<double> xs;
  for (const auto& b : curve)
    for (std::size_t i = 0; i + 1 < b.points.size(); ++i) {
      const double x0 = to_double(b.points[i].first), y0 = to_double(b.points[i].second);
      const double x1 = to_double(b.points[i + 1].first), y1 = to_double(b.points[i + 1].second);
      if ((y0 - y) * (y1 - y) > 0 || y0 == y1) continue;
      xs.push_back(x0 + (y - y0) * (x1 - x0) / (y1 - y0));
    }
  for (const auto& l : lines)
    if (sgn(l.a) != 0) xs.push_back(-(to_double(l.b) * y + to_double(l.c)) / to_double(l.a));
  std::sort(xs.begin(), xs.end());
  return xs;
}

// The singular lines, each at the midpoint of its frequency's isolating interval.
std::vector<geom::Line> singular_lines(const geom::DDecomposition& dd) {
  std::vector<geom::Line> out;
  for (const auto& sl : dd.singular)
    for (const auto& [lo, hi] : geom::isolate_positive_roots(sl.at, fraction(1, 1 << 30))) {
      const Q x = (lo + hi) / 2;
      out.push_back({sl.r1.evaluate(x), sl.r2.evaluate(x), sl.r0.evaluate(x)});
    }
  return out;
}

// Every boundary line of a decomposition.
std::vector<geom::Line> boundary_lines(const geom::DDecomposition& dd) {
  std::vector<geom::Line> out = singular_lines(dd);
  for (const auto& l : {dd.zero_root, dd.infinite_root, dd.degree_drop})
    if (l) out.push_back(*l);
  return out;
}

bool has_polygons(const geom::RegionSummary& s) {
  bool polygons = !s.polygons.empty();
  for (const auto& p : s.polygons) polygons = polygons && p.has_value();
  return polygons;
}

constexpr int kStrips = 240;  // horizontal strips of the shading, under 2 pixels each

// The stable set: the exact polygons when asked and every component is bounded; else
// horizontal strips, each cut where it meets the drawn boundary, and each piece between
// two crossings shaded when the exact test finds its middle point stable (membership is
// constant between crossings, the boundary being all of D-curve and lines).
void draw_stable_set(std::string& o, const geom::Section& section, const geom::RegionSummary* polygons_of,
                     const std::vector<geom::CurveBranch>& curve, const geom::DDecomposition& dd, const Frame& f,
                     const std::string& clip, const char* colour, const char* cls) {
  if (polygons_of && has_polygons(*polygons_of)) {
    o += fmt::format("<g {} fill=\"{}\" stroke=\"none\" fill-rule=\"evenodd\" class=\"{}\">\n", clip, colour, cls);
    for (const auto& p : polygons_of->polygons) {
      o += "<path d=\"";
      for (const auto& loop : p->loops) {
        char cmd = 'M';
        for (const auto& [a, c] : loop) {
          o += fmt::format("{}{:.2f},{:.2f} ", cmd, f.px(to_double(a)), f.py(to_double(c)));
          cmd = 'L';
        }
        o += "Z ";
      }
      o += "\"/>\n";
    }
    o += "</g>\n";
    return;
  }
  o += fmt::format("<g {} fill=\"{}\" stroke=\"none\" shape-rendering=\"crispEdges\" class=\"{}\">\n", clip, colour, cls);
  const std::vector<geom::Line> lines = boundary_lines(dd);
  const double h = (f.y1 - f.y0) / kStrips, min_width = (f.x1 - f.x0) / 2000;
  const geom::StabilityProbe probe(section);
  for (int j = 0; j < kStrips; ++j) {
    const double ylo = f.y0 + j * h, yhi = ylo + h, ym = (ylo + yhi) / 2;
    std::vector<double> cuts{f.x0};
    for (double x : boundary_crossings(curve, lines, ym))
      if (x > cuts.back() && x < f.x1) cuts.push_back(x);
    cuts.push_back(f.x1);
    for (std::size_t k = 0; k + 1 < cuts.size(); ++k) {
      if (cuts[k + 1] - cuts[k] < min_width) continue;
      if (!probe.is_stable_at(Q((cuts[k] + cuts[k + 1]) / 2), Q(ym))) continue;
      o += fmt::format("<rect x=\"{:.2f}\" y=\"{:.2f}\" width=\"{:.2f}\" height=\"{:.2f}\"/>\n", f.px(cuts[k]), f.py(yhi),
                       f.px(cuts[k + 1]) - f.px(cuts[k]), f.py(ylo) - f.py(yhi));
    }
  }
  o += "</g>\n";
}

// The D-curve sampled exactly for this frame: chord error under half a pixel.
std::vector<geom::CurveBranch> frame_samples(const geom::DDecomposition& dd, const Frame& f) {
  geom::SamplingOptions so;
  so.max_points = 3000;
  so.tolerance = 0.5;
  so.scale_k1 = (kWidth - kLeft - kRight) / (f.x1 - f.x0);
  so.scale_k2 = (kPlotHeight - kTop - kBottom) / (f.y1 - f.y0);
  so.window = {f.x0, f.x1, f.y0, f.y1};
  so.clip = std::max(so.clip, 1e3 * std::hypot(f.x1 - f.x0, f.y1 - f.y0));
  return geom::sample_dcurve(dd, so);
}

void draw_curve(std::string& o, const std::vector<geom::CurveBranch>& branches, const Frame& f, const char* colour,
                const char* cls, double width) {
  for (const auto& b : branches) {
    o += fmt::format("<polyline class=\"{}\" stroke=\"{}\" stroke-width=\"{}\" points=\"", cls, colour, width);
    for (const auto& [a, c] : b.points) {
      // Far points only pull the line towards the edge: clamp them a little outside.
      const double X = std::clamp(f.px(to_double(a)), -kWidth, 2 * kWidth);
      const double Y = std::clamp(f.py(to_double(c)), -kPlotHeight, 2 * kPlotHeight);
      o += fmt::format("{:.2f},{:.2f} ", X, Y);
    }
    o += "\"/>\n";
  }
}

// What each boundary line means along Γ.
struct LineNames {
  std::string zero_root, infinite_root;
};
LineNames line_names(const geom::Gamma& g) {
  return {g.region().zero_root_text(g.params()), g.region().infinite_root_text(g.params())};
}

struct LegendItem {
  enum class Swatch { fill, line, dashed, dot, cross, triangle, square, orange_dashed };
  Swatch swatch;
  std::string colour, text;
};

// Words wrapped at `width` characters; a longer word stands alone.
std::vector<std::string> wrapped(const std::string& text, std::size_t width) {
  std::vector<std::string> lines(1);
  std::size_t i = 0;
  while (i < text.size()) {
    const std::size_t j = std::min(text.find(' ', i), text.size());
    const std::string word = text.substr(i, j - i);
    if (!lines.back().empty() && lines.back().size() + 1 + word.size() > width) lines.emplace_back();
    lines.back() += (lines.back().empty() ? "" : " ") + word;
    i = j + 1;
  }
  return lines;
}

std::string legend(const std::vector<LegendItem>& items, double top, double& height) {
  constexpr double kLine = 15, kText = 34;
  constexpr std::size_t kChars = 86;  // at 12 px sans-serif, within the 640 px width
  std::string body;
  double y = top + 14;
  for (const auto& item : items) {
    const double sy = y - 4;
    switch (item.swatch) {
      case LegendItem::Swatch::fill:
        body += fmt::format("<rect x=\"14\" y=\"{:.2f}\" width=\"14\" height=\"10\" fill=\"{}\" stroke=\"#666\"/>\n", sy - 5, item.colour);
        break;
      case LegendItem::Swatch::line:
        body += fmt::format("<line x1=\"12\" y1=\"{0:.2f}\" x2=\"30\" y2=\"{0:.2f}\" stroke=\"{1}\" stroke-width=\"2\"/>\n", sy, item.colour);
        break;
      case LegendItem::Swatch::dashed:
      case LegendItem::Swatch::orange_dashed:
        body += fmt::format(
            "<line x1=\"12\" y1=\"{0:.2f}\" x2=\"30\" y2=\"{0:.2f}\" stroke=\"{1}\" stroke-width=\"1.5\" stroke-dasharray=\"{2}\"/>\n", sy,
            item.colour, item.swatch == LegendItem::Swatch::dashed ? "6 3" : "4 2");
        break;
      case LegendItem::Swatch::dot:
        body += fmt::format("<circle cx=\"21\" cy=\"{:.2f}\" r=\"3.5\" fill=\"{}\" stroke=\"black\"/>\n", sy, item.colour);
        break;
      case LegendItem::Swatch::cross:
        body += fmt::format("<path d=\"M16,{0:.2f} l10,10 M26,{0:.2f} l-10,10\" stroke=\"black\" stroke-width=\"2\"/>\n", sy - 5);
        break;
      case LegendItem::Swatch::triangle:
        body += fmt::format("<path d=\"M21,{:.2f} l5,9 l-10,0 Z\" fill=\"#2ca02c\" stroke=\"black\"/>\n", sy - 5);
        break;
      case LegendItem::Swatch::square:
        body += fmt::format("<rect x=\"17\" y=\"{:.2f}\" width=\"8\" height=\"8\" fill=\"#9467bd\" stroke=\"black\"/>\n", sy - 4);
        break;
    }
    for (const auto& line : wrapped(item.text, kChars)) {
      body += fmt::format("<text x=\"{:.2f}\" y=\"{:.2f}\">{}</text>\n", kText, y, escape(line));
      y += kLine;
    }
  }
  height = y - top;
  return fmt::format("<g class=\"legend\">\n<rect x=\"6\" y=\"{:.2f}\" width=\"{:.2f}\" height=\"{:.2f}\" fill=\"white\" "
                     "stroke=\"#999\"/>\n",
                     top, kWidth - 12, height) +
         body + "</g>\n";
}

}  // namespace

std::optional<SvgOutline> hurwitz_outline(const geom::Section& section) {
  if (section.gamma.is_hurwitz()) return std::nullopt;
  geom::Section hurwitz = section;
  hurwitz.gamma = geom::Gamma::hurwitz();
  return SvgOutline{hurwitz, geom::decompose(hurwitz)};
}

namespace {

// Paints one region plot, layer by layer, bottom up (the stable sets, the axes, the
// boundary, the witnesses, the marks), collecting the legend's items as it goes; the
// header comes last, when the legend's height is known.
class RegionPainter {
 public:
  RegionPainter(const geom::Section& section, const geom::RegionSummary& s, const std::string& id, const SvgOutline* outline)
      : section_(section),
        s_(s),
        f_{to_double(s.view.k1_lo), to_double(s.view.k1_hi), to_double(s.view.k2_lo), to_double(s.view.k2_hi)},
        gamma_(!section.gamma.is_hurwitz()),
        outline_(outline),
        clip_("clip-path=\"url(#" + id + ")\""),
        branches_(frame_samples(s.decomposition, f_)),
        outline_branches_(outline ? frame_samples(outline->decomposition, f_) : std::vector<geom::CurveBranch>{}) {
    o_ += fmt::format("<rect x=\"0\" y=\"0\" width=\"{}\" height=\"{}\" fill=\"white\"/>\n", kWidth, kPlotHeight);
    o_ += fmt::format(
        "<clipPath id=\"{}\"><rect x=\"{:.2f}\" y=\"{:.2f}\" width=\"{:.2f}\" height=\"{:.2f}\"/></clipPath>\n", id,
        kLeft, kTop, kWidth - kLeft - kRight, kPlotHeight - kTop - kBottom);
  }

  std::string paint(const std::vector<SvgCurve>& curves, const std::vector<SvgMark>& marks) {
    stable_sets();
    axes();
    boundary(curves);
    witnesses();
    points(marks);
    double legend_height = 0;
    const std::string key = legend(items_, kPlotHeight + 4, legend_height);
    const double height = kPlotHeight + 4 + legend_height + 6;
    return fmt::format("<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{0}\" height=\"{1:.0f}\" viewBox=\"0 0 {0} {1:.0f}\" "
                       "font-family=\"sans-serif\" font-size=\"12\">\n"
                       "<rect x=\"0\" y=\"0\" width=\"{0}\" height=\"{1:.0f}\" fill=\"white\"/>\n",
                       kWidth, std::ceil(height)) +
           o_ + key + "</svg>\n";
  }

 private:
  using Sw = LegendItem::Swatch;

  void stable_sets() {
    const char* fill_colour = gamma_ ? "#fdae6b" : "#9ecae1";
    if (outline_)
      draw_stable_set(o_, outline_->section, nullptr, outline_branches_, outline_->decomposition, f_, clip_, "#e3e3e3",
                      "hurwitz-region");
    draw_stable_set(o_, section_, &s_, branches_, s_.decomposition, f_, clip_, fill_colour, gamma_ ? "region gamma-region" : "region");
    const std::string fill = has_polygons(s_) ? std::string("exact polygons")
                                              : "strips cut at the boundary, each piece's middle decided exactly";
    items_.push_back({Sw::fill, fill_colour,
                      gamma_ ? "stable set: every root in " + section_.gamma.region_text() + " (" + section_.gamma.spec() +
                                   "), shaded: " + fill
                             : "stable set (Hurwitz), shaded: " + fill});
    if (outline_)
      items_.push_back({Sw::fill, "#e3e3e3",
                        "Hurwitz stable set (Re s < 0) of the same plane, for comparison, outlined by its D-curve (grey)"});
  }

  // The axes' frame, ticks and labels.
  void axes() {
    const Frame& f = f_;
    o_ += fmt::format("<rect x=\"{:.2f}\" y=\"{:.2f}\" width=\"{:.2f}\" height=\"{:.2f}\" fill=\"none\" stroke=\"black\"/>\n",
                      kLeft, kTop, kWidth - kLeft - kRight, kPlotHeight - kTop - kBottom);
    const double sx = tick_step(f.x0, f.x1, 6), sy = tick_step(f.y0, f.y1, 6);
    for (double t = std::ceil(f.x0 / sx) * sx; t <= f.x1; t += sx)
      o_ += fmt::format("<line x1=\"{0:.2f}\" y1=\"{1:.2f}\" x2=\"{0:.2f}\" y2=\"{2:.2f}\" stroke=\"black\"/>"
                        "<text x=\"{0:.2f}\" y=\"{3:.2f}\" text-anchor=\"middle\">{4}</text>\n",
                        f.px(t), kPlotHeight - kBottom, kPlotHeight - kBottom + 5, kPlotHeight - kBottom + 18, number(t));
    for (double t = std::ceil(f.y0 / sy) * sy; t <= f.y1; t += sy)
      o_ += fmt::format("<line x1=\"{0:.2f}\" y1=\"{1:.2f}\" x2=\"{2:.2f}\" y2=\"{1:.2f}\" stroke=\"black\"/>"
                        "<text x=\"{3:.2f}\" y=\"{4:.2f}\" text-anchor=\"end\">{5}</text>\n",
                        kLeft - 5, f.py(t), kLeft, kLeft - 8, f.py(t) + 4, number(t));
    o_ += fmt::format("<text x=\"{:.2f}\" y=\"{:.2f}\" text-anchor=\"middle\" class=\"xlabel\">{}</text>\n",
                      (kLeft + kWidth - kRight) / 2, kPlotHeight - 12, escape(section_.k1_name));
    o_ += fmt::format("<text x=\"14\" y=\"{:.2f}\" text-anchor=\"middle\" transform=\"rotate(-90 14 {:.2f})\" "
                      "class=\"ylabel\">{}</text>\n",
                      (kTop + kPlotHeight - kBottom) / 2, (kTop + kPlotHeight - kBottom) / 2, escape(section_.k2_name));
  }

  bool dashed_line(const geom::Line& l, const char* cls, const char* colour) {
    double seg[4];
    if (!clip_line(to_double(l.a), to_double(l.b), to_double(l.c), f_, seg)) return false;
    o_ += fmt::format("<line class=\"{}\" x1=\"{:.2f}\" y1=\"{:.2f}\" x2=\"{:.2f}\" y2=\"{:.2f}\" stroke=\"{}\" "
                      "stroke-dasharray=\"6 3\"/>\n",
                      cls, f_.px(seg[0]), f_.py(seg[1]), f_.px(seg[2]), f_.py(seg[3]), colour);
    return true;
  }

  // The boundary: D-curve branches, the extra curves, and the lines.
  void boundary(const std::vector<SvgCurve>& curves) {
    const geom::DDecomposition& dd = s_.decomposition;
    o_ += "<g " + clip_ + " fill=\"none\" stroke-width=\"1.5\">\n";
    if (outline_) draw_curve(o_, outline_branches_, f_, "#888888", "hurwitz-dcurve", 1);
    draw_curve(o_, branches_, f_, "#d62728", "dcurve", 1.5);
    if (!branches_.empty())
      items_.push_back({Sw::line, "#d62728",
                        gamma_ ? "D-curve along Γ: a root on the edge of " + section_.gamma.region_text() +
                                     " (exact samples, chord error under half a pixel)"
                               : "D-curve: a root on the imaginary axis (exact samples, chord error under half a pixel)"});
    for (const auto& c : curves) {
      o_ += "<polyline class=\"extra-curve\" stroke=\"#ff7f0e\" stroke-dasharray=\"4 2\" points=\"";
      for (const auto& [x, y] : c.points) {
        if (!(std::isfinite(x) && std::isfinite(y))) continue;
        o_ += fmt::format("{:.2f},{:.2f} ", std::clamp(f_.px(x), -kWidth, 2 * kWidth), std::clamp(f_.py(y), -kPlotHeight, 2 * kPlotHeight));
      }
      o_ += "\"><title>" + escape(c.what) + "</title></polyline>\n";
      items_.push_back({Sw::orange_dashed, "#ff7f0e", c.what + " (floating, for the eye)"});
    }
    const LineNames names = line_names(section_.gamma);
    if (dd.zero_root && dashed_line(*dd.zero_root, "zero-root", "#2ca02c")) items_.push_back({Sw::dashed, "#2ca02c", names.zero_root});
    if (dd.infinite_root && dashed_line(*dd.infinite_root, "infinite-root", "#9467bd"))
      items_.push_back({Sw::dashed, "#9467bd", names.infinite_root});
    if (dd.degree_drop && dashed_line(*dd.degree_drop, "degree-drop", "#8c564b"))
      items_.push_back({Sw::dashed, "#8c564b", "the degree drops (a root leaves through infinity, outside the disc)"});
    bool singular = false;
    for (const geom::Line& l : singular_lines(dd)) singular = dashed_line(l, "singular", "#ff7f0e") || singular;
    if (singular) items_.push_back({Sw::dashed, "#ff7f0e", "singular lines: a whole line with the same root on the boundary"});
    o_ += "</g>\n";
  }

  // The witnesses and the non-convexity certificate.
  void witnesses() {
    for (const auto& [a, c] : s_.topology.component_witnesses)
      o_ += fmt::format("<circle class=\"witness\" cx=\"{:.2f}\" cy=\"{:.2f}\" r=\"3.5\" fill=\"#1f77b4\" stroke=\"black\"/>\n",
                        f_.px(to_double(a)), f_.py(to_double(c)));
    if (!s_.topology.component_witnesses.empty())
      items_.push_back({Sw::dot, "#1f77b4", "a stable witness of each component (exact)"});
    if (!s_.nonconvexity) return;
    const auto& n = *s_.nonconvexity;
    o_ += fmt::format("<line class=\"certificate\" {} x1=\"{:.2f}\" y1=\"{:.2f}\" x2=\"{:.2f}\" y2=\"{:.2f}\" stroke=\"black\"/>\n",
                      clip_, f_.px(to_double(n.p.first)), f_.py(to_double(n.p.second)), f_.px(to_double(n.q.first)),
                      f_.py(to_double(n.q.second)));
    o_ += fmt::format("<circle class=\"certificate-unstable\" cx=\"{:.2f}\" cy=\"{:.2f}\" r=\"4\" fill=\"red\"/>\n",
                      f_.px(to_double(n.between.first)), f_.py(to_double(n.between.second)));
    items_.push_back({Sw::dot, "red", "non-convexity certificate: an unstable point on the segment between two stable points"});
  }

  // The marks: with more than one point mark, each is numbered beside its cross and in
  // the legend.
  void points(const std::vector<SvgMark>& marks) {
    using Kind = SvgMark::Kind;
    bool cusp = false, double_point = false;
    const auto point_marks = std::count_if(marks.begin(), marks.end(), [](const SvgMark& m) { return m.kind == Kind::point; });
    int point_number = 0;
    for (const auto& m : marks) {
      const double x = f_.px(m.x), y = f_.py(m.y);
      if (!(std::isfinite(x) && std::isfinite(y))) continue;
      const std::string title = "<title>" + escape(m.what) + "</title>";
      switch (m.kind) {
        case Kind::cusp:
          o_ += fmt::format("<path class=\"mark cusp\" d=\"M{:.2f},{:.2f} l5,9 l-10,0 Z\" fill=\"#2ca02c\" stroke=\"black\">{}</path>\n",
                            x, y - 6, title);
          cusp = true;
          continue;
        case Kind::double_point:
          o_ += fmt::format("<rect class=\"mark double-point\" x=\"{:.2f}\" y=\"{:.2f}\" width=\"8\" height=\"8\" fill=\"#9467bd\" "
                            "stroke=\"black\">{}</rect>\n",
                            x - 4, y - 4, title);
          double_point = true;
          continue;
        case Kind::point: break;
      }
      o_ += fmt::format("<path class=\"mark point\" d=\"M{0:.2f},{1:.2f} l10,10 M{2:.2f},{1:.2f} l-10,10\" stroke=\"black\" "
                        "stroke-width=\"2\">{3}</path>\n",
                        x - 5, y - 5, x + 5, title);
      const bool inside = m.x >= f_.x0 && m.x <= f_.x1 && m.y >= f_.y0 && m.y <= f_.y1;
      std::string label;
      if (point_marks > 1) {
        label = std::to_string(++point_number);
        if (inside)
          o_ += fmt::format("<text class=\"mark-label\" x=\"{:.2f}\" y=\"{:.2f}\" font-weight=\"bold\">{}</text>\n", x + 8, y - 6,
                            label);
        label += ": ";
      }
      items_.push_back({Sw::cross, "black",
                        label + (inside ? m.what
                                        : m.what + fmt::format(" (outside the plotted window, at ({}, {}))", number(m.x), number(m.y)))});
    }
    if (cusp) items_.push_back({Sw::triangle, "#2ca02c", "cusps of the D-curve (singular points)"});
    if (double_point) items_.push_back({Sw::square, "#9467bd", "double points of the D-curve (self-intersections)"});
  }

  const geom::Section& section_;
  const geom::RegionSummary& s_;
  const Frame f_;
  const bool gamma_;
  const SvgOutline* outline_;
  const std::string clip_;
  const std::vector<geom::CurveBranch> branches_, outline_branches_;
  std::vector<LegendItem> items_;
  std::string o_;  // the plot; the header comes last
};

}  // namespace

std::string region_svg(const geom::Section& section, const geom::RegionSummary& s, const std::vector<SvgMark>& marks,
                       const std::string& id, const std::vector<SvgCurve>& curves, const SvgOutline* outline) {
  return RegionPainter(section, s, id, outline).paint(curves, marks);
}

}  // namespace stabgeom::reports
