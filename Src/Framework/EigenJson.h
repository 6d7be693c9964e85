// JSON (and so MessagePack) for fixed-size Eigen matrices and vectors: a flat array in
// row-major order, so that a Vector3f reads as [x, y, z] in a config or a log.
#pragma once

#include <Eigen/Core>
#include <nlohmann/json.hpp>

namespace nlohmann
{
template <typename Scalar, int Rows, int Cols, int Options, int MaxRows, int MaxCols>
struct adl_serializer<Eigen::Matrix<Scalar, Rows, Cols, Options, MaxRows, MaxCols>>
{
  static_assert(Rows > 0 && Cols > 0, "only fixed-size Eigen types are serialized");
  using Matrix = Eigen::Matrix<Scalar, Rows, Cols, Options, MaxRows, MaxCols>;

  static void to_json(json& j, const Matrix& m)
  {
    j = json::array();
    for(int r = 0; r < Rows; ++r)
      for(int c = 0; c < Cols; ++c)
        j.push_back(m(r, c));
  }

  static void from_json(const json& j, Matrix& m)
  {
    if(!j.is_array() || j.size() != static_cast<std::size_t>(Rows * Cols))
      throw std::invalid_argument("expected an array of " + std::to_string(Rows * Cols) + " numbers");
    for(int r = 0; r < Rows; ++r)
      for(int c = 0; c < Cols; ++c)
        m(r, c) = j.at(static_cast<std::size_t>(r * Cols + c)).get<Scalar>();
  }
};

/** An isometry as its upper 3x4 block, row-major: [r00 r01 r02 t0  r10 ... t2]. */
template <typename Scalar> struct adl_serializer<Eigen::Transform<Scalar, 3, Eigen::Isometry>>
{
  using Isometry = Eigen::Transform<Scalar, 3, Eigen::Isometry>;

  static void to_json(json& j, const Isometry& t)
  {
    j = json::array();
    for(int r = 0; r < 3; ++r)
      for(int c = 0; c < 4; ++c)
        j.push_back(t.matrix()(r, c));
  }

  static void from_json(const json& j, Isometry& t)
  {
    if(!j.is_array() || j.size() != 12)
      throw std::invalid_argument("expected an array of 12 numbers (3x4 isometry)");
    t.setIdentity();
    for(int r = 0; r < 3; ++r)
      for(int c = 0; c < 4; ++c)
        t.matrix()(r, c) = j.at(static_cast<std::size_t>(r * 4 + c)).get<Scalar>();
  }
};
} // namespace nlohmann
