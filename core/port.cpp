#include "core/port.hpp"

namespace icesim::core {

std::size_t port_width(PortType type, std::size_t vector_width) {
  switch (type) {
    case PortType::kScalar:
      return 1;
    case PortType::kVector3:
      return 3;
    case PortType::kPose:
      return 7;
    case PortType::kTwist:
    case PortType::kWrench:
      return 6;
    case PortType::kVector:
      return vector_width;
  }
  return 0;
}

const char* port_type_name(PortType type) {
  switch (type) {
    case PortType::kScalar:
      return "scalar";
    case PortType::kVector3:
      return "vector3";
    case PortType::kPose:
      return "pose";
    case PortType::kTwist:
      return "twist";
    case PortType::kWrench:
      return "wrench";
    case PortType::kVector:
      return "vector";
  }
  return "?";
}

void encode(const Pose& p, std::span<double> o) {
  o[0] = p.position.x();
  o[1] = p.position.y();
  o[2] = p.position.z();
  o[3] = p.orientation.w();
  o[4] = p.orientation.x();
  o[5] = p.orientation.y();
  o[6] = p.orientation.z();
}
void encode(const Twist& t, std::span<double> o) {
  for (int i = 0; i < 3; ++i) {
    o[i] = t.linear[i];
    o[3 + i] = t.angular[i];
  }
}
void encode(const Wrench& w, std::span<double> o) {
  for (int i = 0; i < 3; ++i) {
    o[i] = w.force[i];
    o[3 + i] = w.moment[i];
  }
}
void encode(const Vec3& v, std::span<double> o) {
  for (int i = 0; i < 3; ++i) o[i] = v[i];
}
Pose decode_pose(std::span<const double> in) {
  Pose p;
  p.position = Vec3(in[0], in[1], in[2]);
  p.orientation = Quat(in[3], in[4], in[5], in[6]);
  return p;
}
Twist decode_twist(std::span<const double> in) {
  return Twist{Vec3(in[0], in[1], in[2]), Vec3(in[3], in[4], in[5])};
}
Wrench decode_wrench(std::span<const double> in) {
  return Wrench{Vec3(in[0], in[1], in[2]), Vec3(in[3], in[4], in[5])};
}
Vec3 decode_vec3(std::span<const double> in) { return Vec3(in[0], in[1], in[2]); }

}  // namespace icesim::core
