#pragma once
// Joint-space sampling shared by the scenario generator, the home search and the audit:
// one definition of a joint's finite range, of a platform-independent uniform number, and of
// a draw around a configuration, so that every seeded sequence means the same everywhere.
#include <Eigen/Core>
#include <random>

#include "sphereguard/kinematics/chain.h"

namespace sg::sim {

// A joint with a finite, non-empty range (not continuous).
bool hasFiniteRange(const kin::ChainJoint& joint);

// Half-open unit interval from 53 random bits: the same numbers on every platform, unlike
// std::uniform_real_distribution.
inline double unitUniform(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

// Joint positions clamped into the chain's limits.
Eigen::VectorXd clampToLimits(const kin::Chain& chain, Eigen::VectorXd q);

// The middle of each joint's range (0 for a joint without a finite one).
Eigen::VectorXd middleOfRanges(const kin::Chain& chain);

// center + u·spread·(half the range) per joint, u uniform in [−1, 1) (half range π for a
// joint without a finite one), clamped into the limits; draws one number per joint.
Eigen::VectorXd drawAround(const kin::Chain& chain, const Eigen::VectorXd& center, double spread, std::mt19937_64& rng);

}  // namespace sg::sim
