#include "geom/polyline.hpp"

#include <CGAL/Cartesian.h>
#include <CGAL/Gmpq.h>
#include <CGAL/Sweep_line_2_algorithms.h>

#include <algorithm>

namespace stabgeom::geom {

std::vector<PointQ> polyline_self_crossings(const std::vector<PointQ>& v) {
  using Kernel = CGAL::Cartesian<CGAL::Gmpq>;
  auto point = [](const PointQ& p) { return Kernel::Point_2(CGAL::Gmpq(p.first.get_mpq_t()), CGAL::Gmpq(p.second.get_mpq_t())); };
  std::vector<Kernel::Segment_2> segments;
  for (std::size_t i = 0; i + 1 < v.size(); ++i)
    if (v[i] != v[i + 1]) segments.emplace_back(point(v[i]), point(v[i + 1]));
  std::vector<Kernel::Point_2> found;
  // Without endpoints: the vertex shared by consecutive segments is not a crossing.
  CGAL::compute_intersection_points(segments.begin(), segments.end(), std::back_inserter(found), false);
  std::vector<PointQ> out;
  for (const auto& p : found) out.push_back({Q(p.x().mpq()), Q(p.y().mpq())});
  // A crossing at a vertex of both branches is an endpoint of every segment through it,
  // which the sweep does not report without endpoints: it is a repeated vertex.
  std::vector<std::pair<PointQ, std::size_t>> sorted;
  for (std::size_t i = 0; i < v.size(); ++i) sorted.push_back({v[i], i});
  std::sort(sorted.begin(), sorted.end());
  for (std::size_t i = 0; i + 1 < sorted.size(); ++i)
    if (sorted[i].first == sorted[i + 1].first && sorted[i + 1].second > sorted[i].second + 1)
      out.push_back(sorted[i].first);
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

}  // namespace stabgeom::geom
