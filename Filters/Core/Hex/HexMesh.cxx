#include "Hex/HexMesh.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <map>

namespace polycubehex
{

namespace
{
// Faces with outward normals.
constexpr int Faces[6][4] = { { 0, 3, 2, 1 }, { 4, 5, 6, 7 }, { 0, 1, 5, 4 }, { 1, 2, 6, 5 }, { 2, 3, 7, 6 },
  { 3, 0, 4, 7 } };
constexpr int Edges[12][2] = { { 0, 1 }, { 1, 2 }, { 2, 3 }, { 3, 0 }, { 4, 5 }, { 5, 6 }, { 6, 7 }, { 7, 4 },
  { 0, 4 }, { 1, 5 }, { 2, 6 }, { 3, 7 } };

Eigen::Vector3d V(const Vec3& p)
{
  return Eigen::Vector3d(p[0], p[1], p[2]);
}
} // namespace

namespace
{
double NormalizedDeterminant(const Eigen::Vector3d& e1, const Eigen::Vector3d& e2, const Eigen::Vector3d& e3)
{
  const double lengths = e1.norm() * e2.norm() * e3.norm();
  return lengths > 0.0 ? e1.dot(e2.cross(e3)) / lengths : -1.0;
}

// The 12 edge lengths, as length[a][b] for both orders of each edge.
using EdgeLengths = double[8][8];

inline void EdgeLength(const Eigen::Vector3d p[8], int edge, EdgeLengths& length)
{
  const int a = Edges[edge][0], b = Edges[edge][1];
  length[a][b] = length[b][a] = (p[b] - p[a]).norm();
}

// The sample at corner c. The whole-hex and the moving-corner evaluations both go through these two functions,
// so that they give the same bits.
inline double CornerSample(const Eigen::Vector3d p[8], const EdgeLengths& length, int c)
{
  const int* e = HexCornerEdges[c];
  const double lengths = length[c][e[0]] * length[c][e[1]] * length[c][e[2]];
  return lengths > 0.0 ? (p[e[0]] - p[c]).dot((p[e[1]] - p[c]).cross(p[e[2]] - p[c])) / lengths : -1.0;
}

// Verdict also samples the centre, along the hex's principal axes: a hex can fold there with every corner
// positive.
inline double CentreSample(const Eigen::Vector3d p[8])
{
  return NormalizedDeterminant((p[1] - p[0]) + (p[2] - p[3]) + (p[5] - p[4]) + (p[6] - p[7]),
    (p[3] - p[0]) + (p[2] - p[1]) + (p[7] - p[4]) + (p[6] - p[5]),
    (p[4] - p[0]) + (p[5] - p[1]) + (p[6] - p[2]) + (p[7] - p[3]));
}

void CornerJacobians(const std::array<Vec3, 8>& corners, double values[HexJacobianSamples])
{
  Eigen::Vector3d p[8];
  for (int c = 0; c < 8; ++c)
  {
    p[c] = V(corners[c]);
  }
  // Each corner's three edges are hex edges: their 12 lengths once, not 24 times.
  EdgeLengths length;
  for (int edge = 0; edge < 12; ++edge)
  {
    EdgeLength(p, edge, length);
  }
  for (int c = 0; c < 8; ++c)
  {
    values[c] = CornerSample(p, length, c);
  }
  values[8] = CentreSample(p);
}

std::array<Vec3, 8> Corners(const HexMesh& mesh, int hex)
{
  std::array<Vec3, 8> corners;
  for (int c = 0; c < 8; ++c)
  {
    corners[c] = mesh.Points[mesh.Hexes[hex][c]];
  }
  return corners;
}
} // namespace

double HexScaledJacobian(const std::array<Vec3, 8>& corners)
{
  double values[HexJacobianSamples];
  CornerJacobians(corners, values);
  return *std::min_element(values, values + HexJacobianSamples);
}

void HexCornerJacobians(const HexMesh& mesh, int hex, double values[HexJacobianSamples])
{
  CornerJacobians(Corners(mesh, hex), values);
}

double HexScaledJacobian(const HexMesh& mesh, int hex)
{
  return HexScaledJacobian(Corners(mesh, hex));
}

MovingCornerJacobians::MovingCornerJacobians(const HexMesh& mesh, int hex, int moving, double* values)
  : Hex(hex)
  , Moving(moving)
{
  Eigen::Vector3d p[8];
  for (int c = 0; c < 8; ++c)
  {
    p[c] = V(mesh.Points[mesh.Hexes[hex][c]]);
  }
  for (int edge = 0; edge < 12; ++edge)
  {
    EdgeLength(p, edge, this->Length);
  }
  for (int c = 0; c < 8; ++c)
  {
    this->Fixed[c] = CornerSample(p, this->Length, c);
  }
  if (values)
  {
    std::copy(this->Fixed, this->Fixed + 8, values);
    values[8] = CentreSample(p);
  }
}

void MovingCornerJacobians::Evaluate(const HexMesh& mesh, double values[HexJacobianSamples])
{
  Eigen::Vector3d p[8];
  for (int c = 0; c < 8; ++c)
  {
    p[c] = V(mesh.Points[mesh.Hexes[this->Hex][c]]);
  }
  const int m = this->Moving;
  const int* around = HexCornerEdges[m];
  for (int edge = 0; edge < 12; ++edge)
  {
    if (Edges[edge][0] == m || Edges[edge][1] == m)
    {
      EdgeLength(p, edge, this->Length);
    }
  }
  for (int c = 0; c < 8; ++c)
  {
    const bool touched = c == m || c == around[0] || c == around[1] || c == around[2];
    values[c] = touched ? CornerSample(p, this->Length, c) : this->Fixed[c];
  }
  values[8] = CentreSample(p);
}

int CountInvertedHexes(const HexMesh& mesh, double* minimum)
{
  int inverted = 0;
  double smallest = 1.0;
  for (int h = 0; h < mesh.NumberOfHexes(); ++h)
  {
    const double quality = HexScaledJacobian(mesh, h);
    smallest = std::min(smallest, quality);
    inverted += quality <= 0.0 ? 1 : 0;
  }
  if (minimum)
  {
    *minimum = smallest;
  }
  return inverted;
}

double MeanHexEdgeLength(const HexMesh& mesh, int hex)
{
  double length = 0.0;
  for (const auto& edge : Edges)
  {
    length += Distance(mesh.Points[mesh.Hexes[hex][edge[0]]], mesh.Points[mesh.Hexes[hex][edge[1]]]);
  }
  return length / 12.0;
}

double HexVolume(const HexMesh& mesh, int hex)
{
  // Divergence theorem over the 6 faces, each split into two triangles from its first vertex: exact for planar
  // faces, and the same split gives a closed surface, so volumes of neighbouring hexes add up.
  const Hex& h = mesh.Hexes[hex];
  double volume = 0.0;
  for (const auto& face : Faces)
  {
    const Eigen::Vector3d a = V(mesh.Points[h[face[0]]]);
    for (int k = 1; k < 3; ++k)
    {
      const Eigen::Vector3d b = V(mesh.Points[h[face[k]]]), c = V(mesh.Points[h[face[k + 1]]]);
      volume += a.dot(b.cross(c)) / 6.0;
    }
  }
  return volume;
}

std::vector<Quad> BoundaryQuads(const HexMesh& mesh, std::vector<int>* hexOfQuad)
{
  std::map<std::array<int, 4>, std::pair<int, Quad>> faces; // sorted vertices -> (uses, first oriented face)
  std::map<std::array<int, 4>, int> hexOf;
  for (int hex = 0; hex < mesh.NumberOfHexes(); ++hex)
  {
    for (const auto& face : Faces)
    {
      Quad quad{ mesh.Hexes[hex][face[0]], mesh.Hexes[hex][face[1]], mesh.Hexes[hex][face[2]],
        mesh.Hexes[hex][face[3]] };
      std::array<int, 4> key = quad;
      std::sort(key.begin(), key.end());
      auto inserted = faces.emplace(key, std::make_pair(0, quad));
      ++inserted.first->second.first;
      if (inserted.second)
      {
        hexOf[key] = hex;
      }
    }
  }
  std::vector<Quad> quads;
  if (hexOfQuad)
  {
    hexOfQuad->clear();
  }
  for (const auto& face : faces)
  {
    if (face.second.first == 1)
    {
      quads.push_back(face.second.second);
      if (hexOfQuad)
      {
        hexOfQuad->push_back(hexOf[face.first]);
      }
    }
  }
  return quads;
}

CompressedRows VertexHexes(const HexMesh& mesh)
{
  std::vector<std::pair<int, int>> pairs;
  for (int hex = 0; hex < mesh.NumberOfHexes(); ++hex)
  {
    for (int v : mesh.Hexes[hex])
    {
      pairs.emplace_back(v, hex);
    }
  }
  return CompressedRowsFromPairs(mesh.NumberOfPoints(), pairs, true);
}

CompressedRows HexVertexNeighbors(const HexMesh& mesh)
{
  std::vector<std::pair<int, int>> pairs;
  for (const Hex& h : mesh.Hexes)
  {
    for (const auto& edge : Edges)
    {
      pairs.emplace_back(h[edge[0]], h[edge[1]]);
      pairs.emplace_back(h[edge[1]], h[edge[0]]);
    }
  }
  return CompressedRowsFromPairs(mesh.NumberOfPoints(), pairs, true);
}

} // namespace polycubehex
