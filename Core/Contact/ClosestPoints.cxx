// Closest points of a point and a triangle, and of two segments.
#include "ClosestPoints.h"

#include <algorithm>

namespace cloth
{

TrianglePoint closestPointOnTriangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c)
{
  const Vec3 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = dot(ab, ap), d2 = dot(ac, ap);
  if (d1 <= 0.0 && d2 <= 0.0)
  {
    return { a, { 1.0, 0.0, 0.0 }, 0 };
  }
  const Vec3 bp = p - b;
  const double d3 = dot(ab, bp), d4 = dot(ac, bp);
  if (d3 >= 0.0 && d4 <= d3)
  {
    return { b, { 0.0, 1.0, 0.0 }, 1 };
  }
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0)
  {
    const double v = d1 / (d1 - d3);
    return { a + v * ab, { 1.0 - v, v, 0.0 }, 3 };
  }
  const Vec3 cp = p - c;
  const double d5 = dot(ab, cp), d6 = dot(ac, cp);
  if (d6 >= 0.0 && d5 <= d6)
  {
    return { c, { 0.0, 0.0, 1.0 }, 2 };
  }
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0)
  {
    const double w = d2 / (d2 - d6);
    return { a + w * ac, { 1.0 - w, 0.0, w }, 5 };
  }
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0)
  {
    const double w = (d4 - d3) / ((d4 - d3) + (d5 - d6));
    return { b + w * (c - b), { 0.0, 1.0 - w, w }, 4 };
  }
  const double denominator = 1.0 / (va + vb + vc);
  const double v = vb * denominator, w = vc * denominator;
  return { a + v * ab + w * ac, { 1.0 - v - w, v, w }, 6 };
}

SegmentPoints closestPointsOfSegments(const Vec3& p0, const Vec3& p1, const Vec3& q0, const Vec3& q1)
{
  const Vec3 d1 = p1 - p0, d2 = q1 - q0, r = p0 - q0;
  const double a = dot(d1, d1), e = dot(d2, d2), f = dot(d2, r);
  // Relative to the segments' own lengths: a cloth edge is millimetres long.
  const double tiny = 1e-30;
  double s = 0.0, t = 0.0;
  if (a <= tiny && e <= tiny)
  {
    return { 0.0, 0.0, p0, q0 };
  }
  if (a <= tiny)
  {
    t = std::clamp(f / e, 0.0, 1.0);
  }
  else
  {
    const double c = dot(d1, r);
    if (e <= tiny)
    {
      s = std::clamp(-c / a, 0.0, 1.0);
    }
    else
    {
      const double b = dot(d1, d2);
      const double denominator = a * e - b * b; // >= 0; 0 when parallel
      s = denominator > 1e-14 * a * e ? std::clamp((b * f - c * e) / denominator, 0.0, 1.0) : 0.0;
      t = (b * s + f) / e;
      if (t < 0.0)
      {
        t = 0.0;
        s = std::clamp(-c / a, 0.0, 1.0);
      }
      else if (t > 1.0)
      {
        t = 1.0;
        s = std::clamp((b - c) / a, 0.0, 1.0);
      }
    }
  }
  return { s, t, p0 + s * d1, q0 + t * d2 };
}

} // namespace cloth
