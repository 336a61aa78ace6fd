<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="PolycubeHexSLOSegmentation" class="vtkSLOSegmentation" label="SLO Segmentation">
      <Documentation
        short_help="Segments a closed surface by Secondary-Laplace-Operator eigenfunctions and a boundary-enhanced CVT."
        long_help="Segments a closed surface into smooth, connected parts.">
        Embeds the vertices by the first eigenfunctions of the Secondary Laplace Operator (the Laplace-Beltrami
        operator of the second fundamental form, whose eigenfunctions follow concave creases and convex ridges)
        and clusters them by a harmonic boundary-enhanced centroidal Voronoi tessellation, whose boundary term
        shortens and smooths the segment boundaries. k-means and PAM (k-medoids) are available as baselines.
        Output: the surface with SegmentId on points and cells, SLOModes on points, and SLOEigenvalues,
        ClusteringEnergy, NumberOfIterations and NumberOfSegments in field data.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Documentation>A closed triangle surface (vtkPolyData).</Documentation>
      </InputProperty>

      <IntVectorProperty name="NumberOfSegments" command="SetNumberOfSegments" number_of_elements="1" default_values="4">
        <IntRangeDomain name="range" min="1" max="64"/>
        <Documentation>Number L of clusters; parts smaller than Minimum Segment Size merge away.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="ClusteringMethod" command="SetClusteringMethod" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="CVT"/>
          <Entry value="1" text="k-means"/>
          <Entry value="2" text="PAM"/>
        </EnumerationDomain>
        <Documentation>
          CVT: the boundary-enhanced harmonic CVT (the paper's method). k-means: the same iteration without the
          boundary term. PAM: partitioning around medoids, the original SLO segmentation's clustering (O(L n^2)
          per iteration: slow on large meshes).
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="NumberOfModes" command="SetNumberOfModes" number_of_elements="1" default_values="3">
        <IntRangeDomain name="range" min="1" max="20"/>
        <Documentation>Number p of SLO eigenfunctions (after the constant one) that embed the vertices.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="CurvatureEpsilon" command="SetCurvatureEpsilon" number_of_elements="1" default_values="0.1">
        <DoubleRangeDomain name="range" min="0.000000000001"/>
        <Documentation>
          Floor of the absolute principal curvatures in the SLO metric, times the bounding-box diagonal: on flat
          and saddle-shaped parts |k| is raised to this over the diagonal so that the second fundamental form is
          a metric.
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Eta" command="SetEta" number_of_elements="1" default_values="0.5">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>
          Weight of the boundary-enhanced term (the fraction of the ring neighbourhood outside a cluster), in
          units of the embedding's squared RMS radius. 0 is k-means; larger values give shorter, smoother
          boundaries.
        </Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="RingSize" command="SetRingSize" number_of_elements="1" default_values="2">
        <IntRangeDomain name="range" min="1" max="20"/>
        <Documentation>Size, in edge rings, of the vertex neighbourhood of the boundary term.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="Tolerance" command="SetTolerance" number_of_elements="1" default_values="0.0001">
        <DoubleRangeDomain name="range" min="0" max="1"/>
        <Documentation>The iteration stops when the relative change of the clustering energy falls below this.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="MaxIterations" command="SetMaxIterations" number_of_elements="1" default_values="100">
        <IntRangeDomain name="range" min="1"/>
        <Documentation>Upper bound on the clustering iterations.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Seeding" command="SetSeeding" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Farthest point"/>
          <Entry value="1" text="k-means++"/>
        </EnumerationDomain>
        <Documentation>
          How the generators start: from vertex Seed and then the vertex farthest (in the embedding) from those
          chosen, or by k-means++ sampling seeded by Seed.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Seed" command="SetSeed" number_of_elements="1" default_values="0">
        <IntRangeDomain name="range" min="0"/>
        <Documentation>Seed of the initialization: the same seed gives the same segmentation.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="MinimumSegmentSize" command="SetMinimumSegmentSize" number_of_elements="1" default_values="0.01">
        <DoubleRangeDomain name="range" min="0" max="1"/>
        <Documentation>
          Connected parts smaller than this fraction of the area merge into the neighbour with which they share
          the longest boundary.
        </Documentation>
      </DoubleVectorProperty>

      <PropertyGroup label="Segmentation">
        <Property name="NumberOfSegments"/>
        <Property name="ClusteringMethod"/>
        <Property name="MinimumSegmentSize"/>
      </PropertyGroup>
      <PropertyGroup label="Secondary Laplace Operator">
        <Property name="NumberOfModes"/>
        <Property name="CurvatureEpsilon"/>
      </PropertyGroup>
      <PropertyGroup label="Boundary-enhanced CVT">
        <Property name="Eta"/>
        <Property name="RingSize"/>
        <Property name="Tolerance"/>
        <Property name="MaxIterations"/>
        <Property name="Seeding"/>
        <Property name="Seed"/>
      </PropertyGroup>
      <Hints>
        <ShowInMenu category="Polycube"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
