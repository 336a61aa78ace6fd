<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="PolycubeHexSurfaceToHexMesh" class="vtkPolycubeHexPipeline" label="Surface To Hex Mesh">
      <Documentation
        short_help="All-hex mesh of a closed triangle surface in one step: skeleton, polycube, hex mesh."
        long_help="Runs Curve Skeleton, gHBECVT Polycube (pre-segmented by SLO Segmentation when that helps) and Polycube Hex Mesher.">
        The whole method in one filter, as the polycubehex command runs it: the curve skeleton of the surface;
        the gHBECVT polycube in the skeleton's frames; when that polycube is not valid, the SLO segmentation and
        the polycube again with the segments as pre-segmentation; then the hex mesh of the valid polycube.
        Output "Hex Mesh": hexahedra coloured by ScaledJacobian, with the polycube's and the mesh's figures in
        field data (NumberOfCharts, NumberOfArms, MinScaledJacobian, RelativeHausdorffDistance, ...,
        UsedPreSegmentation, StageSeconds). Output "Surface Distance": the input coloured by SurfaceDistance, each
        point's distance to the hex mesh's boundary. A stage that fails says which and why, and the outputs stay
        empty. To see or tune each stage, chain the four filters of the Polycube menu instead.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Documentation>
          A closed, manifold, single-component triangle surface (duplicate points are merged, polygons
          triangulated and the orientation made outward, with a warning; anything else is an error naming it).
        </Documentation>
      </InputProperty>

      <IntVectorProperty name="UseCurveSkeleton" command="SetUseCurveSkeleton" number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>
          Label the polycube in the curve skeleton's local frames (gHBECVT), so that limbs, ears and tails become
          polycube arms; off: in the world axes (HBECVT).
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Segmentation" command="SetSegmentation" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Auto"/>
          <Entry value="1" text="Always"/>
          <Entry value="2" text="Never"/>
        </EnumerationDomain>
        <Documentation>
          When the SLO pre-segmentation runs: Auto, only when the polycube without it is not valid (its result is
          kept when valid); Always, the polycube is made on the segments only; Never.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="NumberOfSegments" command="SetNumberOfSegments" number_of_elements="1" default_values="8">
        <IntRangeDomain name="range" min="1" max="64"/>
        <Documentation>Number of SLO segments of the pre-segmentation.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="MaximumRingArea" command="SetMaximumRingArea" number_of_elements="1" default_values="0.1" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0.001" max="1"/>
        <Documentation>
          The largest fraction of the surface's area that one triangle and its two rings of neighbours may cover
          before the polycube stage refines the surface (a CAD tessellation of long slivers); 1 never refines.
        </Documentation>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="CellSize" command="SetCellSize" number_of_elements="1" default_values="0.03">
        <DoubleRangeDomain name="range" min="0.0001" max="1"/>
        <Documentation>
          Edge length h of the grid cells, relative to the polycube's bounding-box diagonal. Halving it gives
          about eight times as many hexes.
        </Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="TargetNumberOfCells" command="SetTargetNumberOfCells" number_of_elements="1" default_values="0">
        <IntRangeDomain name="range" min="0"/>
        <Documentation>
          When positive, h is chosen so that the polycube holds about this many grid cells (before pillowing),
          and Cell Size is ignored.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="MaximumNumberOfCells" command="SetMaximumNumberOfCells" number_of_elements="1" default_values="20000000" panel_visibility="advanced">
        <IntRangeDomain name="range" min="1"/>
        <Documentation>
          The largest grid made, in cells. A Cell Size or Target Number Of Cells that would give more is refused
          with an error naming the cell size that would fit (about 1 KiB per hex: 20 million stays within 24 GiB).
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Pillowing" command="SetPillowing" number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>Add one layer of hexes along the boundary, so that no hex keeps two faces on it.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="BoundaryFitting" command="SetBoundaryFitting" number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>
          Let the boundary's vertices slide onto the tips, ears and creases of the input that the mapping missed,
          never lowering the mesh's worst scaled Jacobian.
        </Documentation>
      </IntVectorProperty>

      <PropertyGroup label="Skeleton and Polycube">
        <Property name="UseCurveSkeleton"/>
        <Property name="MaximumRingArea"/>
      </PropertyGroup>
      <PropertyGroup label="Pre-segmentation">
        <Property name="Segmentation"/>
        <Property name="NumberOfSegments"/>
      </PropertyGroup>
      <PropertyGroup label="Hex Mesh">
        <Property name="CellSize"/>
        <Property name="TargetNumberOfCells"/>
        <Property name="MaximumNumberOfCells"/>
        <Property name="Pillowing"/>
        <Property name="BoundaryFitting"/>
      </PropertyGroup>

      <OutputPort name="Hex Mesh" index="0" id="port0"/>
      <OutputPort name="Surface Distance" index="1" id="port1"/>
      <Hints>
        <ShowInMenu category="Polycube"/>
        <RepresentationType view="RenderView" type="Surface With Edges" port="0"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
