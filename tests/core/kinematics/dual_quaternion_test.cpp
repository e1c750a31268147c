#include "core/kinematics/dual_quaternion.h"

#include <gtest/gtest.h>

#include <random>

#include "core/common/angles.h"

namespace needlesteer {
namespace {

Eigen::Quaterniond randomRotation(std::mt19937_64& rng) {
    std::normal_distribution<double> n(0.0, 1.0);
    return Eigen::Quaterniond(n(rng), n(rng), n(rng), n(rng)).normalized();
}

Eigen::Vector3d randomVector(std::mt19937_64& rng) {
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    return {u(rng), u(rng), u(rng)};
}

TEST(DualQuaternion, TranslationAndRotationPartsOfEquationFour) {
    // A quarter turn about z, then 1 m along x: D = (1/2) t r.
    const Eigen::Quaterniond r(Eigen::AngleAxisd(kPi / 2.0, Eigen::Vector3d::UnitZ()));
    const Eigen::Vector3d t(1.0, 0.0, 0.0);
    const DualQuaternion x = DualQuaternion::fromRotationTranslation(r, t);
    const double c = std::sqrt(0.5);
    // t r = (0, 1, 0, 0)(c, 0, 0, c) = (0, c, -c, 0); half of it:
    EXPECT_NEAR(x.D().w(), 0.0, 1e-15);
    EXPECT_NEAR(x.D().x(), 0.5 * c, 1e-15);
    EXPECT_NEAR(x.D().y(), -0.5 * c, 1e-15);
    EXPECT_NEAR(x.D().z(), 0.0, 1e-15);
    EXPECT_TRUE(x.translation().isApprox(t, 1e-15));
    EXPECT_TRUE(x.isUnit());
    // The point (1, 0, 0) turns to (0, 1, 0) and moves to (1, 1, 0).
    EXPECT_TRUE(x.transformPoint(Eigen::Vector3d(1, 0, 0)).isApprox(Eigen::Vector3d(1, 1, 0)));
}

TEST(DualQuaternion, ProductComposesLikeHomogeneousTransforms) {
    std::mt19937_64 rng(7);
    for (int trial = 0; trial < 50; ++trial) {
        const DualQuaternion a =
            DualQuaternion::fromRotationTranslation(randomRotation(rng), randomVector(rng));
        const DualQuaternion b =
            DualQuaternion::fromRotationTranslation(randomRotation(rng), randomVector(rng));
        const Eigen::Isometry3d expected = a.toTransform() * b.toTransform();
        const Eigen::Isometry3d got = (a * b).toTransform();
        EXPECT_TRUE(got.matrix().isApprox(expected.matrix(), 1e-12));
        EXPECT_TRUE((a * b).isUnit(1e-12));
    }
}

TEST(DualQuaternion, ConjugateIsTheInverseOfAUnitDualQuaternion) {
    std::mt19937_64 rng(8);
    const DualQuaternion x =
        DualQuaternion::fromRotationTranslation(randomRotation(rng), randomVector(rng));
    const Vector8d one = (x * x.conj()).vec8();
    Vector8d identity = Vector8d::Zero();
    identity(0) = 1.0;
    EXPECT_LT((one - identity).norm(), 1e-14);
    EXPECT_LT((x.conj() * x).vec8().tail<7>().norm(), 1e-14);
    EXPECT_TRUE(
        x.conj().toTransform().matrix().isApprox(x.toTransform().inverse().matrix(), 1e-12));
}

TEST(DualQuaternion, RoundTripsThroughHomogeneousTransforms) {
    std::mt19937_64 rng(9);
    for (int trial = 0; trial < 20; ++trial) {
        Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
        t.linear() = randomRotation(rng).toRotationMatrix();
        t.translation() = randomVector(rng);
        const DualQuaternion x = DualQuaternion::fromTransform(t);
        EXPECT_TRUE(x.isUnit(1e-12));
        EXPECT_TRUE(x.toTransform().matrix().isApprox(t.matrix(), 1e-12));
        EXPECT_TRUE(DualQuaternion::fromVec8(x.vec8()).vec8().isApprox(x.vec8()));
    }
}

TEST(DualQuaternion, NormDetectsAndNormalizedRepairsNonUnitValues) {
    std::mt19937_64 rng(10);
    const DualQuaternion x =
        DualQuaternion::fromRotationTranslation(randomRotation(rng), randomVector(rng));
    const DualQuaternion scaled = x * 2.0;
    EXPECT_NEAR(scaled.norm().primary, 2.0, 1e-14);
    EXPECT_FALSE(scaled.isUnit());
    Vector8d drifted = x.vec8();
    drifted(4) += 1e-3;  // dual part no longer orthogonal to the primary part
    const DualQuaternion d = DualQuaternion::fromVec8(drifted);
    EXPECT_GT(std::abs(d.norm().dual), 1e-4);
    EXPECT_TRUE(scaled.normalized().isUnit(1e-14));
    EXPECT_TRUE(d.normalized().isUnit(1e-14));
    EXPECT_TRUE(scaled.normalized().vec8().isApprox(x.vec8(), 1e-14));
}

TEST(DualQuaternion, HamiltonOperatorsTurnProductsIntoMatrixProducts) {
    std::mt19937_64 rng(11);
    const DualQuaternion a =
        DualQuaternion::fromRotationTranslation(randomRotation(rng), randomVector(rng));
    const DualQuaternion b =
        DualQuaternion::fromRotationTranslation(randomRotation(rng), randomVector(rng));
    const Vector8d ab = (a * b).vec8();
    EXPECT_TRUE((hamiPlus8(a) * b.vec8()).isApprox(ab, 1e-14));
    EXPECT_TRUE((hamiMinus8(b) * a.vec8()).isApprox(ab, 1e-14));
    EXPECT_TRUE((hamiPlus4(a.P()) * vec4(b.P())).isApprox(vec4(a.P() * b.P()), 1e-14));
    EXPECT_TRUE((hamiMinus4(b.P()) * vec4(a.P())).isApprox(vec4(a.P() * b.P()), 1e-14));
}

TEST(DualQuaternion, SumAndScalingAreComponentWise) {
    const DualQuaternion a = DualQuaternion::fromTranslation({1.0, 2.0, 3.0});
    const DualQuaternion b = DualQuaternion::fromTranslation({-1.0, 0.0, 1.0});
    const Vector8d sum = (a + b).vec8();
    const Vector8d expected = a.vec8() + b.vec8();
    EXPECT_TRUE(sum.isApprox(expected));
    EXPECT_TRUE(((a - b) + b).vec8().isApprox(a.vec8()));
    EXPECT_TRUE((0.5 * a).vec8().isApprox(0.5 * a.vec8()));
}

}  // namespace
}  // namespace needlesteer
