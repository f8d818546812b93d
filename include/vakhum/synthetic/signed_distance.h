#pragma once
// Signed-distance primitives and their smooth combinations: the building
// blocks of the synthetic subject's bones and soft tissue (issue 9).
// Every function returns mm, negative inside, positive outside.
//
// Sources: J. C. Hart, "Sphere tracing", The Visual Computer 12 (1996), for
// distance bounds; I. Quilez, "distance functions" and "smooth minimum"
// (iquilezles.org/articles), for the round cone, the ellipsoid bound and the
// polynomial smooth minimum.
//
// The sphere, capsule, round cone and slab are exact distances; the ellipsoid
// is a bound close to the distance near the surface; smooth_union is a
// little below min(a, b) only where both are within k of zero. Callers that
// use a value as a distance (the CT's partial-volume test) keep a margin.

#include <Eigen/Core>

namespace vakhum::synthetic {

/// |p - centre| - radius.
double sphere_distance(const Eigen::Vector3d& p, const Eigen::Vector3d& centre, double radius);

/// A round cone: the convex hull of a sphere of radius ra at a and one of
/// radius rb at b (ra == rb is a capsule).
double round_cone_distance(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b, double ra,
                           double rb);

/// An axis-aligned ellipsoid with semi-axes `radii` (all > 0).
double ellipsoid_distance(const Eigen::Vector3d& p, const Eigen::Vector3d& centre, const Eigen::Vector3d& radii);

/// A slab of half-thickness `half_thickness` around the triangle a b c.
double plate_distance(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                      const Eigen::Vector3d& c, double half_thickness);

/// min(a, b) with the crease rounded over a blend width k (> 0), mm.
double smooth_union(double a, double b, double k);

/// max(a, -b): `a` with `b` carved out, the edge rounded over k (> 0).
double smooth_subtraction(double a, double b, double k);

}  // namespace vakhum::synthetic
