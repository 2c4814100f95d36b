#pragma once
// Parameter-block layout of the G2 blending spline (paper section 3.4).
//
// The blend is a clamped cubic with n >= 5 control points Q_0..Q_{n-1}. The
// linear end conditions are built into the parametrisation, so they hold
// exactly whatever the solver does:
//   Q_0     = S                 (block kStart, 3-D, held constant: position)
//   Q_1     = S + a T_s         (block kStartLength, scalar a > 0: tangent line)
//   Q_j     = X_{j-2}           (interior blocks, 3-D each, j = 2..n-3)
//   Q_{n-2} = E - b T_e         (block kEndLength, scalar b > 0)
//   Q_{n-1} = E                 (block kEnd, 3-D, held constant)
// T_s and T_e are the unit tangents (direction of travel) of the neighbours at
// the blend ends. A functional sum_j w_j Q_j that is linear in the control
// points (a curve point, a derivative) is then linear in the blocks:
//   S: (w_0 + w_1) I,  a: w_1 T_s,  X_k: w_{k+2} I,  b: -w_{n-2} T_e,
//   E: (w_{n-2} + w_{n-1}) I.

#include <Eigen/Core>
#include <vector>

#include "geometry/bspline_curve.h"

namespace tpfit {

constexpr int kBlendMinControlPoints = 5;  // two spans: one free interior point

// Block values of one blend, in the order of BlendControlLayout blocks.
struct BlendBlocks {
  Eigen::Vector3d start = Eigen::Vector3d::Zero();  // mm
  double start_length_mm = 0.0;                     // a
  std::vector<Eigen::Vector3d> interior;            // mm, n-4 points
  double end_length_mm = 0.0;                       // b
  Eigen::Vector3d end = Eigen::Vector3d::Zero();    // mm
};

// The 3 x dim(block) matrix with which one block enters a linear functional.
struct BlendBlockTerm {
  int block = 0;  // BlendControlLayout block index
  int size = 3;   // 1 or 3
  Eigen::Matrix3d matrix = Eigen::Matrix3d::Zero();  // only the first `size` columns used
};

class BlendControlLayout {
 public:
  BlendControlLayout(int num_control_points, const Eigen::Vector3d& start_tangent,
                     const Eigen::Vector3d& end_tangent)
      : n_(num_control_points), start_tangent_(start_tangent), end_tangent_(end_tangent) {}

  int NumControlPoints() const { return n_; }
  int NumInterior() const { return n_ - 4; }
  int NumBlocks() const { return n_; }  // S, a, n-4 interior, b, E
  static int StartBlock() { return 0; }
  static int StartLengthBlock() { return 1; }
  int InteriorBlock(int k) const { return 2 + k; }
  int EndLengthBlock() const { return n_ - 2; }
  int EndBlock() const { return n_ - 1; }
  int BlockSize(int block) const {
    return (block == StartLengthBlock() || block == EndLengthBlock()) ? 1 : 3;
  }

  // Terms of sum_j weights[j] Q_j for the control points first..first+count-1
  // (a span's support); weights has n entries, the others are ignored. Blocks
  // appear once each, in increasing block order.
  std::vector<BlendBlockTerm> Terms(const std::vector<double>& weights, int first,
                                    int count) const {
    std::vector<BlendBlockTerm> terms;
    auto add = [&](int block, const Eigen::Matrix3d& m) {
      if (!terms.empty() && terms.back().block == block) {
        terms.back().matrix += m;
        return;
      }
      BlendBlockTerm t;
      t.block = block;
      t.size = BlockSize(block);
      t.matrix = m;
      terms.push_back(t);
    };
    for (int j = first; j < first + count; ++j) {
      const double w = weights[j];
      Eigen::Matrix3d column = Eigen::Matrix3d::Zero();
      if (j == 0) {
        add(StartBlock(), w * Eigen::Matrix3d::Identity());
      } else if (j == 1) {
        add(StartBlock(), w * Eigen::Matrix3d::Identity());
        column.col(0) = w * start_tangent_;
        add(StartLengthBlock(), column);
      } else if (j == n_ - 2) {
        column.col(0) = -w * end_tangent_;
        add(EndLengthBlock(), column);
        add(EndBlock(), w * Eigen::Matrix3d::Identity());
      } else if (j == n_ - 1) {
        add(EndBlock(), w * Eigen::Matrix3d::Identity());
      } else {
        add(InteriorBlock(j - 2), w * Eigen::Matrix3d::Identity());
      }
    }
    return terms;
  }

  // The control points the blocks stand for.
  std::vector<Eigen::Vector3d> ControlPoints(const BlendBlocks& b) const {
    std::vector<Eigen::Vector3d> q(n_);
    q[0] = b.start;
    q[1] = b.start + b.start_length_mm * start_tangent_;
    for (int k = 0; k < NumInterior(); ++k) q[2 + k] = b.interior[k];
    q[n_ - 2] = b.end - b.end_length_mm * end_tangent_;
    q[n_ - 1] = b.end;
    return q;
  }

 private:
  const int n_;
  const Eigen::Vector3d start_tangent_;
  const Eigen::Vector3d end_tangent_;
};

}  // namespace tpfit
