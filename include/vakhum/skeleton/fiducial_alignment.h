#pragma once
// C_low->up from the fiducial balls that both CT datasets of a subject see
// (guide chapter V, §5.2: "the alignment matrix C_low->up contains the
// rotation and translation necessary to realign the above datasets";
// chapter II, "Important note 2": the aluminium balls "used in order to
// further process the data"). Centres: imaging/find_fiducials.h.
//
// Matching: no order is assumed and either list may hold balls the other
// dataset does not see. A rigid motion keeps distances, so a pair of
// correspondences (low i -> up a, low j -> up b) agrees when
// | |low_i - low_j| - |up_a - up_b| | <= tolerance. The matches are the
// largest set of correspondences, one-to-one, that agree pairwise (a
// maximum clique of the correspondence graph, Bron & Kerbosch 1973,
// "Algorithm 457: finding all cliques of an undirected graph", with
// pivoting), whose rigid fit leaves every ball within `tolerance`. Two such
// sets that differ (a symmetric layout of balls) are ambiguous and refused.
//
// Fit: least squares, rotation and translation without scale (Umeyama
// 1991, "Least-squares estimation of transformation parameters between two
// point patterns", IEEE PAMI 13(4); the closed form of Horn 1987),
// through Eigen::umeyama. Details: docs/fiducials.md.

#include <Eigen/Core>
#include <cstddef>
#include <vector>

#include "vakhum/geometry/rigid_transform.h"
#include "vakhum/imaging/find_fiducials.h"

namespace vakhum {

struct FiducialMatchOptions {
  /// mm: how far two distances, and a fitted ball from its match, may differ.
  double tolerance = 1.0;
};

struct FiducialPair {
  std::size_t low = 0, up = 0;  ///< indices into the two lists
  double residual = 0.0;        ///< |C low - up|, mm
};

struct FiducialAlignment {
  RigidTransform low_to_up;         ///< C_low->up: p_up = R p_low + d
  std::vector<FiducialPair> pairs;  ///< the matches, by low index
  double rms = 0.0;                 ///< root mean square of the residuals, mm
  std::vector<std::size_t> unmatched_low, unmatched_up;
};

/// Matches the balls and fits C_low->up. Throws InputError (exit 4) when
/// fewer than 3 balls match, when the matched balls lie within `tolerance`
/// of one line (the rotation about it is unknown), or when two different
/// sets of matches fit equally well; the message says which and what is
/// needed, naming balls by their number. Only the centres (CT frames, mm)
/// of `low` and `up` are used.
FiducialAlignment align_fiducials_low_to_up(const std::vector<Fiducial>& low, const std::vector<Fiducial>& up,
                                            const FiducialMatchOptions& options = {});

}  // namespace vakhum
