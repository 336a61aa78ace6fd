<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="PolycubeHexGHBECVTPolycube" class="vtkGHBECVTPolycube" label="gHBECVT Polycube">
      <Documentation
        short_help="Automatic polycube labeling and polycube surface of a closed surface (gHBECVT)."
        long_help="Labels the triangles with six directions and deforms the surface into a polycube.">
        Labels every triangle with +X, -X, +Y, -Y, +Z or -Z by a generalized harmonic boundary-enhanced CVT of
        the triangle normals rotated into the local frames of the curve skeleton (gHBECVT; without the skeleton,
        world normals: HBECVT), repairs the labeling into a valid polycube labeling, and deforms the surface so
        that every chart becomes an axis-aligned plane. Output "Labeled Surface": PolycubeLabel, ChartId,
        PolycubeCoordinates, IsCorner and the validity report in field data; output "Polycube": the polycube
        surface. The skeleton is computed with the Curve Skeleton defaults unless one is connected to the
        Skeleton input (together with that filter's Surface output as Input). When the skeleton's frames give no
        valid polycube, world normals are tried (UsedCurveSkeleton = 0), and when those give none either, poses of
        the surface's own (its cube-aligned frame, then that frame turned by 2 degrees about each of its axes, one
        way and then the other); the polycube's axes are then rotated against the input's, by the rotation in the
        field data PolycubeFrame.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection" port_index="0">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Documentation>
          A closed triangle surface; with a connected skeleton, the Surface output of the same Curve Skeleton
          (it carries SkeletonPointId); with Use Pre-Segmentation, an SLO Segmentation output (SegmentId).
        </Documentation>
      </InputProperty>
      <InputProperty name="Skeleton" command="SetInputConnection" port_index="1">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Documentation>
          Optional: the Skeleton output of Curve Skeleton (with Tangent, FrameU, FrameV, Radius). When nothing is
          connected and Use Curve Skeleton is on, the skeleton is computed with the default parameters.
        </Documentation>
        <Hints>
          <Optional/>
        </Hints>
      </InputProperty>

      <IntVectorProperty name="UseCurveSkeleton" command="SetUseCurveSkeleton" number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>
          Rotate the normals into the skeleton's local frames (gHBECVT), which straightens bent parts into boxes;
          off: label world normals (HBECVT).
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="UsePreSegmentation" command="SetUsePreSegmentation" number_of_elements="1" default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>Label each cell SegmentId part of the input by its own CVT, then join the parts.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="Lambda" command="SetLambda" number_of_elements="1" default_values="0.4">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>
          Weight of the boundary-enhanced term against the squared normal distance (in [0, 4]); larger values
          give shorter, smoother chart boundaries. 0.4 equals the authors' 0.1 on halved distances.
        </Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="RingSize" command="SetRingSize" number_of_elements="1" default_values="2">
        <IntRangeDomain name="range" min="1" max="20"/>
        <Documentation>Rings of triangles sharing a vertex in the neighbourhood of the boundary term.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="Tolerance" command="SetTolerance" number_of_elements="1" default_values="0.0001">
        <DoubleRangeDomain name="range" min="0" max="1"/>
        <Documentation>The CVT stops when the relative change of its energy falls below this.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="MaxIterations" command="SetMaxIterations" number_of_elements="1" default_values="100">
        <IntRangeDomain name="range" min="1"/>
        <Documentation>Upper bound on the CVT iterations.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="MinimumChartArea" command="SetMinimumChartArea" number_of_elements="1" default_values="0.002">
        <DoubleRangeDomain name="range" min="0" max="1"/>
        <Documentation>Charts smaller than this fraction of the area are merged away by the repair. On a protrusion of the skeleton (a leg, an ear) the floor is half its radius squared where that is smaller, so that its cap and sides stay.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="MaxRepairIterations" command="SetMaxRepairIterations" number_of_elements="1" default_values="10">
        <IntRangeDomain name="range" min="1" max="1000"/>
        <Documentation>Upper bound on the repair-and-deform iterations.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="SearchReach" command="SetSearchReach" number_of_elements="1" default_values="1" panel_visibility="advanced">
        <IntRangeDomain name="range" min="1" max="64"/>
        <Documentation>The reach the relabel and untangling stages start with, in multiples of their vertex rings: the relabel rounds move the fold front this many rings a round, the patches reach 5 times it, the trials re-solve within 4 times it and take up to 120 times its square folds. On a finer mesh the same fold spans more rings, so when no pass or pose is valid and the one that came closest (the fewest folds) ended with more folds than those stages take on, everything is tried again with twice the reach, up to four times this value; field data SearchReach says which reach the result came from. 2 or 4 skip the first attempts on a mesh known to be fine.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="SmoothingIterations" command="SetSmoothingIterations" number_of_elements="1" default_values="0" panel_visibility="advanced">
        <IntRangeDomain name="range" min="0" max="1000"/>
        <Documentation>The iterations of Taubin's lambda|mu smoothing applied to the copy of the surface that the polycube is first built on (0: the input itself). When no pass, pose or reach gives a valid polycube, the filter goes on with copies smoothed by 10, 30, 90 and 270 iterations (those above this value): noise of half an edge length tilts the normals enough to shred the labeling. The copies have the input's triangles, so their polycube is a polycube of the input, whose points the outputs keep; field data SmoothingIterations says which copy made the result. A value above 0 skips the attempts on the surface as it is, for one known to be too noisy for them.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="MaximumRingArea" command="SetMaximumRingArea" number_of_elements="1" default_values="0.1" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0.001" max="1"/>
        <Documentation>The largest fraction of the surface's area that one triangle and its two rings of neighbours may cover before the surface is refined. A CAD tessellation, whose triangles span whole parts (vtkCylinderSource's caps are fans of slivers, every vertex on a rim), has ring neighbourhoods that are not local, and its labeling goes wrong. Above this fraction the filter refines the surface without loss, with a warning: the triangles whose two-ring covers too much split at their edge midpoints (their neighbours conformingly), then edges within planes flipped to Delaunay, round after round. The outputs then hold the refined triangles, with the input's cell data copied and its point data interpolated (floating point) or copied from the nearest input point (the rest); field data RefinementRounds says how many rounds. Default 0.1: every model of Data/ and of the shared test surfaces stays below 0.06; the 48-sided cylinder is at 0.54. 1 never refines.</Documentation>
      </DoubleVectorProperty>

      <PropertyGroup label="Frames">
        <Property name="Skeleton"/>
        <Property name="UseCurveSkeleton"/>
        <Property name="UsePreSegmentation"/>
      </PropertyGroup>
      <PropertyGroup label="Boundary-enhanced CVT">
        <Property name="Lambda"/>
        <Property name="RingSize"/>
        <Property name="Tolerance"/>
        <Property name="MaxIterations"/>
      </PropertyGroup>
      <PropertyGroup label="Repair">
        <Property name="MinimumChartArea"/>
        <Property name="MaxRepairIterations"/>
        <Property name="SearchReach"/>
        <Property name="SmoothingIterations"/>
        <Property name="MaximumRingArea"/>
      </PropertyGroup>

      <OutputPort name="Labeled Surface" index="0" id="port0"/>
      <OutputPort name="Polycube" index="1" id="port1"/>
      <Hints>
        <ShowInMenu category="Polycube"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
