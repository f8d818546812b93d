// C_low->up from matched fiducial balls: correspondence cliques, then
// Eigen::umeyama (see the header).
#include "vakhum/skeleton/fiducial_alignment.h"

#include <Eigen/Geometry>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <string>

#include "vakhum/io/number_format.h"
#include "vakhum/io/parse_error.h"

namespace vakhum {
namespace {

// The most balls per list: the correspondence graph has low x up nodes.
constexpr std::size_t max_balls = 40;

struct Node {
  std::size_t low, up;
};

// Every maximal clique of at least `least` nodes (Bron-Kerbosch with a pivot).
class Cliques {
 public:
  Cliques(const std::vector<std::vector<char>>& adjacent, std::size_t least) : adjacent_(adjacent), least_(least) {}

  std::vector<std::vector<std::size_t>> all() {
    std::vector<std::size_t> candidates(adjacent_.size());
    for (std::size_t i = 0; i < candidates.size(); ++i) candidates[i] = i;
    std::vector<std::size_t> clique;
    expand(clique, candidates, {});
    return std::move(found_);
  }

 private:
  void expand(std::vector<std::size_t>& clique, std::vector<std::size_t> candidates,
              std::vector<std::size_t> excluded) {
    if (candidates.empty() && excluded.empty()) {
      if (clique.size() >= least_) found_.push_back(clique);
      return;
    }
    if (clique.size() + candidates.size() < least_) return;
    // The pivot: the node of candidates and excluded with the most neighbours among the candidates.
    std::size_t pivot = candidates.empty() ? excluded.front() : candidates.front(), most = 0;
    for (const auto* set : {&candidates, &excluded}) {
      for (const std::size_t u : *set) {
        std::size_t count = 0;
        for (const std::size_t v : candidates) count += adjacent_[u][v] != 0;
        if (count > most) most = count, pivot = u;
      }
    }
    std::vector<std::size_t> branch;
    for (const std::size_t v : candidates) {
      if (adjacent_[pivot][v] == 0) branch.push_back(v);
    }
    for (const std::size_t v : branch) {
      std::vector<std::size_t> next_candidates, next_excluded;
      for (const std::size_t u : candidates) {
        if (adjacent_[v][u] != 0) next_candidates.push_back(u);
      }
      for (const std::size_t u : excluded) {
        if (adjacent_[v][u] != 0) next_excluded.push_back(u);
      }
      clique.push_back(v);
      expand(clique, std::move(next_candidates), std::move(next_excluded));
      clique.pop_back();
      candidates.erase(std::find(candidates.begin(), candidates.end(), v));
      excluded.push_back(v);
    }
  }

  const std::vector<std::vector<char>>& adjacent_;
  std::size_t least_;
  std::vector<std::vector<std::size_t>> found_;
};

struct PairCandidate {
  std::vector<Node> nodes;  // by low index
  FiducialAlignment fit;
};

FiducialAlignment fit_pairs(const std::vector<Eigen::Vector3d>& low, const std::vector<Eigen::Vector3d>& up,
                            const std::vector<Node>& nodes) {
  Eigen::Matrix3Xd from(3, static_cast<Eigen::Index>(nodes.size())), to(3, static_cast<Eigen::Index>(nodes.size()));
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    from.col(static_cast<Eigen::Index>(i)) = low[nodes[i].low];
    to.col(static_cast<Eigen::Index>(i)) = up[nodes[i].up];
  }
  const Eigen::Matrix4d c = Eigen::umeyama(from, to, false);
  FiducialAlignment fit;
  fit.low_to_up.rotation = c.topLeftCorner<3, 3>();
  fit.low_to_up.translation = c.topRightCorner<3, 1>();
  double sum = 0;
  for (const Node& node : nodes) {
    const double residual = (fit.low_to_up(low[node.low]) - up[node.up]).norm();
    fit.pairs.push_back({node.low, node.up, residual});
    sum += residual * residual;
  }
  fit.rms = std::sqrt(sum / static_cast<double>(nodes.size()));
  return fit;
}

double largest_residual(const FiducialAlignment& fit) {
  double largest = 0;
  for (const auto& pair : fit.pairs) largest = std::max(largest, pair.residual);
  return largest;
}

// The largest distance of the points from their principal line, mm.
double distance_from_line(const std::vector<Eigen::Vector3d>& points) {
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const auto& p : points) mean += p;
  mean /= static_cast<double>(points.size());
  Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero();
  for (const auto& p : points) scatter += (p - mean) * (p - mean).transpose();
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(scatter, Eigen::ComputeFullU);
  const Eigen::Vector3d axis = svd.matrixU().col(0);
  double largest = 0;
  for (const auto& p : points) largest = std::max(largest, ((p - mean) - axis * axis.dot(p - mean)).norm());
  return largest;
}

}  // namespace

FiducialAlignment align_fiducials_low_to_up(const std::vector<Fiducial>& low_balls,
                                            const std::vector<Fiducial>& up_balls,
                                            const FiducialMatchOptions& options) {
  std::vector<Eigen::Vector3d> low, up;
  for (const auto& f : low_balls) low.push_back(f.centre);
  for (const auto& f : up_balls) up.push_back(f.centre);
  const auto pairs_text = [&](const std::vector<Node>& nodes) {
    std::string text;
    for (const Node& node : nodes) {
      if (!text.empty()) text += ", ";
      text += "low " + std::to_string(low_balls[node.low].number) + " = up " + std::to_string(up_balls[node.up].number);
    }
    return text;
  };
  const std::string tolerance = format_rounded(options.tolerance, 6) + " mm";
  const std::string needed = "at least 3 balls seen by both datasets, not on one line, are needed";
  if (low.size() < 3 || up.size() < 3) {
    throw InputError("the " + std::string(low.size() < 3 ? "low" : "up") + " dataset has " +
                     std::to_string(std::min(low.size(), up.size())) + " fiducial ball(s); " + needed);
  }
  if (low.size() > max_balls || up.size() > max_balls) {
    throw InputError("more than " + std::to_string(max_balls) +
                     " fiducial balls in one dataset: these are not fiducials");
  }
  // The correspondence graph: node (i, a) for low i = up a; an edge where two agree.
  std::vector<Node> nodes;
  for (std::size_t i = 0; i < low.size(); ++i) {
    for (std::size_t a = 0; a < up.size(); ++a) nodes.push_back({i, a});
  }
  std::vector<std::vector<char>> adjacent(nodes.size(), std::vector<char>(nodes.size(), 0));
  std::size_t agreeing_pairs = 0;
  for (std::size_t m = 0; m < nodes.size(); ++m) {
    for (std::size_t n = m + 1; n < nodes.size(); ++n) {
      const Node &p = nodes[m], &q = nodes[n];
      if (p.low == q.low || p.up == q.up) continue;
      const double low_distance = (low[p.low] - low[q.low]).norm(), up_distance = (up[p.up] - up[q.up]).norm();
      if (std::abs(low_distance - up_distance) <= options.tolerance) {
        adjacent[m][n] = adjacent[n][m] = 1;
        ++agreeing_pairs;
      }
    }
  }
  std::vector<PairCandidate> candidates;
  std::size_t largest_misfit = 0;  // the most balls that agree in distances but fit no rotation
  double misfit_residual = 0;
  for (const auto& clique : Cliques(adjacent, 3).all()) {
    PairCandidate candidate;
    for (const std::size_t n : clique) candidate.nodes.push_back(nodes[n]);
    std::sort(candidate.nodes.begin(), candidate.nodes.end(),
              [](const Node& a, const Node& b) { return a.low < b.low; });
    candidate.fit = fit_pairs(low, up, candidate.nodes);
    // A mirror image keeps every distance but no rotation maps it.
    const double residual = largest_residual(candidate.fit);
    if (residual <= options.tolerance) {
      candidates.push_back(std::move(candidate));
    } else if (clique.size() > largest_misfit) {
      largest_misfit = clique.size();
      misfit_residual = residual;
    }
  }
  const std::size_t best_size =
      candidates.empty()
          ? 0
          : std::max_element(candidates.begin(), candidates.end(), [](const PairCandidate& a, const PairCandidate& b) {
              return a.nodes.size() < b.nodes.size();
            })->nodes.size();
  if (largest_misfit > best_size) {
    throw InputError(std::to_string(largest_misfit) + " balls agree in their distances (within " + tolerance +
                     "), but no rotation and translation maps them onto each other (a ball " +
                     format_rounded(misfit_residual, 3) + " mm off): one list is a mirror image of the other, or " +
                     "the match is wrong; " + needed);
  }
  if (candidates.empty()) {
    throw InputError(std::string(agreeing_pairs == 0
                                     ? "no two balls of one dataset are as far apart as two of the other"
                                     : "no 3 balls of one dataset are placed as 3 of the other") +
                     " (within " + tolerance + "); " + needed);
  }
  std::sort(candidates.begin(), candidates.end(), [](const PairCandidate& a, const PairCandidate& b) {
    return a.nodes.size() != b.nodes.size() ? a.nodes.size() > b.nodes.size() : a.fit.rms < b.fit.rms;
  });
  const PairCandidate& best = candidates.front();
  std::vector<Eigen::Vector3d> matched;
  for (const Node& node : best.nodes) matched.push_back(low[node.low]);
  const double off_line = distance_from_line(matched);
  if (off_line <= options.tolerance) {
    throw InputError(std::to_string(best.nodes.size()) + " balls match (" + pairs_text(best.nodes) +
                     "), but they lie on one line (all within " + format_rounded(off_line, 3) +
                     " mm of it): the rotation about it is unknown; " + needed);
  }
  if (candidates.size() > 1 && candidates[1].nodes.size() == best.nodes.size()) {
    throw InputError(
        "the balls match in more than one way, each within " + tolerance + ": " + pairs_text(best.nodes) + " (RMS " +
        format_rounded(best.fit.rms, 3) + " mm), or " + pairs_text(candidates[1].nodes) + " (RMS " +
        format_rounded(candidates[1].fit.rms, 3) +
        " mm); the layout is symmetric: a ball more, off the symmetry, or fewer balls in one list, decides");
  }
  FiducialAlignment result = best.fit;
  std::vector<char> low_used(low.size(), 0), up_used(up.size(), 0);
  for (const auto& pair : result.pairs) low_used[pair.low] = up_used[pair.up] = 1;
  for (std::size_t i = 0; i < low.size(); ++i) {
    if (low_used[i] == 0) result.unmatched_low.push_back(i);
  }
  for (std::size_t a = 0; a < up.size(); ++a) {
    if (up_used[a] == 0) result.unmatched_up.push_back(a);
  }
  return result;
}

}  // namespace vakhum
