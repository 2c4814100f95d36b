#pragma once
// G2 blending across every soft break of one hard-break span (paper 3.4):
// each joint between two fitted cubic pieces is replaced by a blending cubic
// (solvers/blend_joint.h) and the neighbours are trimmed to it. Joints next to
// a polyline piece, and joints whose blend fails, stay as they are; they are
// counted and noted, never hidden. A failed blend leaves two cubics sharing
// the soft-break tangent (a G1 joint). Next to a polyline the span method
// has already made the cubic leave along the polyline's move
// (span.tangent_to_polyline, a G1 joint); the paper method has not, and its
// joint there is a kink.

#include <Eigen/Core>
#include <cstddef>
#include <string>
#include <vector>

#include "pipeline/fit_pipeline_options.h"
#include "pipeline/run_fit.h"

namespace tpfit {

// `pieces` are the span's pieces in order (each covering original point
// indices first_point..last_point, adjacent pieces sharing the joint);
// `reduced_points` / `reduced_indices` are the run's reduced points and their
// original indices. Rewrites `pieces` with blends inserted.
void BlendSoftBreaks(const FitPipelineOptions& options,
                     const std::vector<Eigen::Vector3d>& reduced_points,
                     const std::vector<std::size_t>& reduced_indices,
                     std::vector<FittedPiece>* pieces, RunFitStats* stats,
                     std::vector<std::string>* notes);

}  // namespace tpfit
