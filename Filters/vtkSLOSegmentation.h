/**
 * @class   vtkSLOSegmentation
 * @brief   Surface segmentation by Secondary-Laplace-Operator eigenfunctions and a boundary-enhanced CVT.
 *
 * vtkSLOSegmentation embeds the vertices of a closed triangle surface in R^p by the p smallest non-trivial
 * eigenfunctions of the Secondary Laplace Operator (the Laplace–Beltrami operator of the second fundamental
 * form, whose eigenfunctions follow concave creases and convex ridges), then clusters the embedded vertices
 * into NumberOfSegments parts by the harmonic boundary-enhanced CVT of the paper's Eq. (1)–(2): the distance
 * to a generator adds η times the fraction of the vertex's ω-ring neighbourhood outside that cluster, which
 * shortens and smooths the boundaries and removes speckles. k-means (η = 0) and PAM (k-medoids, the original
 * SLO segmentation's clustering) are available as baselines. Each cluster is then split into connected parts,
 * and parts smaller than MinimumSegmentSize merge into the neighbour with the longest shared boundary.
 *
 * Output: the input surface with point data `SegmentId` (int) and `SLOModes` (p components, the embedding,
 * scaled to unit RMS norm), cell data `SegmentId` (majority of the triangle's vertices; the pre-segmentation
 * that vtkGHBECVTPolycube can use), field data `SLOEigenvalues` (p values), `ClusteringEnergy` (one value per
 * iteration; PAM: its final cost), `NumberOfIterations`, `NumberOfSegments`.
 *
 * Preconditions: a closed, edge- and vertex-manifold, single-component triangle surface (see vtkCurveSkeleton
 * for the repairs and errors of the shared input check), with more vertices than NumberOfModes + 1 and than
 * NumberOfSegments.
 */
#ifndef vtkSLOSegmentation_h
#define vtkSLOSegmentation_h

#include "PolycubeHexFiltersModule.h" // for export macro
#include "vtkPolyDataAlgorithm.h"

class vtkMultiProcessController;

class POLYCUBEHEXFILTERS_EXPORT vtkSLOSegmentation : public vtkPolyDataAlgorithm
{
public:
  static vtkSLOSegmentation* New();
  vtkTypeMacro(vtkSLOSegmentation, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum ClusteringMethods
  {
    CVT = 0,    ///< boundary-enhanced harmonic CVT (the paper)
    KMEANS = 1, ///< the same iteration with Eta = 0
    PAM = 2     ///< partitioning around medoids (BUILD + SWAP)
  };
  enum SeedingMethods
  {
    FARTHEST_POINT = 0,
    KMEANS_PLUS_PLUS = 1
  };

  ///@{
  /** Number p of SLO eigenfunctions (after the constant one) that embed the vertices. Default 3. */
  vtkSetMacro(NumberOfModes, int);
  vtkGetMacro(NumberOfModes, int);
  ///@}

  ///@{
  /** Number L of clusters. Default 4. */
  vtkSetMacro(NumberOfSegments, int);
  vtkGetMacro(NumberOfSegments, int);
  ///@}

  ///@{
  /**
   * Weight η of the boundary-enhanced term, in units of the embedding's squared RMS radius (≥ 0; 0 is
   * k-means). Default 0.5.
   */
  vtkSetMacro(Eta, double);
  vtkGetMacro(Eta, double);
  ///@}

  ///@{
  /** Size ω, in edge rings, of the vertex neighbourhood of the boundary term. Default 2. */
  vtkSetClampMacro(RingSize, int, 1, 20);
  vtkGetMacro(RingSize, int);
  ///@}

  ///@{
  /** The iteration stops when the relative change of the clustering energy falls below this. Default 1e-4. */
  vtkSetClampMacro(Tolerance, double, 0.0, 1.0);
  vtkGetMacro(Tolerance, double);
  ///@}

  ///@{
  /** Upper bound on the clustering iterations. Default 100. */
  vtkSetClampMacro(MaxIterations, int, 1, VTK_INT_MAX);
  vtkGetMacro(MaxIterations, int);
  ///@}

  ///@{
  /** Seed of the generators' initialization: the same seed gives the same segmentation. Default 0. */
  vtkSetMacro(Seed, int);
  vtkGetMacro(Seed, int);
  ///@}

  ///@{
  /**
   * How the generators start: FARTHEST_POINT (from vertex Seed, then the vertex farthest in the embedding
   * from those chosen) or KMEANS_PLUS_PLUS (D² sampling seeded by Seed). Default FARTHEST_POINT.
   */
  vtkSetClampMacro(Seeding, int, FARTHEST_POINT, KMEANS_PLUS_PLUS);
  vtkGetMacro(Seeding, int);
  void SetSeedingToFarthestPoint() { this->SetSeeding(FARTHEST_POINT); }
  void SetSeedingToKMeansPlusPlus() { this->SetSeeding(KMEANS_PLUS_PLUS); }
  ///@}

  ///@{
  /**
   * Floor of the absolute principal curvatures in the SLO metric, times the bounding-box diagonal: where the
   * surface is flat or saddle-shaped, |κ| is raised to CurvatureEpsilon / diagonal so that the second
   * fundamental form is a metric. Default 0.1.
   */
  vtkSetClampMacro(CurvatureEpsilon, double, 1e-12, VTK_DOUBLE_MAX);
  vtkGetMacro(CurvatureEpsilon, double);
  ///@}

  ///@{
  /** Connected parts smaller than this fraction of the area merge into a neighbour. Default 0.01. */
  vtkSetClampMacro(MinimumSegmentSize, double, 0.0, 1.0);
  vtkGetMacro(MinimumSegmentSize, double);
  ///@}

  ///@{
  /** CVT (default), KMEANS or PAM. */
  vtkSetClampMacro(ClusteringMethod, int, CVT, PAM);
  vtkGetMacro(ClusteringMethod, int);
  void SetClusteringMethodToCVT() { this->SetClusteringMethod(CVT); }
  void SetClusteringMethodToKMeans() { this->SetClusteringMethod(KMEANS); }
  void SetClusteringMethodToPAM() { this->SetClusteringMethod(PAM); }
  ///@}

  ///@{
  /**
   * The processes the input is spread over; default: the global controller (ParaView's or mpiexec's ranks). With
   * several, rank 0 computes on every rank's piece put together and the other ranks' outputs stay empty, without
   * error (vtkPolycubeHexParallel.h). nullptr: this process alone.
   */
  virtual void SetController(vtkMultiProcessController*);
  vtkGetObjectMacro(Controller, vtkMultiProcessController);
  ///@}

protected:
  vtkSLOSegmentation();
  ~vtkSLOSegmentation() override;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int NumberOfModes = 3;
  int NumberOfSegments = 4;
  double Eta = 0.5;
  int RingSize = 2;
  double Tolerance = 1e-4;
  int MaxIterations = 100;
  int Seed = 0;
  int Seeding = FARTHEST_POINT;
  double CurvatureEpsilon = 0.1;
  double MinimumSegmentSize = 0.01;
  int ClusteringMethod = CVT;

  vtkMultiProcessController* Controller = nullptr;

private:
  vtkSLOSegmentation(const vtkSLOSegmentation&) = delete;
  void operator=(const vtkSLOSegmentation&) = delete;
};

#endif
