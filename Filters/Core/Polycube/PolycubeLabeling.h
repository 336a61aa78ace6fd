/**
 * @file PolycubeLabeling.h
 * @brief Polycube labelings: the 6-direction boundary-enhanced harmonic CVT of normals (HBECVT / gHBECVT, the
 * paper's Eq. 3), charts and corners, the validity conditions, and the automatic repair.
 *
 * Labels 0..5 are +X, −X, +Y, −Y, +Z, −Z of the polycube (label space, LabelSpace.h). A chart is a connected
 * set of edge-adjacent triangles with one label. Necessary conditions of a polycube labeling (Eppstein &
 * Mumford; Livesu et al., PolyCut 2013): (1) two charts with opposite labels never share an edge; (2) every
 * chart has at least 4 neighbouring charts; (3) at every vertex where three or more charts meet (a corner), the
 * number of incident chart boundaries running along each axis is even for all axes or odd for all axes (a
 * boundary between labels of axes a and b runs along the third axis).
 *
 * Preconditions: a closed, manifold, single-component surface (SurfaceCheck).
 */
#ifndef PolycubeHex_PolycubeLabeling_h
#define PolycubeHex_PolycubeLabeling_h

#include "Segmentation/BoundaryEnhancedCVT.h"
#include "Common/Progress.h"
#include "Segmentation/SegmentConnectivity.h"
#include "Mesh/TriangleMesh.h"

#include <Eigen/Dense>

#include <string>
#include <vector>

namespace polycubehex
{

/// Unit direction of label 0..5.
Eigen::Vector3d LabelDirection(int label);

/// The label whose direction is nearest to `direction`.
int NearestLabel(const Eigen::Vector3d& direction);

/**
 * Labels every triangle by the CVT of Eq. (3) on its label-space normal (one row of `normals` per triangle),
 * generators starting at ±X, ±Y, ±Z, dist² = ‖x − c‖² + λ ñ over `rings` (triangle ω-rings), unit generators.
 * @param excluded per label 0..5, nonzero for a label that gets no generator (StrayLabels); empty: none.
 * @return the CVT result; Labels are the polycube labels, Generators has a row per label (excluded ones zero).
 */
CVTResult LabelByCVT(const Eigen::MatrixXd& normals, const CompressedRows& rings, const CVTParameters& parameters,
  const ProgressCallback& progress = {}, const std::vector<char>& excluded = {});

/**
 * The labels whose generator strayed: where no normal is near a label's direction (the apex side of a cone
 * pointing +X), the CVT's centroid update drags that generator to normals far from it (+X then takes a quadrant
 * of the cone's side, between +Y and +Z). Such a label holds a chart of at least 5% of the area (smaller ones
 * the repair merges away) whose area-weighted mean normal is more than 60° from the label and nearest another.
 * The CVT is then run again without those generators; the polycube face they were meant for, if the shape
 * needs it, comes from CapTips.
 * @param edgeNeighbours the triangles' edge neighbours (MeshTopology::GetTriangleEdgeNeighbors()).
 * @return per label 0..5, 1 when it strayed.
 */
std::vector<char> StrayLabels(const CompressedRows& edgeNeighbours, const std::vector<double>& areas,
  const Eigen::MatrixXd& normals, const std::vector<int>& labels);

/**
 * Gives the polycube the faces that no normal asks for, at tips: a vertex where charts of all four labels of
 * two axes meet, each covering at least `capFraction` of the area (on a noisy surface small speckles meet
 * anywhere), and no triangle of the third axis d, while its triangles face ±d on average (the apex of a cone or a
 * pyramid). The triangles nearest the tip, added a vertex ring at a time, take that ±d label until they cover
 * `capFraction` of the area. A vertex next to a cap already made is not a tip again.
 * @return the number of caps made.
 */
int CapTips(const TriangleMesh& mesh, const MeshTopology& topology, const std::vector<double>& areas,
  const Eigen::MatrixXd& normals, double capFraction, std::vector<int>& labels);

/// What the validity conditions found.
struct LabelingCheck
{
  std::vector<int> Charts;     ///< chart of every triangle, numbered by smallest triangle
  int NumberOfCharts = 0;
  std::vector<char> IsCorner;  ///< per vertex: three or more charts meet
  int NumberOfCorners = 0;
  int OppositeBoundaries = 0;  ///< pairs of adjacent charts with opposite labels
  int ChartsWithFewNeighbours = 0;
  int InvalidCorners = 0;
  std::vector<std::string> Reasons; ///< one sentence per violated condition, empty when valid
  bool Valid() const { return this->Reasons.empty(); }
};

LabelingCheck CheckLabeling(const TriangleMesh& mesh, const MeshTopology& topology, const WeightedGraph& triangles,
  const std::vector<int>& labels);

/**
 * Repairs a labeling towards the conditions, by moves that follow the geometry: spike triangles take the
 * label of the two neighbours that agree; a chart that is tiny (area below minimumChartArea of the total), has
 * fewer than 4 neighbours, or touches a chart of the opposite label takes the label of the neighbour with the
 * longest shared boundary among those that do not oppose it (a chart touching its opposite keeps its label if
 * it is the larger of the two); repeated until nothing changes or `maxPasses`. Charts above 5% of the area are
 * not merged for the last two reasons (a cascade of merges could swallow the surface): they stay and are
 * reported by CheckLabeling.
 * @param chartAreaFloors per triangle, an absolute area, or empty: a chart is then tiny below the smallest floor of
 * its triangles instead of minimumChartArea of the total (a thin protrusion's faces are small for its size, not
 * noise: PolycubeArms.h, ChartAreaFloors).
 * @return the number of passes that changed something.
 */
int RepairLabeling(const MeshTopology& topology, const WeightedGraph& triangles, double minimumChartArea,
  int maxPasses, std::vector<int>& labels, const std::vector<double>& chartAreaFloors = {});

} // namespace polycubehex

#endif
