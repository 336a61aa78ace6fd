#include "PolycubeUntangling.h"

#include "PolycubeLabeling.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <limits>

namespace polycubehex
{

namespace
{
// One constraint of the star's linear program in the unknowns z = (free coordinates, r):
// Coefficients · free + Height · r >= Bound (Height = -1 for a triangle's distance, 0 for the box).
struct Constraint
{
  double Coefficients[2] = { 0.0, 0.0 };
  double Height = 0.0;
  double Bound = 0.0;
  double Value(const double* free, double r, int m) const
  {
    double value = this->Height * r;
    for (int j = 0; j < m; ++j)
    {
      value += this->Coefficients[j] * free[j];
    }
    return value - this->Bound;
  }
};

// Exact optimum of max r subject to the constraints, by enumerating the vertices of the feasible set (every
// choice of m + 1 tight constraints). A star has about a dozen triangles, so that is at most a few hundred
// small solves. Returns -infinity when no vertex is feasible.
double ChebyshevCentre(const std::vector<Constraint>& constraints, int m, double tolerance, double* best)
{
  const int n = static_cast<int>(constraints.size());
  double bestR = -std::numeric_limits<double>::infinity();
  auto consider = [&](const double* z) {
    const double r = z[m];
    if (!(r > bestR))
    {
      return;
    }
    for (const Constraint& c : constraints)
    {
      if (c.Value(z, r, m) < -tolerance)
      {
        return;
      }
    }
    bestR = r;
    for (int j = 0; j < m; ++j)
    {
      best[j] = z[j];
    }
  };
  // Fixed-size Cramer solves: this is the untangler's inner loop.
  for (int i = 0; i < n; ++i)
  {
    const Constraint& a = constraints[i];
    for (int j = i + 1; j < n; ++j)
    {
      const Constraint& b = constraints[j];
      if (m == 1)
      {
        const double det = a.Coefficients[0] * b.Height - a.Height * b.Coefficients[0];
        if (std::abs(det) > 1e-12)
        {
          const double z[2] = { (a.Bound * b.Height - a.Height * b.Bound) / det,
            (a.Coefficients[0] * b.Bound - a.Bound * b.Coefficients[0]) / det };
          consider(z);
        }
        continue;
      }
      for (int k = j + 1; k < n; ++k)
      {
        const Constraint& c = constraints[k];
        const Eigen::Matrix3d matrix{ { a.Coefficients[0], a.Coefficients[1], a.Height },
          { b.Coefficients[0], b.Coefficients[1], b.Height }, { c.Coefficients[0], c.Coefficients[1], c.Height } };
        const double det = matrix.determinant();
        if (std::abs(det) > 1e-12)
        {
          const Eigen::Vector3d z = matrix.inverse() * Eigen::Vector3d(a.Bound, b.Bound, c.Bound);
          consider(z.data());
        }
      }
    }
  }
  return bestR;
}
} // namespace

double SignedPolycubeArea(const TriangleMesh& mesh, const std::vector<int>& labels, const std::vector<Vec3>& x, int t)
{
  const Triangle& tri = mesh.Triangles[t];
  const Eigen::Vector3d a(x[tri[0]][0], x[tri[0]][1], x[tri[0]][2]);
  const Eigen::Vector3d b(x[tri[1]][0], x[tri[1]][1], x[tri[1]][2]);
  const Eigen::Vector3d c(x[tri[2]][0], x[tri[2]][1], x[tri[2]][2]);
  return (b - a).cross(c - a).dot(LabelDirection(labels[t]));
}

int UntanglePolycube(const TriangleMesh& mesh, const MeshTopology& topology, const std::vector<int>& labels,
  double flipThreshold, int maxSweeps, std::vector<Vec3>& x)
{
  const int np = mesh.NumberOfPoints();
  const int nt = mesh.NumberOfTriangles();
  const CompressedRows& vertexTriangles = topology.GetVertexTriangles();
  const CompressedRows& neighbours = topology.GetVertexNeighbors();
  std::vector<int> fixedAxes(np, 0); // bit d set: a ±d chart fixes the vertex's d-coordinate
  for (int t = 0; t < nt; ++t)
  {
    for (int v : mesh.Triangles[t])
    {
      fixedAxes[v] |= 1 << (labels[t] / 2);
    }
  }
  const double tolerance = 1e-12 * std::max(BoundingBoxDiagonal(x), 1e-300);
  auto flipped = [&](int t) { return SignedPolycubeArea(mesh, labels, x, t) <= flipThreshold; };
  auto countFlipped = [&]() {
    int n = 0;
    for (int t = 0; t < nt; ++t)
    {
      n += flipped(t) ? 1 : 0;
    }
    return n;
  };

  int remaining = countFlipped();
  std::vector<Constraint> constraints;
  for (int sweep = 0; sweep < maxSweeps && remaining > 0; ++sweep)
  {
    std::vector<int> active;
    for (int t = 0; t < nt; ++t)
    {
      if (flipped(t))
      {
        for (int v : mesh.Triangles[t])
        {
          active.push_back(v);
          active.insert(active.end(), neighbours.RowBegin(v), neighbours.RowEnd(v));
        }
      }
    }
    std::sort(active.begin(), active.end());
    active.erase(std::unique(active.begin(), active.end()), active.end());
    bool moved = false;
    for (int v : active)
    {
      int free[2];
      int m = 0;
      for (int d = 0; d < 3; ++d)
      {
        if (!(fixedAxes[v] & (1 << d)))
        {
          free[m++] = d;
        }
      }
      if (m == 0 || m == 3)
      {
        continue;
      }
      // Triangle (v, a, b) with label axis d and sign s: s·((a − v) × (b − v))_d = s·(a × b)_d + s·((b − a) × v)_d,
      // linear in v; divided by the projected |b − a| it is v's distance to the line ab.
      constraints.clear();
      int flippedBefore = 0;
      double worstBefore = std::numeric_limits<double>::infinity();
      for (const int* t = vertexTriangles.RowBegin(v); t != vertexTriangles.RowEnd(v); ++t)
      {
        const Triangle& tri = mesh.Triangles[*t];
        const int k = tri[0] == v ? 0 : (tri[1] == v ? 1 : 2);
        const Vec3& a = x[tri[(k + 1) % 3]];
        const Vec3& b = x[tri[(k + 2) % 3]];
        const int d = labels[*t] / 2, d1 = (d + 1) % 3, d2 = (d + 2) % 3;
        const double s = labels[*t] % 2 == 0 ? 1.0 : -1.0;
        const double e1 = b[d1] - a[d1], e2 = b[d2] - a[d2];
        const double length = std::hypot(e1, e2);
        const double area = SignedPolycubeArea(mesh, labels, x, *t);
        flippedBefore += area <= flipThreshold ? 1 : 0;
        if (!(length > tolerance))
        {
          continue; // an edge of zero projected length: v cannot change this triangle's area
        }
        worstBefore = std::min(worstBefore, area / length);
        double coefficient[3] = { 0.0, 0.0, 0.0 };
        coefficient[d1] = -s * e2 / length;
        coefficient[d2] = s * e1 / length;
        Constraint c;
        c.Height = -1.0;
        c.Bound = -s * (a[d1] * b[d2] - a[d2] * b[d1]) / length;
        for (int axis = 0; axis < 3; ++axis)
        {
          if (fixedAxes[v] & (1 << axis))
          {
            c.Bound -= coefficient[axis] * x[v][axis];
          }
        }
        for (int j = 0; j < m; ++j)
        {
          c.Coefficients[j] = coefficient[free[j]];
        }
        constraints.push_back(c);
      }
      if (constraints.empty() || flippedBefore == 0)
      {
        continue;
      }
      // Stay within the bounding box of the neighbours: it bounds the program and keeps the move local.
      for (int j = 0; j < m; ++j)
      {
        double lo = x[v][free[j]], hi = lo;
        for (const int* w = neighbours.RowBegin(v); w != neighbours.RowEnd(v); ++w)
        {
          lo = std::min(lo, x[*w][free[j]]);
          hi = std::max(hi, x[*w][free[j]]);
        }
        Constraint low, high;
        low.Coefficients[j] = 1.0;
        low.Bound = lo;
        high.Coefficients[j] = -1.0;
        high.Bound = -hi;
        constraints.push_back(low);
        constraints.push_back(high);
      }
      double centre[2];
      const double r = ChebyshevCentre(constraints, m, tolerance, centre);
      if (!(r > worstBefore + tolerance))
      {
        continue;
      }
      const Vec3 previous = x[v];
      for (int j = 0; j < m; ++j)
      {
        x[v][free[j]] = centre[j];
      }
      int flippedAfter = 0;
      for (const int* t = vertexTriangles.RowBegin(v); t != vertexTriangles.RowEnd(v); ++t)
      {
        flippedAfter += flipped(*t) ? 1 : 0;
      }
      if (flippedAfter > flippedBefore)
      {
        x[v] = previous;
        continue;
      }
      moved = true;
    }
    const int before = remaining;
    remaining = countFlipped();
    if (!moved || before - remaining < std::max(1, before / 100))
    {
      break;
    }
  }
  return remaining;
}

} // namespace polycubehex
