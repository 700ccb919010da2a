// Small linear-algebra vocabulary over Eigen. Positions are stored column-wise: column j is
// particle j, so a Positions block maps onto a flat 2N vector for the minimiser.
#pragma once

#include <Eigen/Core>
#include <cmath>

namespace jam {

using Vec2 = Eigen::Vector2d;
using Mat2 = Eigen::Matrix2d;
using Positions = Eigen::Matrix2Xd;
using Images = Eigen::Matrix2Xi;
using VecX = Eigen::VectorXd;

constexpr double kPi = 3.14159265358979323846;

inline bool all_finite(const Eigen::Ref<const Eigen::MatrixXd>& m) { return m.allFinite(); }

}  // namespace jam
