#include "core/kinematics/dual_quaternion.h"

#include <cmath>

namespace needlesteer {
namespace {

Eigen::Quaterniond addQ(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b) {
    Eigen::Quaterniond q;
    q.coeffs() = a.coeffs() + b.coeffs();
    return q;
}

Eigen::Quaterniond subQ(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b) {
    Eigen::Quaterniond q;
    q.coeffs() = a.coeffs() - b.coeffs();
    return q;
}

Eigen::Quaterniond scaleQ(const Eigen::Quaterniond& a, double s) {
    Eigen::Quaterniond q;
    q.coeffs() = a.coeffs() * s;
    return q;
}

Eigen::Quaterniond pure(const Eigen::Vector3d& v) {
    return Eigen::Quaterniond(0.0, v.x(), v.y(), v.z());
}

}  // namespace

DualQuaternion DualQuaternion::fromRotation(const Eigen::Quaterniond& r) {
    return DualQuaternion(r, Eigen::Quaterniond(0.0, 0.0, 0.0, 0.0));
}

DualQuaternion DualQuaternion::fromTranslation(const Eigen::Vector3d& t) {
    return DualQuaternion(Eigen::Quaterniond::Identity(), pure(0.5 * t));
}

DualQuaternion DualQuaternion::fromRotationTranslation(const Eigen::Quaterniond& r,
                                                       const Eigen::Vector3d& t) {
    // (4): the dual part is (1/2) t r.
    return DualQuaternion(r, scaleQ(pure(t) * r, 0.5));
}

DualQuaternion DualQuaternion::fromTransform(const Eigen::Isometry3d& transform) {
    const Eigen::Quaterniond r(transform.linear());
    return fromRotationTranslation(r.normalized(), transform.translation());
}

DualQuaternion DualQuaternion::fromVec8(const Vector8d& v) {
    return DualQuaternion(Eigen::Quaterniond(v(0), v(1), v(2), v(3)),
                          Eigen::Quaterniond(v(4), v(5), v(6), v(7)));
}

Eigen::Vector3d DualQuaternion::translation() const {
    // From D = (1/2) t P: t = 2 D P*.
    return 2.0 * (dual_ * primary_.conjugate()).vec();
}

DualQuaternion DualQuaternion::conj() const {
    return DualQuaternion(primary_.conjugate(), dual_.conjugate());
}

DualQuaternion::Norm DualQuaternion::norm() const {
    Norm n;
    n.primary = primary_.coeffs().norm();
    n.dual = n.primary > 0.0 ? primary_.coeffs().dot(dual_.coeffs()) / n.primary : 0.0;
    return n;
}

bool DualQuaternion::isUnit(double tolerance) const {
    const Norm n = norm();
    return std::abs(n.primary - 1.0) <= tolerance && std::abs(n.dual) <= tolerance;
}

DualQuaternion DualQuaternion::normalized() const {
    const double p_norm = primary_.coeffs().norm();
    const Eigen::Quaterniond p = scaleQ(primary_, 1.0 / p_norm);
    Eigen::Quaterniond d = scaleQ(dual_, 1.0 / p_norm);
    // Remove the component of D along P, so that P . D = 0 (the unit condition).
    d.coeffs() -= p.coeffs().dot(d.coeffs()) * p.coeffs();
    return DualQuaternion(p, d);
}

Eigen::Isometry3d DualQuaternion::toTransform() const {
    Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
    t.linear() = primary_.normalized().toRotationMatrix();
    t.translation() = translation();
    return t;
}

Vector8d DualQuaternion::vec8() const {
    Vector8d v;
    v << primary_.w(), primary_.x(), primary_.y(), primary_.z(), dual_.w(), dual_.x(), dual_.y(),
        dual_.z();
    return v;
}

Eigen::Vector3d DualQuaternion::transformPoint(const Eigen::Vector3d& p) const {
    return primary_ * p + translation();
}

DualQuaternion DualQuaternion::operator+(const DualQuaternion& other) const {
    return DualQuaternion(addQ(primary_, other.primary_), addQ(dual_, other.dual_));
}

DualQuaternion DualQuaternion::operator-(const DualQuaternion& other) const {
    return DualQuaternion(subQ(primary_, other.primary_), subQ(dual_, other.dual_));
}

DualQuaternion DualQuaternion::operator*(double s) const {
    return DualQuaternion(scaleQ(primary_, s), scaleQ(dual_, s));
}

Eigen::Vector4d vec4(const Eigen::Quaterniond& q) {
    return {q.w(), q.x(), q.y(), q.z()};
}

Eigen::Quaterniond quaternionFromVec4(const Eigen::Vector4d& v) {
    return Eigen::Quaterniond(v(0), v(1), v(2), v(3));
}

Eigen::Matrix4d hamiPlus4(const Eigen::Quaterniond& a) {
    const double w = a.w(), x = a.x(), y = a.y(), z = a.z();
    Eigen::Matrix4d m;
    m << w, -x, -y, -z,  //
        x, w, -z, y,     //
        y, z, w, -x,     //
        z, -y, x, w;
    return m;
}

Eigen::Matrix4d hamiMinus4(const Eigen::Quaterniond& b) {
    const double w = b.w(), x = b.x(), y = b.y(), z = b.z();
    Eigen::Matrix4d m;
    m << w, -x, -y, -z,  //
        x, w, z, -y,     //
        y, -z, w, x,     //
        z, y, -x, w;
    return m;
}

Matrix8d hamiPlus8(const DualQuaternion& a) {
    Matrix8d m = Matrix8d::Zero();
    const Eigen::Matrix4d p = hamiPlus4(a.P());
    m.topLeftCorner<4, 4>() = p;
    m.bottomLeftCorner<4, 4>() = hamiPlus4(a.D());
    m.bottomRightCorner<4, 4>() = p;
    return m;
}

Matrix8d hamiMinus8(const DualQuaternion& b) {
    Matrix8d m = Matrix8d::Zero();
    const Eigen::Matrix4d p = hamiMinus4(b.P());
    m.topLeftCorner<4, 4>() = p;
    m.bottomLeftCorner<4, 4>() = hamiMinus4(b.D());
    m.bottomRightCorner<4, 4>() = p;
    return m;
}

}  // namespace needlesteer
