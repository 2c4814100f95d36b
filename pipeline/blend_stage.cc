#include "pipeline/blend_stage.h"

#include <algorithm>

#include "solvers/blend_joint.h"

namespace tpfit {
namespace {

// Position in the reduced points of an original point index that is kept.
std::size_t ReducedPosition(const std::vector<std::size_t>& reduced_indices,
                            std::size_t original) {
  return std::lower_bound(reduced_indices.begin(), reduced_indices.end(), original) -
         reduced_indices.begin();
}

std::vector<Eigen::Vector3d> PointsOf(const FittedPiece& piece,
                                      const std::vector<Eigen::Vector3d>& reduced_points,
                                      const std::vector<std::size_t>& reduced_indices) {
  const std::size_t a = ReducedPosition(reduced_indices, piece.first_point);
  const std::size_t b = ReducedPosition(reduced_indices, piece.last_point);
  return std::vector<Eigen::Vector3d>(reduced_points.begin() + a, reduced_points.begin() + b + 1);
}

bool Blendable(const FittedPiece& p) {
  return p.kind == FittedPiece::Kind::kSubsection && p.curve.degree == 3;
}

}  // namespace

void BlendSoftBreaks(const FitPipelineOptions& options,
                     const std::vector<Eigen::Vector3d>& reduced_points,
                     const std::vector<std::size_t>& reduced_indices,
                     std::vector<FittedPiece>* pieces, RunFitStats* stats,
                     std::vector<std::string>* notes) {
  if (pieces->size() < 2) return;
  std::vector<FittedPiece> out;
  FittedPiece current = (*pieces)[0];
  for (std::size_t j = 0; j + 1 < pieces->size(); ++j) {
    FittedPiece next = (*pieces)[j + 1];
    if (!Blendable(current) || !Blendable(next)) {
      ++stats->blend_failures;
      out.push_back(std::move(current));
      current = std::move(next);
      continue;
    }
    BlendJointInput input;
    input.left = current.curve;
    input.right = next.curve;
    input.left_points = PointsOf(current, reduced_points, reduced_indices);
    input.right_points = PointsOf(next, reduced_points, reduced_indices);
    input.tolerance_mm = options.FitToleranceMm();
    const BlendResult blend = BlendJoint(options.blend, input);
    stats->blend_rejected_path += blend.band_rejections;
    if (!blend.usable) {
      ++stats->blend_failures;
      notes->push_back("soft break at point " + std::to_string(current.last_point) +
                       " left G1 (blend failed: " + blend.message + ")");
      out.push_back(std::move(current));
      current = std::move(next);
      continue;
    }
    ++stats->blends;
    for (const G2Defect& d : {blend.start_defect, blend.end_defect}) {
      stats->max_g2_position_gap_mm = std::max(stats->max_g2_position_gap_mm, d.position_gap_mm);
      stats->max_g2_tangent_angle_rad =
          std::max(stats->max_g2_tangent_angle_rad, d.tangent_angle_rad);
      stats->max_g2_curvature_relative =
          std::max(stats->max_g2_curvature_relative, d.curvature_relative);
    }
    const std::size_t joint = current.last_point;
    current.curve = blend.left_trimmed;
    out.push_back(std::move(current));
    FittedPiece b;
    b.kind = FittedPiece::Kind::kBlend;
    b.curve = blend.blend;
    b.feed_mm_per_min = next.feed_mm_per_min;
    b.first_point = joint;
    b.last_point = joint;
    out.push_back(std::move(b));
    next.curve = blend.right_trimmed;
    current = std::move(next);
  }
  out.push_back(std::move(current));
  *pieces = std::move(out);
}

}  // namespace tpfit
