// SE3 / SO3 (include/uno/se3.hpp) against independent references: a
// truncated power series of the matrix exponential and Eigen's AngleAxis.
#include <cmath>
#include <numbers>
#include <vector>

#include <gtest/gtest.h>

#include "core/prng.hpp"
#include "uno/se3.hpp"
#include "support/random_draws.hpp"

namespace uno {
namespace {

constexpr std::uint64_t kSeed = 7;
constexpr int kRandomTrials = 200;
constexpr double kPi = std::numbers::pi;

// exp of a square matrix by scaling and squaring of its Taylor series,
// a reference that shares no formula with the closed forms under test.
Mat4 matrix_exp(const Mat4& A) {
  int squarings = 0;
  double norm = A.norm();
  while (norm > 0.25) {
    norm *= 0.5;
    ++squarings;
  }
  const Mat4 B = A / std::ldexp(1.0, squarings);
  Mat4 sum = Mat4::Identity();
  Mat4 term = Mat4::Identity();
  constexpr int kTerms = 25;
  for (int k = 1; k <= kTerms; ++k) {
    term = term * B / k;
    sum += term;
  }
  for (int i = 0; i < squarings; ++i) sum = sum * sum;
  return sum;
}

Mat4 twist_hat(const Vec6& xi) {
  Mat4 m = Mat4::Zero();
  m.topLeftCorner<3, 3>() = hat(xi.tail<3>());
  m.topRightCorner<3, 1>() = xi.head<3>();
  return m;
}

Vec3 random_unit(Prng& prng) {
  while (true) {
    const Vec3 v = test::uniform_vec3(prng, -1.0, 1.0);
    if (v.norm() > 0.1 && v.norm() < 1.0) return v.normalized();
  }
}

SE3 random_pose(Prng& prng) {
  Vec6 xi;
  xi.head<3>() = 5.0 * random_unit(prng);
  const double angle_rad = kPi * prng.uniform01();
  xi.tail<3>() = angle_rad * random_unit(prng);
  return SE3::exp(xi);
}

// Angles from tiny (Taylor branch) through the branch switch to near pi.
const std::vector<double> kAnglesRad = {0.0,  1e-9, 1e-7, 9.9e-7, 1.01e-6, 1e-5, 1e-3,
                                        0.3,  1.0,  2.0,  3.0,    kPi - 1e-6, kPi};

bool is_rotation(const Mat3& R, double tol) {
  return (R.transpose() * R - Mat3::Identity()).norm() < tol && std::abs(R.determinant() - 1.0) < tol;
}

TEST(So3, HatIsTheCrossProduct) {
  const Vec3 a(0.3, -1.2, 2.5);
  const Vec3 b(-0.7, 0.4, 1.1);
  EXPECT_LT((hat(a) * b - a.cross(b)).norm(), 1e-15);
  EXPECT_EQ(hat(a) + hat(a).transpose(), Mat3::Zero());
}

TEST(So3, ExpMatchesAngleAxisAtSmallAndLargeAngles) {
  const Vec3 axis = Vec3(0.3, -0.5, 0.8).normalized();
  for (double angle : kAnglesRad) {
    const Mat3 R = so3_exp(angle * axis);
    const Mat3 R_ref = Eigen::AngleAxisd(angle, axis).toRotationMatrix();
    EXPECT_LT((R - R_ref).norm(), 1e-15) << "angle " << angle;
    EXPECT_TRUE(is_rotation(R, 1e-15)) << "angle " << angle;
  }
  // A full turn is the identity.
  EXPECT_LT((so3_exp(2.0 * kPi * axis) - Mat3::Identity()).norm(), 1e-14);
}

TEST(So3, LogInvertsExpAtSmallAndLargeAngles) {
  const Vec3 axis = Vec3(-0.2, 0.9, 0.4).normalized();
  for (double angle : kAnglesRad) {
    const Vec3 phi = angle * axis;
    const Vec3 phi_back = so3_log(so3_exp(phi));
    if (angle == kPi) {
      // At pi, phi and -phi are the same rotation.
      EXPECT_LT(std::min((phi_back - phi).norm(), (phi_back + phi).norm()), 1e-14);
      continue;
    }
    // Relative to the angle: tiny rotations keep their digits too.
    EXPECT_LE((phi_back - phi).norm(), 1e-14 * angle) << "angle " << angle;
  }
}

TEST(So3, LogOfRandomRotationsStaysInTheBall) {
  Prng prng(kSeed);
  for (int i = 0; i < kRandomTrials; ++i) {
    const double angle_rad = kPi * prng.uniform01();
    const Vec3 phi = angle_rad * random_unit(prng);
    const Vec3 phi_back = so3_log(so3_exp(phi));
    EXPECT_LE(phi_back.norm(), kPi + 1e-15);
    EXPECT_LT((phi_back - phi).norm(), 1e-9);
  }
}

TEST(So3, RotationAngleIsAccurateAtEveryAngle) {
  const Vec3 axis = Vec3(0.6, 0.0, -0.8);
  for (double angle : kAnglesRad) {
    const double measured = rotation_angle_rad(so3_exp(angle * axis));
    EXPECT_NEAR(measured, angle, 1e-15 + 1e-14 * angle) << "angle " << angle;
  }
  // Symmetric in the direction of rotation, and a relative angle is the
  // angle of R_a^T R_b.
  EXPECT_NEAR(rotation_angle_rad(so3_exp(-0.4 * axis)), 0.4, 1e-15);
  const Mat3 R_a = so3_exp(Vec3(0.1, 0.2, 0.3));
  const Mat3 R_b = R_a * so3_exp(0.05 * axis);
  EXPECT_NEAR(rotation_angle_rad(R_a.transpose() * R_b), 0.05, 1e-15);
}

TEST(Se3, ExpMatchesTheMatrixExponential) {
  Prng prng(kSeed);
  for (double angle : kAnglesRad) {
    Vec6 xi;
    xi.head<3>() = Vec3(1.5, -0.4, 2.0);
    xi.tail<3>() = angle * random_unit(prng);
    const Mat4 T = SE3::exp(xi).matrix();
    const Mat4 T_ref = matrix_exp(twist_hat(xi));
    EXPECT_LT((T - T_ref).norm(), 1e-13) << "angle " << angle << "\n" << T << "\nvs\n" << T_ref;
  }
}

TEST(Se3, ExpDerivativeAtZeroIsTheTwist) {
  Vec6 xi;
  xi << 0.3, -0.2, 0.9, 0.05, -0.4, 0.25;
  constexpr double kStep = 1e-6;
  const Mat4 derivative = (SE3::exp(kStep * xi).matrix() - SE3::exp(-kStep * xi).matrix()) / (2.0 * kStep);
  EXPECT_LT((derivative - twist_hat(xi)).norm(), 1e-9);
}

TEST(Se3, ExpIsAOneParameterGroup) {
  // exp(s xi) exp(t xi) = exp((s + t) xi): checks rotation and the V matrix
  // together, at angles where the Taylor and closed-form branches meet.
  Vec6 xi;
  xi << 0.7, 0.1, -0.3, 0.2, 0.5, -0.1;
  for (double s : {1e-7, 0.5, 2.0}) {
    const SE3 product = SE3::exp(s * xi) * SE3::exp(0.3 * xi);
    const SE3 direct = SE3::exp((s + 0.3) * xi);
    EXPECT_LT((product.matrix() - direct.matrix()).norm(), 1e-14) << "s " << s;
  }
}

TEST(Se3, InverseUndoesTheTransform) {
  Prng prng(kSeed);
  for (int i = 0; i < kRandomTrials; ++i) {
    const SE3 T_a_b = random_pose(prng);
    EXPECT_LT(((T_a_b * T_a_b.inverse()).matrix() - Mat4::Identity()).norm(), 1e-14);
    EXPECT_LT(((T_a_b.inverse() * T_a_b).matrix() - Mat4::Identity()).norm(), 1e-14);
    EXPECT_LT((T_a_b.inverse().matrix() - T_a_b.matrix().inverse()).norm(), 1e-13);
    const Vec3 p_b(1.0, -2.0, 3.5);
    EXPECT_LT((T_a_b.inverse() * (T_a_b * p_b) - p_b).norm(), 1e-14);
  }
}

TEST(Se3, CompositionIsAssociativeAndMatchesMatrices) {
  Prng prng(kSeed);
  for (int i = 0; i < kRandomTrials; ++i) {
    const SE3 T_a_b = random_pose(prng);
    const SE3 T_b_c = random_pose(prng);
    const SE3 T_c_d = random_pose(prng);
    EXPECT_LT((((T_a_b * T_b_c) * T_c_d).matrix() - (T_a_b * (T_b_c * T_c_d)).matrix()).norm(), 1e-13);
    EXPECT_LT(((T_a_b * T_b_c).matrix() - T_a_b.matrix() * T_b_c.matrix()).norm(), 1e-13);
    // Acting on a point: p_a = T_a_b * (T_b_c * p_c).
    const Vec3 p_c(0.4, 0.5, -0.6);
    EXPECT_LT(((T_a_b * T_b_c) * p_c - T_a_b * (T_b_c * p_c)).norm(), 1e-13);
    const Eigen::Vector4d p_h = T_a_b.matrix() * Eigen::Vector4d(p_c.x(), p_c.y(), p_c.z(), 1.0);
    EXPECT_LT((p_h.head<3>() - T_a_b * p_c).norm(), 1e-13);
  }
}

TEST(Se3, QuaternionConversionsRoundTrip) {
  Prng prng(kSeed);
  for (int i = 0; i < kRandomTrials; ++i) {
    const SE3 T = random_pose(prng);
    const Quat q = T.quaternion();
    EXPECT_NEAR(q.norm(), 1.0, 1e-15);
    const SE3 T_back(q, T.translation());
    EXPECT_LT((T_back.matrix() - T.matrix()).norm(), 1e-14);
    // q and -q are the same rotation.
    const SE3 T_negated(Quat(-q.w(), -q.x(), -q.y(), -q.z()), T.translation());
    EXPECT_LT((T_negated.rotation() - T.rotation()).norm(), 1e-14);
  }
}

TEST(Se3, QuaternionConstructorNormalises) {
  // A quaternion as read from a text file is rarely exactly unit.
  const Quat q_unnormalised(2.0, 0.2, -0.4, 0.6);
  const SE3 T(q_unnormalised, Vec3(1.0, 2.0, 3.0));
  EXPECT_TRUE(is_rotation(T.rotation(), 1e-15));
  EXPECT_LT((T.rotation() - q_unnormalised.normalized().toRotationMatrix()).norm(), 1e-15);
}

TEST(Se3, NormalizeRestoresAProperRotation) {
  SE3 T = SE3::exp((Vec6() << 0.1, 0.2, 0.3, 0.4, -0.5, 0.6).finished());
  const Mat3 R_before = T.rotation();
  T.rotation() += 1e-6 * Mat3::Ones();
  ASSERT_FALSE(is_rotation(T.rotation(), 1e-8));
  T.normalize();
  EXPECT_TRUE(is_rotation(T.rotation(), 1e-15));
  EXPECT_LT((T.rotation() - R_before).norm(), 1e-5);
}

TEST(Se3, IdentityAndAccessors) {
  const SE3 I = SE3::identity();
  EXPECT_EQ(I.matrix(), Mat4::Identity());
  const SE3 T(so3_exp(Vec3(0.0, 0.0, kPi / 2)), Vec3(1.0, 2.0, 3.0));
  // p_a = R p_b + t: the x axis of b is the y axis of a.
  EXPECT_LT((T * Vec3(1.0, 0.0, 0.0) - Vec3(1.0, 3.0, 3.0)).norm(), 1e-15);
  EXPECT_EQ(T.translation(), Vec3(1.0, 2.0, 3.0));
}

}  // namespace
}  // namespace uno
