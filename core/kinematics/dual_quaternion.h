#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

// Unit dual quaternions for rigid transformations, as the paper writes them in (4):
// x = r + eps (1/2) t r, with r the rotation quaternion and t the translation as a pure
// quaternion. The interface reads like DQ Robotics (P(), D(), conj(), *, +, vec8()) but is
// built on fixed-size Eigen types: nothing here allocates, so it runs in the 1 kHz loop.
//
// Coefficient order of vec8() (and of every pose Jacobian row): [w x y z | w' x' y' z'],
// primary then dual part, scalar first -- the paper's q_1..q_8. (Eigen's own coeffs() are
// x y z w; never mix the two.)
namespace needlesteer {

using Vector8d = Eigen::Matrix<double, 8, 1>;
using Matrix8d = Eigen::Matrix<double, 8, 8>;

class DualQuaternion {
  public:
    // The identity transformation 1 + eps 0.
    DualQuaternion() : primary_(1.0, 0.0, 0.0, 0.0), dual_(0.0, 0.0, 0.0, 0.0) {}
    DualQuaternion(const Eigen::Quaterniond& primary, const Eigen::Quaterniond& dual)
        : primary_(primary), dual_(dual) {}

    static DualQuaternion identity() { return DualQuaternion(); }
    // r + eps 0: a rotation about the origin.
    static DualQuaternion fromRotation(const Eigen::Quaterniond& r);
    // 1 + eps t/2: a pure translation.
    static DualQuaternion fromTranslation(const Eigen::Vector3d& t);
    // (4): r + eps (1/2) t r -- rotate by r, then translate by t (both in the parent frame).
    static DualQuaternion fromRotationTranslation(const Eigen::Quaterniond& r,
                                                  const Eigen::Vector3d& t);
    static DualQuaternion fromTransform(const Eigen::Isometry3d& transform);
    static DualQuaternion fromVec8(const Vector8d& v);

    // Primary (rotation) and dual parts, as DQ Robotics names them.
    const Eigen::Quaterniond& P() const { return primary_; }
    const Eigen::Quaterniond& D() const { return dual_; }

    // The rotation r (the primary part) and the translation t = 2 D P* of a unit dual
    // quaternion.
    const Eigen::Quaterniond& rotation() const { return primary_; }
    Eigen::Vector3d translation() const;

    // Conjugate x* = P* + eps D*; for a unit dual quaternion it is the inverse transformation.
    DualQuaternion conj() const;

    // Dual-number norm ||x|| = sqrt(x* x) = |P| + eps (P . D) / |P|. A unit dual quaternion
    // has norm 1 + eps 0: |P| = 1 and P is orthogonal to D (as 4-vectors).
    struct Norm {
        double primary = 0.0;
        double dual = 0.0;
    };
    Norm norm() const;
    bool isUnit(double tolerance = 1e-9) const;
    // The nearest unit dual quaternion: P normalised, D made orthogonal to P and scaled.
    DualQuaternion normalized() const;

    Eigen::Isometry3d toTransform() const;
    Vector8d vec8() const;

    // Applies the transformation to a point (in the child frame, returned in the parent).
    Eigen::Vector3d transformPoint(const Eigen::Vector3d& p) const;

    // (a + eps a')(b + eps b') = ab + eps (a b' + a' b), since eps^2 = 0. Inline: the chain
    // products of the kinematics are most of their cost.
    DualQuaternion operator*(const DualQuaternion& other) const {
        Eigen::Quaterniond dual = primary_ * other.dual_;
        dual.coeffs() += (dual_ * other.primary_).coeffs();
        return DualQuaternion(primary_ * other.primary_, dual);
    }
    DualQuaternion operator+(const DualQuaternion& other) const;
    DualQuaternion operator-(const DualQuaternion& other) const;
    DualQuaternion operator*(double s) const;

  private:
    Eigen::Quaterniond primary_;
    Eigen::Quaterniond dual_;
};

inline DualQuaternion operator*(double s, const DualQuaternion& x) {
    return x * s;
}

// Quaternion helpers in the [w x y z] order of vec8().
Eigen::Vector4d vec4(const Eigen::Quaterniond& q);
Eigen::Quaterniond quaternionFromVec4(const Eigen::Vector4d& v);

// Hamilton operators: vec4(a * b) = hamiPlus4(a) vec4(b) = hamiMinus4(b) vec4(a), and the
// dual-quaternion versions for vec8. They turn products into matrix products, which is how
// the pose Jacobian of a product is written.
Eigen::Matrix4d hamiPlus4(const Eigen::Quaterniond& a);
Eigen::Matrix4d hamiMinus4(const Eigen::Quaterniond& b);
Matrix8d hamiPlus8(const DualQuaternion& a);
Matrix8d hamiMinus8(const DualQuaternion& b);

}  // namespace needlesteer
