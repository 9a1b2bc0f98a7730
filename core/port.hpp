#pragma once
// Typed, named ports. A port value is a short array of doubles whose layout the type fixes:
//   scalar  [v]                      vector3 [x y z]
//   pose    [x y z qw qx qy qz]      (position and unit quaternion body->global)
//   twist   [vx vy vz wx wy wz]      (global frame)
//   wrench  [fx fy fz mx my mz]      (global frame, moment about the receiving body's reference)
//   vector  [n values]               (width given at declaration)
#include <cstddef>
#include <span>
#include <string>
#include <vector>

#include "core/types.hpp"

namespace icesim::core {

enum class PortType { kScalar, kVector3, kPose, kTwist, kWrench, kVector };

std::size_t port_width(PortType type, std::size_t vector_width = 0);
const char* port_type_name(PortType type);

struct PortInfo {
  std::string name;
  PortType type = PortType::kScalar;
  std::size_t width = 1;
  std::string units;         // for scalar/vector3/vector; pose/twist/wrench units are implied
  bool feedthrough = false;  // outputs: value depends on the block's inputs at the same instant
  bool required = true;      // inputs: must be connected
  bool recorded = true;      // outputs: written by the recorder
  std::size_t offset = 0;    // into the block's input or output buffer
};

// Encoding and decoding of the structured port types.
void encode(const Pose& p, std::span<double> out);
void encode(const Twist& t, std::span<double> out);
void encode(const Wrench& w, std::span<double> out);
void encode(const Vec3& v, std::span<double> out);
Pose decode_pose(std::span<const double> in);
Twist decode_twist(std::span<const double> in);
Wrench decode_wrench(std::span<const double> in);
Vec3 decode_vec3(std::span<const double> in);

}  // namespace icesim::core
