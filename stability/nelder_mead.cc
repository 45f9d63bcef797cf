#include "stability/nelder_mead.h"

#include <algorithm>
#include <cmath>

namespace slopesph::stability {

namespace {

struct Vertex {
  Point3 x;
  double f;
};

Point3 along(const Point3& from, const Point3& to, double t) {  // from + t (to - from)
  Point3 p;
  for (int k = 0; k < 3; ++k) p[k] = from[k] + t * (to[k] - from[k]);
  return p;
}

bool collapsed(const std::array<Vertex, 4>& simplex, double tolerance) {
  for (const Vertex& v : simplex)
    for (int k = 0; k < 3; ++k)
      if (std::abs(v.x[k] - simplex[0].x[k]) > tolerance) return false;
  return true;
}

}  // namespace

SimplexMinimum nelder_mead(const std::function<double(const Point3&)>& f, const Point3& start,
                           const Point3& step, double tolerance, long max_evaluations) {
  long evaluations = 0;
  auto evaluate = [&](const Point3& x) {
    ++evaluations;
    return Vertex{x, f(x)};
  };
  std::array<Vertex, 4> simplex;
  simplex[0] = evaluate(start);
  for (int k = 0; k < 3; ++k) {
    Point3 x = start;
    x[k] += step[k];
    simplex[k + 1] = evaluate(x);
  }
  auto by_value = [](const Vertex& a, const Vertex& b) { return a.f < b.f; };
  while (evaluations < max_evaluations) {
    std::sort(simplex.begin(), simplex.end(), by_value);
    if (collapsed(simplex, tolerance)) break;
    Point3 centroid{0.0, 0.0, 0.0};
    for (int v = 0; v < 3; ++v)
      for (int k = 0; k < 3; ++k) centroid[k] += simplex[v].x[k] / 3.0;
    Vertex& worst = simplex[3];
    const Vertex reflected = evaluate(along(centroid, worst.x, -1.0));
    if (reflected.f < simplex[0].f) {
      const Vertex expanded = evaluate(along(centroid, worst.x, -2.0));
      worst = expanded.f < reflected.f ? expanded : reflected;
      continue;
    }
    if (reflected.f < simplex[2].f) {
      worst = reflected;
      continue;
    }
    // Contract towards the better of the worst and its reflection.
    const bool outside = reflected.f < worst.f;
    const Vertex contracted = evaluate(along(centroid, worst.x, outside ? -0.5 : 0.5));
    if (contracted.f < std::min(reflected.f, worst.f)) {
      worst = contracted;
      continue;
    }
    for (int v = 1; v < 4; ++v) simplex[v] = evaluate(along(simplex[0].x, simplex[v].x, 0.5));
  }
  std::sort(simplex.begin(), simplex.end(), by_value);
  return {simplex[0].x, simplex[0].f, evaluations};
}

}  // namespace slopesph::stability
