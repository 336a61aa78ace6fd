#include "Skeleton/MeanCurvatureSkeleton.h"

#include <CGAL/Mean_curvature_flow_skeletonization.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polyhedron_3.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/extract_mean_curvature_flow_skeleton.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <utility>

namespace polycubehex
{
namespace detail
{
using Kernel = CGAL::Simple_cartesian<double>;
using SurfaceMesh = CGAL::Surface_mesh<Kernel::Point_3>;
using Skeletonization = CGAL::Mean_curvature_flow_skeletonization<SurfaceMesh>;
using MesoEdge = boost::graph_traits<Skeletonization::Meso_skeleton>::edge_descriptor;
}
}

/**
 * Determinism. CGAL collapses short edges in the order of a std::set<edge_descriptor>, and the meso-skeleton's
 * edge descriptors compare by halfedge address: the skeleton then changed from run to run (and between two
 * runs in one process). Ordering edges by halfedge id instead makes the collapse order, and so the skeleton,
 * reproducible. The ids must be unique and must not change while an edge sits in the set: CGAL numbers
 * halfedges in list order before splitting faces, but the split adds halfedges without ids, so
 * ComputeMeanCurvatureSkeleton renumbers them (in list order, as CGAL does) before every contraction step;
 * collapses only remove halfedges. Only the meso-skeleton type of a Surface_mesh input is affected: the
 * benchmark's bare CGAL call uses a Polyhedron_3 and keeps CGAL's own order.
 */
template <>
struct std::less<polycubehex::detail::MesoEdge>
{
  bool operator()(const polycubehex::detail::MesoEdge& a, const polycubehex::detail::MesoEdge& b) const
  {
    if (a == b)
    {
      return false;
    }
    return Key(a) < Key(b);
  }

private:
  static std::size_t Key(const polycubehex::detail::MesoEdge& e)
  {
    const auto h = e.halfedge();
    return std::min(h->id(), h->opposite()->id());
  }
};

namespace polycubehex
{

namespace
{
using detail::Kernel;
using detail::SurfaceMesh;
using detail::Skeletonization;
using CGALSkeleton = Skeletonization::Skeleton;

SurfaceMesh ToSurfaceMesh(const TriangleMesh& mesh)
{
  SurfaceMesh surface;
  surface.reserve(mesh.NumberOfPoints(), 3 * mesh.NumberOfTriangles() / 2, mesh.NumberOfTriangles());
  for (const Vec3& p : mesh.Points)
  {
    surface.add_vertex(Kernel::Point_3(p[0], p[1], p[2]));
  }
  for (const Triangle& t : mesh.Triangles)
  {
    surface.add_face(SurfaceMesh::Vertex_index(t[0]), SurfaceMesh::Vertex_index(t[1]),
      SurfaceMesh::Vertex_index(t[2]));
  }
  return surface;
}

SkeletonGraph ToSkeletonGraph(const CGALSkeleton& skeleton, int numberOfSurfacePoints)
{
  SkeletonGraph graph;
  graph.SurfaceToSkeleton.assign(numberOfSurfacePoints, -1);
  for (auto v : CGAL::make_range(vertices(skeleton)))
  {
    const auto& p = skeleton[v].point;
    graph.Points.push_back({ p.x(), p.y(), p.z() });
    for (auto surfaceVertex : skeleton[v].vertices)
    {
      graph.SurfaceToSkeleton[static_cast<int>(surfaceVertex)] = static_cast<int>(v);
    }
  }
  for (auto e : CGAL::make_range(edges(skeleton)))
  {
    const int a = static_cast<int>(source(e, skeleton));
    const int b = static_cast<int>(target(e, skeleton));
    graph.Edges.push_back({ std::min(a, b), std::max(a, b) });
  }
  std::sort(graph.Edges.begin(), graph.Edges.end());
  return graph;
}
} // namespace

MeanCurvatureSkeletonResult ComputeMeanCurvatureSkeleton(const TriangleMesh& mesh,
  const MeanCurvatureSkeletonParameters& parameters, const ProgressCallback& progress)
{
  const SurfaceMesh surface = ToSurfaceMesh(mesh);
  Skeletonization skeletonization(surface);
  skeletonization.set_quality_speed_tradeoff(parameters.QualitySpeedTradeoff);
  skeletonization.set_medially_centered_speed_tradeoff(parameters.MediallyCenteredSpeedTradeoff);
  skeletonization.set_is_medially_centered(parameters.MediallyCentered);
  skeletonization.set_area_variation_factor(parameters.AreaVariationFactor);
  skeletonization.set_max_iterations(static_cast<std::size_t>(std::max(parameters.MaxIterations, 1)));
  skeletonization.set_max_triangle_angle(parameters.MaxTriangleAngle * CGAL_PI / 180.0);
  skeletonization.set_min_edge_length(parameters.MinEdgeLength * BoundingBoxDiagonal(mesh.Points));

  MeanCurvatureSkeletonResult result;
  // CGAL's contract_until_convergence(), unrolled so that each iteration can report progress.
  const double originalArea = CGAL::Polygon_mesh_processing::area(surface);
  const double delta = parameters.AreaVariationFactor;
  double lastArea = 0.0;
  double done = 0.0;
  auto& meso = const_cast<Skeletonization::Meso_skeleton&>(skeletonization.meso_skeleton());
  while (true)
  {
    std::size_t id = 0;
    for (auto h = meso.halfedges_begin(); h != meso.halfedges_end(); ++h)
    {
      h->id() = id++;
    }
    skeletonization.contract();
    ++result.Iterations;
    const double area = CGAL::Polygon_mesh_processing::area(meso);
    const double areaRatio = std::fabs(lastArea - area) / originalArea;
    if (areaRatio < delta)
    {
      result.Converged = true;
      break;
    }
    lastArea = area;
    if (result.Iterations >= parameters.MaxIterations)
    {
      break;
    }
    // The area ratio falls roughly geometrically from 1 to delta: its logarithm measures the way done.
    if (areaRatio > 0.0 && delta > 0.0 && delta < 1.0)
    {
      done = std::max(done, std::log(areaRatio) / std::log(delta));
    }
    done = std::max(done, static_cast<double>(result.Iterations) / parameters.MaxIterations);
    ReportProgress(progress, 0.95 * done);
  }
  CGALSkeleton skeleton;
  skeletonization.convert_to_skeleton(skeleton);
  result.Graph = ToSkeletonGraph(skeleton, mesh.NumberOfPoints());
  ReportProgress(progress, 1.0);
  return result;
}

SkeletonGraph ExtractMeanCurvatureSkeletonWithCGALDefaults(const TriangleMesh& mesh)
{
  // CGAL's own example: a Polyhedron_3 built from the arrays, then the one-call API.
  using Polyhedron = CGAL::Polyhedron_3<Kernel>;
  using PolyhedronSkeleton = CGAL::Mean_curvature_flow_skeletonization<Polyhedron>::Skeleton;
  Polyhedron polyhedron;
  std::vector<Kernel::Point_3> points;
  points.reserve(mesh.Points.size());
  for (const Vec3& p : mesh.Points)
  {
    points.emplace_back(p[0], p[1], p[2]);
  }
  std::vector<std::vector<std::size_t>> faces;
  faces.reserve(mesh.Triangles.size());
  for (const Triangle& t : mesh.Triangles)
  {
    faces.push_back({ std::size_t(t[0]), std::size_t(t[1]), std::size_t(t[2]) });
  }
  CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(points, faces, polyhedron);
  PolyhedronSkeleton skeleton;
  CGAL::extract_mean_curvature_flow_skeleton(polyhedron, skeleton);
  SkeletonGraph graph;
  for (auto v : CGAL::make_range(vertices(skeleton)))
  {
    const auto& p = skeleton[v].point;
    graph.Points.push_back({ p.x(), p.y(), p.z() });
  }
  for (auto e : CGAL::make_range(edges(skeleton)))
  {
    graph.Edges.push_back({ static_cast<int>(source(e, skeleton)), static_cast<int>(target(e, skeleton)) });
  }
  return graph;
}

} // namespace polycubehex
