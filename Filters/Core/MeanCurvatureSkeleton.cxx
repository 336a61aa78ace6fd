#include "MeanCurvatureSkeleton.h"

#include <CGAL/Mean_curvature_flow_skeletonization.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/extract_mean_curvature_flow_skeleton.h>

#include <algorithm>
#include <cmath>

namespace polycubehex
{

namespace
{
using Kernel = CGAL::Simple_cartesian<double>;
using SurfaceMesh = CGAL::Surface_mesh<Kernel::Point_3>;
using Skeletonization = CGAL::Mean_curvature_flow_skeletonization<SurfaceMesh>;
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
  while (true)
  {
    skeletonization.contract();
    ++result.Iterations;
    const double area = CGAL::Polygon_mesh_processing::area(skeletonization.meso_skeleton());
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
  const SurfaceMesh surface = ToSurfaceMesh(mesh);
  CGALSkeleton skeleton;
  CGAL::extract_mean_curvature_flow_skeleton(surface, skeleton);
  return ToSkeletonGraph(skeleton, mesh.NumberOfPoints());
}

} // namespace polycubehex
