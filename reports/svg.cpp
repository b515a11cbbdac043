#include "reports/svg.hpp"

#include <fmt/format.h>

#include <cmath>

#include "geom/roots.hpp"
#include "reports/escape.hpp"

namespace stabgeom::reports {
namespace {

constexpr double kWidth = 640, kHeight = 480, kLeft = 70, kRight = 20, kTop = 30, kBottom = 50;

struct Frame {
  double x0, x1, y0, y1;
  double px(double x) const { return kLeft + (x - x0) / (x1 - x0) * (kWidth - kLeft - kRight); }
  double py(double y) const { return kHeight - kBottom - (y - y0) / (y1 - y0) * (kHeight - kTop - kBottom); }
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

}  // namespace

std::string region_svg(const geom::Section& section, const geom::RegionSummary& s, const std::vector<SvgMark>& marks,
                       const std::string& id, const std::vector<SvgCurve>& curves) {
  const Frame f{to_double(s.view.k1_lo), to_double(s.view.k1_hi), to_double(s.view.k2_lo), to_double(s.view.k2_hi)};
  std::string o = fmt::format(
      "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{0}\" height=\"{1}\" viewBox=\"0 0 {0} {1}\" "
      "font-family=\"sans-serif\" font-size=\"12\">\n",
      kWidth, kHeight);
  o += fmt::format("<rect x=\"0\" y=\"0\" width=\"{}\" height=\"{}\" fill=\"white\"/>\n", kWidth, kHeight);
  o += fmt::format(
      "<clipPath id=\"{}\"><rect x=\"{:.2f}\" y=\"{:.2f}\" width=\"{:.2f}\" height=\"{:.2f}\"/></clipPath>\n", id,
      kLeft, kTop, kWidth - kLeft - kRight, kHeight - kTop - kBottom);
  const std::string clip = "clip-path=\"url(#" + id + ")\"";

  // The stable set: the exact polygons when every component is bounded, else the exact
  // grid's cells, merged along rows.
  bool polygons = !s.polygons.empty();
  for (const auto& p : s.polygons) polygons = polygons && p.has_value();
  const int g = s.grid;
  if (polygons) {
    o += "<g " + clip + " fill=\"#9ecae1\" stroke=\"none\" fill-rule=\"evenodd\" class=\"region\">\n";
    for (const auto& p : s.polygons) {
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
  } else {
    o += "<g " + clip + " fill=\"#9ecae1\" stroke=\"none\" shape-rendering=\"crispEdges\" class=\"region\">\n";
    const double cw = (f.x1 - f.x0) / std::max(g, 1), ch = (f.y1 - f.y0) / std::max(g, 1);
    for (int j = 0; j < g; ++j)
      for (int i = 0; i < g; ++i) {
        if (!s.grid_stable[static_cast<std::size_t>(j * g + i)]) continue;
        int k = i;
        while (k + 1 < g && s.grid_stable[static_cast<std::size_t>(j * g + k + 1)]) ++k;
        const double x = f.x0 + i * cw, y = f.y0 + (j + 1) * ch;
        o += fmt::format("<rect x=\"{:.2f}\" y=\"{:.2f}\" width=\"{:.2f}\" height=\"{:.2f}\"/>\n", f.px(x), f.py(y),
                         f.px(x + (k - i + 1) * cw) - f.px(x), f.py(f.y0) - f.py(f.y0 + ch));
        i = k;
      }
    o += "</g>\n";
  }

  // Axes frame, ticks, labels.
  o += fmt::format("<rect x=\"{:.2f}\" y=\"{:.2f}\" width=\"{:.2f}\" height=\"{:.2f}\" fill=\"none\" stroke=\"black\"/>\n",
                   kLeft, kTop, kWidth - kLeft - kRight, kHeight - kTop - kBottom);
  const double sx = tick_step(f.x0, f.x1, 6), sy = tick_step(f.y0, f.y1, 6);
  for (double t = std::ceil(f.x0 / sx) * sx; t <= f.x1; t += sx)
    o += fmt::format("<line x1=\"{0:.2f}\" y1=\"{1:.2f}\" x2=\"{0:.2f}\" y2=\"{2:.2f}\" stroke=\"black\"/>"
                     "<text x=\"{0:.2f}\" y=\"{3:.2f}\" text-anchor=\"middle\">{4}</text>\n",
                     f.px(t), kHeight - kBottom, kHeight - kBottom + 5, kHeight - kBottom + 18, number(t));
  for (double t = std::ceil(f.y0 / sy) * sy; t <= f.y1; t += sy)
    o += fmt::format("<line x1=\"{0:.2f}\" y1=\"{1:.2f}\" x2=\"{2:.2f}\" y2=\"{1:.2f}\" stroke=\"black\"/>"
                     "<text x=\"{3:.2f}\" y=\"{4:.2f}\" text-anchor=\"end\">{5}</text>\n",
                     kLeft - 5, f.py(t), kLeft, kLeft - 8, f.py(t) + 4, number(t));
  o += fmt::format("<text x=\"{:.2f}\" y=\"{:.2f}\" text-anchor=\"middle\" class=\"xlabel\">{}</text>\n",
                   (kLeft + kWidth - kRight) / 2, kHeight - 12, escape(section.k1_name));
  o += fmt::format("<text x=\"14\" y=\"{:.2f}\" text-anchor=\"middle\" transform=\"rotate(-90 14 {:.2f})\" "
                   "class=\"ylabel\">{}</text>\n",
                   (kTop + kHeight - kBottom) / 2, (kTop + kHeight - kBottom) / 2, escape(section.k2_name));

  // The boundary: D-curve branches and lines.
  o += "<g " + clip + " fill=\"none\" stroke-width=\"1.5\">\n";
  for (const auto& b : s.curve) {
    o += "<polyline class=\"dcurve\" stroke=\"#d62728\" points=\"";
    for (const auto& [a, c] : b.points) {
      const double x = to_double(a), y = to_double(c);
      // Far points only pull the line towards the edge: clamp them a little outside.
      const double X = std::clamp(f.px(x), -kWidth, 2 * kWidth), Y = std::clamp(f.py(y), -kHeight, 2 * kHeight);
      o += fmt::format("{:.2f},{:.2f} ", X, Y);
    }
    o += "\"/>\n";
  }
  for (const auto& c : curves) {
    o += "<polyline class=\"extra-curve\" stroke=\"#ff7f0e\" stroke-dasharray=\"4 2\" points=\"";
    for (const auto& [x, y] : c.points) {
      if (!(std::isfinite(x) && std::isfinite(y))) continue;
      o += fmt::format("{:.2f},{:.2f} ", std::clamp(f.px(x), -kWidth, 2 * kWidth), std::clamp(f.py(y), -kHeight, 2 * kHeight));
    }
    o += "\"><title>" + escape(c.what) + "</title></polyline>\n";
  }
  const geom::DDecomposition& dd = s.decomposition;
  auto draw_line = [&](double a, double b, double c, const char* cls, const char* colour) {
    double seg[4];
    if (clip_line(a, b, c, f, seg))
      o += fmt::format("<line class=\"{}\" x1=\"{:.2f}\" y1=\"{:.2f}\" x2=\"{:.2f}\" y2=\"{:.2f}\" stroke=\"{}\" "
                       "stroke-dasharray=\"6 3\"/>\n",
                       cls, f.px(seg[0]), f.py(seg[1]), f.px(seg[2]), f.py(seg[3]), colour);
  };
  if (dd.zero_root) draw_line(to_double(dd.zero_root->a), to_double(dd.zero_root->b), to_double(dd.zero_root->c), "zero-root", "#2ca02c");
  if (dd.infinite_root)
    draw_line(to_double(dd.infinite_root->a), to_double(dd.infinite_root->b), to_double(dd.infinite_root->c),
              "infinite-root", "#9467bd");
  if (dd.degree_drop)
    draw_line(to_double(dd.degree_drop->a), to_double(dd.degree_drop->b), to_double(dd.degree_drop->c), "degree-drop",
              "#8c564b");
  for (const auto& sl : dd.singular)
    for (const auto& [lo, hi] : geom::isolate_positive_roots(sl.at, fraction(1, 1 << 30))) {
      const Q x = (lo + hi) / 2;
      draw_line(to_double(sl.r1.evaluate(x)), to_double(sl.r2.evaluate(x)), to_double(sl.r0.evaluate(x)), "singular",
                "#ff7f0e");
    }
  o += "</g>\n";

  // Witnesses and the non-convexity certificate.
  for (const auto& [a, c] : s.topology.component_witnesses)
    o += fmt::format("<circle class=\"witness\" cx=\"{:.2f}\" cy=\"{:.2f}\" r=\"3.5\" fill=\"#1f77b4\" stroke=\"black\"/>\n",
                     f.px(to_double(a)), f.py(to_double(c)));
  if (s.nonconvexity) {
    const auto& n = *s.nonconvexity;
    o += fmt::format("<line class=\"certificate\" x1=\"{:.2f}\" y1=\"{:.2f}\" x2=\"{:.2f}\" y2=\"{:.2f}\" stroke=\"black\"/>\n",
                     f.px(to_double(n.p.first)), f.py(to_double(n.p.second)), f.px(to_double(n.q.first)),
                     f.py(to_double(n.q.second)));
    o += fmt::format("<circle class=\"certificate-unstable\" cx=\"{:.2f}\" cy=\"{:.2f}\" r=\"4\" fill=\"red\"/>\n",
                     f.px(to_double(n.between.first)), f.py(to_double(n.between.second)));
  }
  // The marks.
  for (const auto& m : marks) {
    const double x = f.px(m.x), y = f.py(m.y);
    if (!(std::isfinite(x) && std::isfinite(y))) continue;
    const std::string title = "<title>" + escape(m.what) + "</title>";
    if (m.kind == "cusp")
      o += fmt::format("<path class=\"mark cusp\" d=\"M{:.2f},{:.2f} l5,9 l-10,0 Z\" fill=\"#2ca02c\" stroke=\"black\">{}</path>\n", x,
                       y - 6, title);
    else if (m.kind == "double-point")
      o += fmt::format("<rect class=\"mark double-point\" x=\"{:.2f}\" y=\"{:.2f}\" width=\"8\" height=\"8\" fill=\"#9467bd\" "
                       "stroke=\"black\">{}</rect>\n",
                       x - 4, y - 4, title);
    else
      o += fmt::format("<path class=\"mark point\" d=\"M{0:.2f},{1:.2f} l10,10 M{2:.2f},{1:.2f} l-10,10\" stroke=\"black\" "
                       "stroke-width=\"2\">{3}</path>\n",
                       x - 5, y - 5, x + 5, title);
  }
  // Legend.
  const std::string fill = polygons ? std::string("exact polygon") : fmt::format("{}x{} exact grid", g, g);
  o += fmt::format("<text x=\"{:.2f}\" y=\"18\">stable set (shaded: {}), D-curve (red), "
                   "lines (dashed), witnesses (blue){}</text>\n",
                   kLeft, fill, marks.empty() ? "" : ", marks (hover)");
  for (std::size_t i = 0; i < curves.size(); ++i)
    o += fmt::format("<text x=\"{:.2f}\" y=\"{:.2f}\" text-anchor=\"end\" fill=\"#ff7f0e\">{} (dashed)</text>\n",
                     kWidth - kRight - 6, kTop + 16 + 14 * static_cast<double>(i), escape(curves[i].what));
  o += "</svg>\n";
  return o;
}

}  // namespace stabgeom::reports
